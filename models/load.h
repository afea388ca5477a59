#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "models/blueprint.h"
#include "models/world.h"

namespace cobuild::models {

/// Input files larger than this are refused before parsing.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;  // 256 MiB

/// Reads and checks a blueprint file (SPEC §2). Mesh paths are relative to the
/// file's folder. Throws InputError with FILE:LINE:COL for any problem.
Blueprint LoadBlueprintFile(const std::string& path);

/// Parses blueprint YAML from memory. `file_name` appears in error messages;
/// mesh paths are resolved against `base_dir`. Throws InputError.
Blueprint LoadBlueprintText(std::string_view text, const std::string& file_name,
                            const std::string& base_dir);

/// Reads a world file (SPEC §3) and the blueprint it names or holds inline.
/// Throws InputError.
World LoadWorldFile(const std::string& path);

/// Parses world YAML from memory (see LoadWorldFile). Throws InputError.
World LoadWorldText(std::string_view text, const std::string& file_name,
                    const std::string& base_dir);

/// Reads `path` as a world if its top-level mapping has a 'blueprint' key,
/// else as a blueprint wrapped in a world with every default. Throws InputError.
World LoadWorldOrBlueprintFile(const std::string& path);

/// Reads a whole file, refusing files over kMaxInputFileBytes.
/// Throws InputError naming the file when it is missing or unreadable.
std::string ReadInputFile(const std::string& path);

}  // namespace cobuild::models
