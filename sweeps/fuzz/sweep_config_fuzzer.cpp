// libFuzzer target for the sweep configuration reader (sweeps/config.hpp): see
// sweeps/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_sweep_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  truelight::sweeps::fuzzing::parseSweepConfigText(
      std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
