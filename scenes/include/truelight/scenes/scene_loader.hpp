// Reads a scene file (docs/SCENE_FORMAT.md) into the Scene model, refusing anything the format
// does not allow: every problem throws SceneError (scene_error.hpp) with the file, the JSON
// pointer of the offending value and what is wrong.
//
// Choices the format leaves open, made here:
//  - Optional keys and their defaults: lights.globalAmbient (0), lights.sun (absent = off, like
//    null), lights.spots ({}); sun colours (0); spot colours (0), exponent (0), openingAngle
//    (45), enabled (true), parent (world); camera yaw/pitch (0), fovY (70), near (0.1), far
//    (100); camera position and sun/spot position and direction are required.
//  - A group node (no mesh) may not name a material or a texture.
//  - Names (the keys of meshes, textures, objects...) must not be empty.
//  - Every number must be finite as a float (|x| <= 3.4e38); counts must be integers.
//  - Sun and spot directions and rotation axes are stored normalized.
//  - A vertex colour is [r, g, b, a] or one number (grey, alpha 1); each component >= 0.
//  - uvRepeat components must be > 0.
//  - Everything a scene brings is bounded by Limits (limits.hpp, docs/SCENE_FORMAT.md "Limits"):
//    the scene file's size, each model and image file's size, the vertices and triangles of all
//    its meshes together (the format's own limits would allow a 4096 x 4096 sphere), and the
//    bytes of all its images as held, mip chains included. Each is checked before the memory is
//    allocated: files by their size, images by their header, models by their declared counts.
//  - Duplicate keys in an object are refused, and so is nesting deeper than kMaxJsonDepth.
//  - A JSON syntax error is reported as `FILE:LINE:COLUMN: /pointer: problem`.
//  - Objects are ordered so that every parent comes before its children: each object keeps its
//    place in file order unless one of its ancestors comes later in the file, in which case the
//    ancestors are moved up to just before it (outermost first).
//  - A variant must be an object (a merge patch), may not be named "default", and may not
//    itself contain "variants". Loading one variant validates that variant only.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "truelight/scenes/limits.hpp"
#include "truelight/scenes/scene.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {

inline constexpr const char* kSceneFormat = "truelight-scene/1";
inline constexpr int kMaxCount = 4096;    // segments, rings, subdivisions
inline constexpr int kMaxJsonDepth = 64;  // nesting of arrays and objects

struct LoadOptions {
  // false: textures and cubemaps keep their file and sampler but no texels (levels empty,
  // faces 0x0), so nothing but the scene text is read.
  bool loadImages = true;
  // false: meshes given by a file are left empty (a name and no vertices).
  bool loadMeshFiles = true;
  // The limits to load under; absent, limitsFromEnvironment() (the defaults, or the environment
  // variables that replace them).
  std::optional<Limits> limits = std::nullopt;
};

// Loads `file`, patched by `variant` ("default": unpatched). Relative paths inside are relative
// to the file's folder; error messages name the file as given here. Only a regular file is
// read, and only when it is within Limits::sceneFileBytes (input_file.hpp).
Scene loadScene(const std::filesystem::path& file, const std::string& variant = "default",
                const LoadOptions& options = {});

// The same from text already in memory; `virtualPath` names it in errors, and its folder is
// where relative paths are resolved.
Scene loadSceneFromString(const std::string& text, const std::filesystem::path& virtualPath,
                          const std::string& variant = "default", const LoadOptions& options = {});

}  // namespace truelight::scenes
