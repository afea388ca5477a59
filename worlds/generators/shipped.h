#pragma once
// The shipped worlds of the paper's evaluation (SPEC §9), as generators that
// write world files: users run them with other sizes (`cobuild generate`).

#include <optional>
#include <string>
#include <vector>

namespace cobuild::worlds {

/// Parameters of a generated world.
/// Parameters of a generated world; 0 takes the generator's default (the
/// size of the shipped file).
struct GenerateOptions {
  int size{0};    ///< blocks per side of a box, or stations of the airplane
  int layers{0};  ///< block layers, rows, or storeys of the airplane
  double hallway_width{0.0};  ///< m, the boxes' hallway; 0: the box and a 0.7 m lane each side
};

/// A generated world file and the files it refers to (meshes), each as a
/// path relative to the world file and its contents.
struct GeneratedWorld {
  std::string refused;  ///< why these options make no buildable world (then nothing else is set)
  std::string yaml;
  std::vector<std::pair<std::string, std::string>> files;
};

/// The names `cobuild generate` knows, with a line each.
std::vector<std::pair<std::string, std::string>> GeneratorNames();

/// The world of generator `name` (see GeneratorNames); nothing for an
/// unknown name.
std::optional<GeneratedWorld> GenerateWorld(const std::string& name, const GenerateOptions& options);

}  // namespace cobuild::worlds
