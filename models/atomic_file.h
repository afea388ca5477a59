#pragma once

#include <string>
#include <string_view>

namespace cobuild::models {

/// Writes `content` to `path` whole or not at all: to a temporary file in the
/// same folder, then renamed over `path`. Returns false (and leaves `path`
/// untouched) when writing fails; `error` then says why.
bool WriteFileAtomically(const std::string& path, std::string_view content, std::string* error);

}  // namespace cobuild::models
