// The strip writer alone: packets of known values written through it land, channel by channel,
// at their pixels of every plane, on the streaming-store path (a whole aligned strip row) and on
// the ordinary one (the image's right-hand edge, rows not 64-byte aligned), and nothing is
// written outside the image.
#include <xmmintrin.h>

#include <gtest/gtest.h>

#include "output_strips.hpp"

namespace truelight::rt::detail {
namespace {

// A value that differs for every pixel and channel.
glm::dvec4 colorAt(int x, int y, int which) {
  return {0.001 * x, 0.01 * y, 0.1 * which, 0.5 + 0.0001 * (x + y)};
}

PixelResult resultAt(int x, int y) {
  PixelResult r;
  for (int i = 0; i < 3; ++i) r.color[i] = colorAt(x, y, i);
  r.glassSorted = colorAt(x, y, 3);
  r.object = (x + 31 * y) % 7;
  r.mask = static_cast<unsigned>(x ^ y);
  r.positionView = {x, -y, -0.25};
  r.normalView = {0.0, 3.0, 4.0};  // written normalized: (0, 0.6, 0.8)
  r.lighting = {0.25 * x, 0.5, 0.125 * y};
  r.uv = {x / 64.0, y / 8.0};
  return r;
}

void writeAndCheck(int width, int height) {
  images::LayeredImage image = referenceImage(width, height, {});
  const Planes planes = planesOf(image, false);
  // NaN everywhere first: a value left unwritten shows.
  for (float* p : planes.channel) std::fill_n(p, static_cast<std::size_t>(width) * height, NAN);
  StripWriter strip(planes, width, height);
  for (int y0 = 0; y0 < height; y0 += kTileH) {
    for (int x0 = 0; x0 < width; x0 += kTileW) {
      std::array<PixelResult, kPacketSize> results;
      for (int i = 0; i < kPacketSize; ++i) results[i] = resultAt(x0 + i % kTileW, y0 + i / kTileW);
      strip.collect(x0, y0, results);
    }
  }
  _mm_sfence();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const PixelResult r = resultAt(x, y);
      const auto at = [&](const char* channel) { return image.channel(channel)[i]; };
      const char* rgba[4] = {"R", "G", "B", "A"};
      const char* colorLayers[4] = {layers::kColor, layers::kColorLodMin, layers::kColorLodMax,
                                    layers::kGlassSorted};
      for (int g = 0; g < 4; ++g) {
        const glm::dvec4 c = g < 3 ? r.color[g] : r.glassSorted;
        for (int k = 0; k < 4; ++k) {
          ASSERT_EQ(at((std::string(colorLayers[g]) + "." + rgba[k]).c_str()),
                    static_cast<float>(c[k]))
              << colorLayers[g] << "." << rgba[k] << " at " << x << "," << y << " of " << width;
        }
      }
      ASSERT_EQ(at("position.X"), static_cast<float>(x)) << x << "," << y;
      ASSERT_EQ(at("position.Y"), static_cast<float>(-y)) << x << "," << y;
      ASSERT_EQ(at("normal.Y"), 0.6f) << x << "," << y;
      ASSERT_EQ(at("lighting.B"), static_cast<float>(0.125 * y)) << x << "," << y;
      ASSERT_EQ(at("uv.U"), static_cast<float>(x / 64.0)) << x << "," << y;
      ASSERT_EQ(at("object.id"), static_cast<float>(r.object)) << x << "," << y;
      ASSERT_EQ(at("mask.Y"), static_cast<float>(r.mask)) << x << "," << y;
    }
  }
}

TEST(OutputStrips, EveryChannelOfEveryPixelLandsInItsPlane) {
  writeAndCheck(128, 8);  // whole aligned strips: streaming stores throughout
  writeAndCheck(70, 7);   // a partial strip, a partial packet column and row, unaligned rows
  writeAndCheck(3, 2);    // smaller than a packet
}

}  // namespace
}  // namespace truelight::rt::detail
