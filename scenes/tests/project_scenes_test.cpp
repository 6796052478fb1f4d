// Every scene the project ships loads, in every variant, with its images and models.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "truelight/scenes/scene_info.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes {
namespace {

std::vector<std::filesystem::path> projectSceneFiles() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"scenes/street", "scenes/focused"}) {
    const std::filesystem::path dir = std::filesystem::path(TRUELIGHT_SOURCE_DIR) / folder;
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".json") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ProjectScenes, EveryFileAndVariantLoads) {
  const auto files = projectSceneFiles();
  if (files.empty()) GTEST_SKIP() << "no scene files under scenes/street or scenes/focused yet";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    try {
      const Scene scene = loadScene(file);
      EXPECT_FALSE(scene.cameras.empty());
      const std::string summary = describeScene(scene);
      EXPECT_FALSE(summary.empty());
      if (std::getenv("TRUELIGHT_PRINT_SCENES") != nullptr) std::cout << summary << "\n";
      for (const std::string& variant : scene.variants) {
        SCOPED_TRACE(variant);
        const Scene patched = loadScene(file, variant);
        EXPECT_EQ(patched.variant, variant);
      }
    } catch (const SceneError& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

}  // namespace
}  // namespace truelight::scenes
