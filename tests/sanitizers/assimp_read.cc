// The least a program can do with assimp: read one file. Built with
// -fsanitize=address, LeakSanitizer reports what libassimp itself leaks on
// tests/sanitizers/truncated.obj (an OBJ cut short, found by the mesh
// fuzzer): 1360 bytes in 4 blocks, all allocated inside libassimp, the same
// the fuzzer reported. The reason for leak:libassimp.so in lsan.supp
// (scripts/sanitize.sh checks it).
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(argv[1], aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  std::printf("%s\n", scene != nullptr ? "loaded" : importer.GetErrorString());
  return 0;
}
