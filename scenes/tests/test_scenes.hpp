// A small valid scene for the loader's tests and helpers that patch it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes::test_scenes {

inline constexpr const char* kTestFile = "scenes/test/test.json";

// Four meshes, a texture, a cubemap, two materials, three objects (a crate parented to a lamp),
// a sun, a spot on the lamp, two cameras and a variant "night" (sun off, shiny made red).
nlohmann::ordered_json baseScene();

// baseScene() with an RFC 7386 merge patch applied, as text.
std::string patchedScene(const std::string& mergePatch);

// Loads text as kTestFile without reading images or model files.
Scene loadText(const std::string& text, const std::string& variant = "default");

// The message of the SceneError that loading text throws ("" if it loads).
std::string loadError(const std::string& text, const std::string& variant = "default");

}  // namespace truelight::scenes::test_scenes
