// Images for textures and cubemaps, read with OpenImageIO, and the mip chain both renderers
// sample (docs/SCENE_FORMAT.md, "Textures").
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "truelight/scenes/scene.hpp"

namespace truelight::scenes {

inline constexpr int kMaxImageSize = 16384;

// Reads subimage 0 of a PNG, JPEG, BMP or EXR file as linear RGBA float, rows from top to
// bottom. Values are taken as stored (no sRGB decoding, no premultiplication by alpha); integer
// formats are scaled to [0, 1] as OpenImageIO converts them: 8-bit v -> v * (1.0f / 255.0f),
// which is within one ulp of v / 255 and exact for 0 and 255. One channel is grey (copied to RGB),
// two are grey and alpha; a missing alpha is 1; channels past the fourth are ignored. Throws
// AssetError naming the file: missing, unreadable, empty, or wider or taller than kMaxImageSize.
Image loadImage(const std::filesystem::path& file);

// The mip chain of level0, level0 first, down to 1x1. Each level is floor(w/2) x floor(h/2)
// (at least 1) and texel (x, y) is the mean of the texels (2x + i, 2y + j), i, j in {0, 1}, that
// exist in the level above: a box filter on floor sizes, so the last column of an odd width and
// the last row of an odd height do not reach the next level (5x3 -> 2x1 -> 1x1 reads columns
// 0..3 and rows 0..1 of level 0). The mean is summed in float in the order (0,0), (1,0), (0,1),
// (1,1).
std::vector<Image> buildMipChain(const Image& level0);

// Six images, in OpenGL's face order +X, -X, +Y, -Y, +Z, -Z, that must be square and all of one
// size. Throws AssetError naming the face and the file.
std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files);

}  // namespace truelight::scenes
