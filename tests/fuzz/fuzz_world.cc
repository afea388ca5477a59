// libFuzzer harness: a world or blueprint file's text. Every input is loaded
// or refused with models::InputError (a FILE:LINE:COL message); any other
// exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "models/error.h"
#include "models/load.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    cobuild::models::LoadWorldText(text, "fuzz.yaml", COBUILD_FUZZ_DATA);
  } catch (const cobuild::models::InputError&) {
  }
  try {
    cobuild::models::LoadBlueprintText(text, "fuzz.yaml", COBUILD_FUZZ_DATA);
  } catch (const cobuild::models::InputError&) {
  }
  return 0;
}
