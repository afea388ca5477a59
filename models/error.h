#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace cobuild::models {

/// A place in a user's input file. Lines and columns are 1-based; 0 means
/// "unknown" (the message then names only the file, or only file and line).
struct SourceLocation {
  std::string file;  ///< path as the user gave it
  int line{0};       ///< 1-based line, 0 if unknown
  int column{0};     ///< 1-based column, 0 if unknown
};

/// Formats `FILE:LINE:COL: error: MESSAGE` (SPEC §8), leaving out the parts of
/// the location that are unknown.
std::string FormatError(const SourceLocation& where, const std::string& message);

/// A number as an error message shows it: six significant digits ("1e+300",
/// "0.1", "100"), never a hundred.
std::string Readable(double x);

/// Bad user input (a file or a command-line value). The CLI prints what() and
/// exits with code 2. Never thrown for internal errors.
class InputError : public std::runtime_error {
 public:
  /// `message` is the bare message, without location or "error:".
  InputError(SourceLocation where, std::string message);

  /// Where the problem is.
  const SourceLocation& where() const { return where_; }
  /// The message without the location prefix.
  const std::string& message() const { return message_; }

  /// Set when the error is a dependency cycle: the ids on one cycle, in order.
  std::vector<std::string> cycle;

 private:
  SourceLocation where_;
  std::string message_;
};

/// Always-on invariant check (Drake's DRAKE_DEMAND): aborts with the condition,
/// file and line when `condition` is false. Cheap enough for release builds.
#define COBUILD_DEMAND(condition)                                              \
  do {                                                                         \
    if (!(condition)) ::cobuild::models::AbortOnInvariant(#condition, __FILE__, \
                                                          __LINE__);           \
  } while (0)

/// Prints an internal-error message and aborts. Used by COBUILD_DEMAND.
[[noreturn]] void AbortOnInvariant(const char* condition, const char* file, int line);

}  // namespace cobuild::models
