#pragma once
// The shipped worlds of the paper's evaluation (SPEC §9), as generators that
// write world files: users run them with other sizes (`cobuild generate`).

#include <string>
#include <vector>

namespace cobuild::worlds {

/// Parameters of a generated world.
struct GenerateOptions {
  int size{5};    ///< blocks per side of a box, or boards per row
  int layers{4};  ///< block layers, or rows
};

/// The names `cobuild generate` knows, with a line each.
std::vector<std::pair<std::string, std::string>> GeneratorNames();

/// The world file text of generator `name` (see GeneratorNames); empty for
/// an unknown name.
std::string GenerateWorld(const std::string& name, const GenerateOptions& options);

}  // namespace cobuild::worlds
