// The decoders behind texture_io.cpp, one a format, all working on the file's bytes in memory.
// Each reads its format's header first and calls rules.checkSize with the image's size before it
// allocates or decodes a texel, so an image over the budget costs only its header. Integer
// texels v of an n-bit channel become v * (1.0f / (2^n - 1)), as OpenImageIO converts them.
// Every problem is thrown as AssetError("problem"); texture_io.cpp adds the file name.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "truelight/scenes/scene.hpp"

namespace truelight::scenes::detail {

struct DecodeRules {
  std::function<void(int width, int height)> checkSize;
  // The memory a decoder may take for itself beyond the image (libjpeg's coefficient buffers).
  std::uint64_t maxDecoderBytes = std::uint64_t{1} << 30;
  // PNG chunk checksums; only the fuzzer turns them off, to reach past the header.
  bool verifyChecksums = true;
};

// The image as RGBA float, and the name of the file's channel each of R, G, B, A came from ("R",
// "Y", "" for an alpha filled in as 1), for messages about texel values.
struct DecodedImage {
  Image image;
  std::array<std::string, 4> channels;
};

DecodedImage decodePng(std::string_view bytes, const DecodeRules& rules);
DecodedImage decodeJpeg(std::string_view bytes, const DecodeRules& rules);
DecodedImage decodeBmp(std::string_view bytes, const DecodeRules& rules);
DecodedImage decodeExr(std::string_view bytes, const DecodeRules& rules);

// Sets the image's size and allocates its texels (after checkSize).
void allocateImage(Image& image, int width, int height);

// Writes `channels` 1 to 4 values of one texel as RGBA (grey to RGB, a missing alpha 1).
inline void storeTexel(float* out, const float* in, int channels) {
  if (channels <= 2) {
    out[0] = out[1] = out[2] = in[0];
    out[3] = channels == 2 ? in[1] : 1.0f;
  } else {
    out[0] = in[0];
    out[1] = in[1];
    out[2] = in[2];
    out[3] = channels >= 4 ? in[3] : 1.0f;
  }
}

std::array<std::string, 4> channelNames(int channels);  // {"R", "G", "B", "A"} or grey's "Y"

}  // namespace truelight::scenes::detail
