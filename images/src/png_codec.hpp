// PNG through libpng: the 8-bit previews truelight writes, and the PNGs it reads (screenshots,
// images given to `truelight compare`).
#pragma once

#include <filesystem>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::images::detail {

// The largest PNG read: a side of at most kMaxPngSide pixels and at most kMaxPngPixels in all,
// refused from the header, before anything of the image's size is allocated.
inline constexpr unsigned kMaxPngSide = 16384;
inline constexpr unsigned long long kMaxPngPixels = 1ull << 28;

// `pixels` (interleaved 8-bit, `channels` 3 for RGB or 4 for RGBA, rows from the top) encoded as
// a PNG file's bytes. Throws ImageIoError naming `file` (used only in messages).
std::string encodePng(const std::filesystem::path& file, int width, int height, int channels,
                      const unsigned char* pixels);

// A PNG file's channels as float, each 8 or 16-bit value v read as v * (1 / (2^n - 1)), as
// stored (alpha not multiplied into the colours): R, G, B[, A] or Y[, A] in the layer "image".
// Palettes and transparency chunks become RGB(A) or Y and A; 1, 2 and 4-bit greys 8-bit.
// Throws ImageIoError naming `file`.
LayeredImage readPng(const std::filesystem::path& file);

}  // namespace truelight::images::detail
