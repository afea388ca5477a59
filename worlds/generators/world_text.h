#pragma once
// The text around a generated blueprint: a world file's header and the
// blueprint nested under its `blueprint:` key.

#include <string>

namespace cobuild::worlds {

/// A world file's keys before `blueprint:` (site, depot, walls and robots as
/// flow-style YAML; `walls` as block-style lines, or empty for none).
std::string WorldHeader(const std::string& name, const std::string& note, const std::string& site,
                        const std::string& depot, const std::string& walls, const std::string& robots);

/// A blueprint's YAML indented to sit under `blueprint:`.
std::string Nested(const std::string& blueprint_yaml);

}  // namespace cobuild::worlds
