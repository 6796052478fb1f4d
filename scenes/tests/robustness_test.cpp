// Always run, also without libFuzzer: the fuzz corpus, the project's scenes and mutations of
// them (truncations, byte flips with a fixed seed) go through the loader, and nothing but a
// SceneError may come out.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "fuzz_one_input.hpp"
#include "test_scenes.hpp"

namespace truelight::scenes {
namespace {

std::vector<std::string> seedTexts() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"scenes/fuzz/corpus", "scenes/street", "scenes/focused"}) {
    const std::filesystem::path dir = std::filesystem::path(TRUELIGHT_SOURCE_DIR) / folder;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<std::string> texts;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    texts.push_back(text.str());
  }
  texts.push_back(test_scenes::baseScene().dump(2));
  return texts;
}

// Runs one input; an exception other than SceneError fails the test with the input.
void expectOnlySceneErrors(const std::string& text, const std::string& what) {
  try {
    fuzzing::loadAllVariants(text);
  } catch (const std::exception& error) {
    ADD_FAILURE() << what << ": " << typeid(error).name() << ": " << error.what();
  } catch (...) {
    ADD_FAILURE() << what << ": a non-standard exception";
  }
}

TEST(Robustness, SeedsLoad) {
  const auto seeds = seedTexts();
  ASSERT_FALSE(seeds.empty());
  // The base scene (last) loads in both its variants.
  EXPECT_EQ(fuzzing::loadAllVariants(seeds.back()), 2);
}

TEST(Robustness, CorpusSeedsAreValidScenes) {
  const std::filesystem::path dir =
      std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "scenes/fuzz/corpus";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_GE(fuzzing::loadAllVariants(text.str()), 1);
  }
}

TEST(Robustness, TruncationsOnlyThrowSceneErrors) {
  for (const std::string& text : seedTexts()) {
    for (std::size_t length = 0; length < text.size(); length += 7) {
      expectOnlySceneErrors(text.substr(0, length), "truncated to " + std::to_string(length));
    }
  }
}

TEST(Robustness, ByteFlipsOnlyThrowSceneErrors) {
  std::mt19937 random(20240601u);
  const char interesting[] = "{}[]\",:0123456789-+.eE tfn\\/~";
  for (const std::string& text : seedTexts()) {
    if (text.empty()) continue;
    for (int round = 0; round < 300; ++round) {
      std::string mutated = text;
      const int flips = 1 + static_cast<int>(random() % 4);
      for (int i = 0; i < flips; ++i) {
        const std::size_t at = random() % mutated.size();
        if (random() % 2 == 0) {
          mutated[at] = static_cast<char>(mutated[at] ^ (1 << (random() % 8)));
        } else {
          mutated[at] = interesting[random() % (sizeof(interesting) - 1)];
        }
      }
      expectOnlySceneErrors(mutated, "mutation round " + std::to_string(round));
    }
  }
}

}  // namespace
}  // namespace truelight::scenes
