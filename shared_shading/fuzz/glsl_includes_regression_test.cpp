// The include resolver fuzz target's body over its seeds and every finding kept in corpus/: each
// is flattened or refused with a GlslSourceError, nothing else (fuzz_glsl_includes.hpp).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "fuzz_glsl_includes.hpp"

namespace truelight::shading::fuzzing {
namespace {

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(GlslIncludesFuzzCorpus, EveryInputIsFlattenedOrRefusedCleanly) {
  const std::filesystem::path corpus =
      std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "shared_shading/fuzz/corpus";
  int inputs = 0, flattened = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(flattened += flattenAll(slurp(entry.path())));
    ++inputs;
  }
  EXPECT_GE(inputs, 4);
  EXPECT_GE(flattened, 2) << "the valid seeds must flatten";
  std::filesystem::remove_all(scratchFolder());
}

}  // namespace
}  // namespace truelight::shading::fuzzing
