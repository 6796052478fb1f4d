// libFuzzer target for the scene loader: any input may be refused with a SceneError; any other
// exception (which ends in std::terminate), a crash, a hang or a sanitizer report is a bug.
// Built only with TRUELIGHT_FUZZ=ON and clang; see README.md for the command.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_one_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  truelight::scenes::fuzzing::loadAllVariants(text);
  return 0;
}
