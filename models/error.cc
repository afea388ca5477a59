#include "models/error.h"

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace cobuild::models {

std::string FormatError(const SourceLocation& where, const std::string& message) {
  std::string out;
  out.reserve(where.file.size() + message.size() + 32);
  out.append(where.file.empty() ? std::string_view("cobuild") : std::string_view(where.file));
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    if (where.column > 0) out.append(":").append(std::to_string(where.column));
  }
  out.append(": error: ").append(message);
  return out;
}

std::string Readable(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

InputError::InputError(SourceLocation where, std::string message)
    : std::runtime_error(FormatError(where, message)),
      where_(std::move(where)),
      message_(std::move(message)) {}

void AbortOnInvariant(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "cobuild: internal error: invariant '%s' failed at %s:%d\n",
               condition, file, line);
  std::abort();
}

}  // namespace cobuild::models
