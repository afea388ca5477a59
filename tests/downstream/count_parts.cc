// Loads a world with the installed cobuild::models and prints its size.
#include <cstdio>

#include "models/load.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const cobuild::models::World world = cobuild::models::LoadWorldOrBlueprintFile(argv[1]);
    std::printf("%s: %d parts\n", world.name.c_str(), world.blueprint->size());
  } catch (const cobuild::models::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
