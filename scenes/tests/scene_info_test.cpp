// describeScene: names, counts, flags and lights in world space appear in the summary.
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/scenes/scene_info.hpp"

namespace truelight::scenes {
namespace {

TEST(SceneInfo, SummarizesObjectsLightsAndCameras) {
  const std::string text = describeScene(test_scenes::loadText(test_scenes::baseScene().dump()));
  for (const char* expected :
       {"scene test (scenes/test/test.json), variant default (variants: night)",
        "crate: mesh crate (12 triangles), material shiny, texture (white), parent lamp, outlined",
        "ground: mesh ground (2 triangles), material matte, texture grass",
        "grass: scenes/test/grass.png, wrap repeat, filter linear, mipmaps on, lodBias 0",
        "sun: direction [0, -1, 0]", "spot lampSpot (parent lamp): position [2, 3, 0]",
        "direction [0, -1, 0]", "main: position [0, 2, 6]", "skybox: sky"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected << "\n" << text;
  }
}

TEST(SceneInfo, SunOffInVariant) {
  const std::string text =
      describeScene(test_scenes::loadText(test_scenes::baseScene().dump(), "night"));
  EXPECT_NE(text.find("sun: off"), std::string::npos) << text;
  EXPECT_NE(text.find("variant night"), std::string::npos) << text;
}

}  // namespace
}  // namespace truelight::scenes
