// The body of the scene loader's fuzz target, shared with the always-run robustness test
// (scenes/tests/robustness_test.cpp): load the text as a scene without reading any file, then
// each of its variants. A SceneError is the only way the loader may refuse an input.
#pragma once

#include <string>

#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes::fuzzing {

// Small enough that a fuzzer's input cannot spend its time building huge meshes.
inline constexpr std::size_t kFuzzMaxPrimitiveVertices = std::size_t{1} << 16;

// Returns the number of scenes (default + variants) that loaded. Any exception other than
// SceneError escapes: the callers treat that as a bug.
inline int loadAllVariants(const std::string& text) {
  LoadOptions options;
  options.loadImages = false;
  options.loadMeshFiles = false;
  options.limits = Limits{};
  options.limits->vertices = kFuzzMaxPrimitiveVertices;
  int loaded = 0;
  try {
    const Scene scene = loadSceneFromString(text, "fuzz/input.json", "default", options);
    ++loaded;
    for (const std::string& variant : scene.variants) {
      try {
        loadSceneFromString(text, "fuzz/input.json", variant, options);
        ++loaded;
      } catch (const SceneError&) {
      }
    }
  } catch (const SceneError&) {
  }
  return loaded;
}

}  // namespace truelight::scenes::fuzzing
