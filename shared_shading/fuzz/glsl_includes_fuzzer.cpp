// libFuzzer target for the GLSL include resolver: see shared_shading/fuzz/README.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_glsl_includes.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  truelight::shading::fuzzing::flattenAll(
      std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
