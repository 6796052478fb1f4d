// How much of the machine one scene may take (docs/SCENE_FORMAT.md, "Limits"). Every file a
// scene brings is checked against these before anything is allocated for it: a file's size before
// it is read, an image's header before its texels are decoded, a model's declared counts before
// its vertices are read.
#pragma once

#include <cstdint>
#include <string>

namespace truelight::scenes {

inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;

struct Limits {
  // The scene file itself (JSON); TRUELIGHT_MAX_SCENE_BYTES.
  std::uint64_t sceneFileBytes = 16 * kMiB;
  // Each model or image file a scene names; TRUELIGHT_MAX_FILE_BYTES.
  std::uint64_t assetFileBytes = 256 * kMiB;
  // Every texture (with its mip chain) and cubemap face together, as held in memory (RGBA
  // float, 16 bytes a texel); TRUELIGHT_MAX_TEXTURE_BYTES.
  std::uint64_t textureBytes = 1024 * kMiB;
  // Every mesh together, primitives and model files; TRUELIGHT_MAX_VERTICES and
  // TRUELIGHT_MAX_TRIANGLES.
  std::uint64_t vertices = std::uint64_t{1} << 23;
  std::uint64_t triangles = std::uint64_t{1} << 24;
};

// The defaults above, each replaced by its environment variable where that is set: a positive
// integer, optionally followed by K, M or G (binary multiples: 2M is 2097152). Throws SceneError
// naming the variable for anything else.
Limits limitsFromEnvironment();

// "16 MiB", "1.5 GiB", "300 bytes": for messages.
std::string byteCountText(std::uint64_t bytes);

}  // namespace truelight::scenes
