// Images for textures and cubemaps, read by the project's own decoders (PNG with libpng, JPEG
// with libjpeg, BMP itself, EXR with OpenEXR), and the mip chain both renderers sample
// (docs/SCENE_FORMAT.md, "Textures" and "Limits").
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "truelight/scenes/limits.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::scenes {

inline constexpr int kMaxImageSize = 16384;
// Texel values must lie within this (and be finite): the lighting multiplies a texel by colours
// of up to 1e6 and sums 17 lights, which must stay finite in float.
inline constexpr double kLargestTexel = 1e6;

// What the images of one scene may still take, held as RGBA float (Limits::textureBytes).
class TextureBudget {
 public:
  explicit TextureBudget(std::uint64_t bytes) : left_(bytes), limit_(bytes) {}

  // Takes what a width x height image (with its mip chain when `mipmaps`) holds, or throws
  // AssetError("problem") with both sizes, the limit and the variable that raises it.
  void take(int width, int height, bool mipmaps);
  std::uint64_t left() const { return left_; }
  std::uint64_t limit() const { return limit_; }

 private:
  std::uint64_t left_;
  std::uint64_t limit_;
};

// The bytes a width x height image holds as RGBA float, with its mip chain when `mipmaps`.
std::uint64_t heldBytes(int width, int height, bool mipmaps);

// Reads subimage 0 of a PNG, JPEG, BMP or EXR file, recognised by its content (not its
// extension), as linear RGBA float, rows from top to bottom. Values are taken as stored (no sRGB
// decoding, no premultiplication by alpha); integer channels of n bits are scaled to [0, 1] as
// v * (1.0f / (2^n - 1)), as OpenImageIO converts them (within one ulp of v / 255 and exact for
// 0 and 255). One channel is grey (copied to RGB), two are grey and alpha; a missing alpha is 1.
// The header is read first: an image wider or taller than kMaxImageSize, or that would take
// `budget` past its limit (with its mip chain when `mipmaps`), is refused before a texel is
// decoded. Texels that are not finite or beyond kLargestTexel are refused with the first one's
// position and channel. Throws AssetError naming the file.
Image loadImage(const std::filesystem::path& file, TextureBudget& budget, bool mipmaps,
                std::uint64_t maxFileBytes);
// The same with the default Limits.
Image loadImage(const std::filesystem::path& file);

// The decoding part of loadImage, on bytes in memory (the message has no file name).
// `verifyChecksums` false skips PNG chunk checksums, for the fuzzer only.
Image decodeImage(std::string_view bytes, TextureBudget& budget, bool mipmaps,
                  bool verifyChecksums = true);

// The mip chain of level0, level0 first, down to 1x1 (one level for a 1x1 image). Each level is
// floor(w/2) x floor(h/2) (at least 1) and texel (x, y) is the mean of the texels (2x + i,
// 2y + j), i, j in {0, 1}, that exist in the level above: a box filter on floor sizes, so the
// last column of an odd width and the last row of an odd height do not reach the next level
// (5x3 -> 2x1 -> 1x1 reads columns 0..3 and rows 0..1 of level 0). The mean is summed in float
// in the order (0,0), (1,0), (0,1), (1,1).
std::vector<Image> buildMipChain(const Image& level0);
// The same, taking level0 over instead of copying it (a 4096 x 4096 level 0 is 256 MiB).
std::vector<Image> buildMipChain(Image&& level0);

// Six images, in OpenGL's face order +X, -X, +Y, -Y, +Z, -Z, that must be square and all of one
// size. Throws AssetError naming the face and the file.
std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files,
                                      TextureBudget& budget, std::uint64_t maxFileBytes);
std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files);

}  // namespace truelight::scenes
