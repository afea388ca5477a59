// libFuzzer harness: a mesh file (assimp reads files by name: the input is
// written to a temporary file, its first byte choosing the format). Loaded or
// refused with models::InputError; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "models/error.h"
#include "models/mesh_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kFormats[] = {".obj", ".stl", ".ply", ".gltf"};
  const std::string path = "/tmp/cobuild_fuzz_mesh_" + std::to_string(getpid()) + kFormats[data[0] % 4];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    cobuild::models::LoadMesh(path, 1.0, {"fuzz.yaml", 1, 1});
  } catch (const cobuild::models::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
