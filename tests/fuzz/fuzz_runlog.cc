// libFuzzer harness: a run log (`cobuild render RUNLOG`) of a run of the
// hallway world, read from a temporary file as the CLI reads it. Read or
// refused with models::InputError; anything else is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "cli/replay.h"
#include "models/error.h"
#include "models/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const cobuild::models::World world =
      cobuild::models::LoadWorldFile(COBUILD_FUZZ_WORLDS "/examples/hallway_world.yaml");
  const std::string path = "/tmp/cobuild_fuzz_log_" + std::to_string(getpid()) + ".csv";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const auto events = cobuild::cli::Replay::ReadLog(path, world);
    const cobuild::cli::Replay replay(world, events);
    replay.At(0.5 * replay.end_time());
  } catch (const cobuild::models::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
