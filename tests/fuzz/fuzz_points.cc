// libFuzzer harness: a points file for `cobuild partition --points`. Parsed
// or refused with models::InputError; anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "controller/partition_experiment.h"
#include "models/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    cobuild::controller::ParsePointsCsv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const cobuild::models::InputError&) {
  }
  return 0;
}
