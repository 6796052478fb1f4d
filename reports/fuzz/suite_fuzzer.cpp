// libFuzzer target for the gate's suite loader (reports/suite.hpp): see reports/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_ci_inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  truelight::reports::fuzzing::parseSuiteText(
      std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
