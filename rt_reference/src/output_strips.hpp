// The frame's output: each packet's values gathered strip by strip and written into the image's
// planes with streaming stores; the readings layers alike.
#pragma once

#if defined(__AVX__)
#include <immintrin.h>
#endif
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "packet_pass.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/rt_reference/readings.hpp"

namespace truelight::rt::detail {

// The frame's output channels, in the order colours() and auxiliaryValues() give them; the mask
// is the last.
constexpr int kPlaneCount = 29;

struct Planes {
  float* channel[kPlaneCount];
  float* supersampled[4];
};

// One pixel's output in the order of Planes::channel: first the four RGBA colours (channels 0 ..
// kColourChannels - 1, each colour's R, G, B, A), then, through put(k, value), the others (k =
// kColourChannels .. kPlaneCount - 1).
constexpr int kColours = 4, kColourChannels = 4 * kColours;

inline std::array<const glm::dvec4*, kColours> colours(const PixelResult& r) {
  return {&r.color[0], &r.color[1], &r.color[2], &r.glassSorted};
}

template <class Put>
void auxiliaryValues(const PixelResult& r, const Put& put) {
  int k = kColourChannels;
  // Where nothing was drawn the auxiliary layers keep their clear value, 0.
  const bool drawn = r.object >= 0;
  glm::dvec3 n(0.0);
  if (drawn && !r.zeroNormal) {
    const double length = glm::length(r.normalView);
    n = length > 0.0 ? r.normalView / length : glm::dvec3(0.0, 1.0, 0.0);
  }
  for (int i = 0; i < 3; ++i) put(k++, drawn ? static_cast<float>(r.positionView[i]) : 0.0f);
  for (int i = 0; i < 3; ++i) put(k++, static_cast<float>(n[i]));
  for (int i = 0; i < 3; ++i) put(k++, drawn ? static_cast<float>(r.lighting[i]) : 0.0f);
  put(k++, drawn ? static_cast<float>(r.uv.x) : 0.0f);
  put(k++, drawn ? static_cast<float>(r.uv.y) : 0.0f);
  put(k++, static_cast<float>(r.object));
  put(k++, static_cast<float>(r.mask));
  assert(k == kPlaneCount);
}

// The packets' values, gathered strip by strip (kStripPackets packets side by side: each plane's
// row of a strip is four 64-byte cache lines) and written from there straight into the planes.
// A whole aligned strip row goes with streaming stores (the planes are not read back by the
// frame, and an ordinary store would read each line before writing it); the caller fences. Other
// rows (a plane not 64-byte aligned, the image's right-hand edge) take ordinary stores. Four
// lines a row rather than one: the 116 rows of a flush are written as runs of 256 bytes, which
// the streaming stores reach memory faster with (2 threads: the frame 2 to 3.5% faster; 8 lines
// were slower again, their 59 KB strip beyond the first-level cache).
class StripWriter {
 public:
  StripWriter(const Planes& planes, int width, int height)
      : planes_(planes), width_(width), height_(height) {}

  // Packet (x0, y0); packets come left to right along each row of packets. The colours of a
  // row's four pixels go as one 4x4 transpose each: a channel's four values, one store.
  void collect(int x0, int y0, const std::array<PixelResult, kPacketSize>& results) {
    static_assert(kTileW == 4, "a packet's row is one transpose of four pixels");
    const int slot = (x0 / kTileW) % kStripPackets;
    for (int y = 0; y < kTileH; ++y) {
      const PixelResult* row = &results[static_cast<std::size_t>(y) * kTileW];
      for (int g = 0; g < kColours; ++g) {
        __m128 v[kTileW];  // pixel p's RGBA as floats, rounded as static_cast<float> rounds
        for (int p = 0; p < kTileW; ++p) {
          const double* d = &(*colours(row[p])[g])[0];
          v[p] = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(d)), _mm_cvtpd_ps(_mm_loadu_pd(d + 2)));
        }
        _MM_TRANSPOSE4_PS(v[0], v[1], v[2], v[3]);  // v[i]: channel i of the four pixels
        for (int i = 0; i < 4; ++i) _mm_store_ps(&strip_[4 * g + i][y][slot * kTileW], v[i]);
      }
      for (int p = 0; p < kTileW; ++p) {
        auxiliaryValues(row[p], [&](int k, float v) { strip_[k][y][slot * kTileW + p] = v; });
      }
    }
    if (slot == kStripPackets - 1 || x0 + kTileW >= width_) flush(x0 - slot * kTileW, y0);
  }

 private:
  static constexpr int kStripPackets = 16;
  static constexpr int kStripWidth = kStripPackets * kTileW;
  static_assert(kStripWidth * sizeof(float) % 64 == 0, "a strip's row is whole cache lines");

  void flush(int x0, int y0) {
    const int columns = std::min(kStripWidth, width_ - x0), rows = std::min(kTileH, height_ - y0);
    for (int y = 0; y < rows; ++y) {
      const std::size_t offset = static_cast<std::size_t>(y0 + y) * width_ + x0;
      for (int k = 0; k < kPlaneCount; ++k) {
        const float* from = strip_[k][y];
        float* to = planes_.channel[k] + offset;
        if (columns == kStripWidth && reinterpret_cast<std::uintptr_t>(to) % 64 == 0) {
#if defined(__AVX__)
          for (int i = 0; i < kStripWidth; i += 8) {
            _mm256_stream_ps(to + i, _mm256_load_ps(from + i));
          }
#else
          for (int i = 0; i < kStripWidth; i += 4) _mm_stream_ps(to + i, _mm_load_ps(from + i));
#endif
        } else {
          std::copy_n(from, columns, to);
        }
      }
    }
  }

  const Planes& planes_;
  int width_, height_;
  alignas(64) float strip_[kPlaneCount][kTileH][kStripWidth];
};

// Calls put(i, index) for each sample i of the packet at (x0, y0) that lies in the image, with
// the index of its pixel in a row-major plane `width` wide: row by row, no test per pixel.
template <class Put>
void forEachPixelOf(int x0, int y0, int width, int height, const Put& put) {
  const int columns = std::min(kTileW, width - x0), rows = std::min(kTileH, height - y0);
  for (int y = 0; y < rows; ++y) {
    const std::size_t row = static_cast<std::size_t>(y0 + y) * width + x0;
    for (int x = 0; x < columns; ++x) put(y * kTileW + x, row + x);
  }
}

// A pixel's readings layers through put(k, value), k in readingPlanesOf's order; one that no
// reading changes has zero deltas and the bounds its colour.
template <class Put>
void readingValues(const PixelResult& r, const Put& put) {
  const ReadingValues& v = *r.readings;
  std::size_t k = 0;
  const auto rgb = [&](const glm::dvec3& c) {
    for (int channel = 0; channel < 3; ++channel) put(k++, static_cast<float>(c[channel]));
  };
  if (!v.active) {
    for (int i = 0; i < 3 * (kLinearReadingCount + kLocalReadingCount); ++i) put(k++, 0.0f);
    rgb(rgbOf(r.color[0]));
    rgb(rgbOf(r.color[0]));
    return;
  }
  for (const glm::dvec3& d : v.delta) rgb(d);
  for (const glm::dvec3& d : v.local) rgb(d);
  rgb(v.low);
  rgb(v.high);
}

// The readings layers' values gathered strip by strip, as StripWriter gathers the others, and
// written into their planes row by row: stored pixel by pixel, each into 63 planes, they took
// longer than the rest of the frame.
class ReadingStripWriter {
 public:
  ReadingStripWriter(const std::vector<float*>& planes, int width, int height)
      : planes_(planes),
        width_(width),
        height_(height),
        strip_(planes.size() * kTileH * kRowStride) {}

  void collect(int x0, int y0, const std::array<PixelResult, kPacketSize>& results) {
    const int slot = (x0 / kTileW) % kStripPackets;
    for (int i = 0; i < kPacketSize; ++i) {
      const std::size_t row = static_cast<std::size_t>(i / kTileW);
      const std::size_t column = static_cast<std::size_t>(slot * kTileW + i % kTileW);
      readingValues(results[i], [&](std::size_t k, float v) {
        strip_[(k * kTileH + row) * kRowStride + column] = v;
      });
    }
    if (slot == kStripPackets - 1 || x0 + kTileW >= width_) flush(x0 - slot * kTileW, y0);
  }

 private:
  static constexpr int kStripPackets = 16;
  static constexpr int kStripWidth = kStripPackets * kTileW;
  // A row of the strip is 4 floats longer than its pixels: planes 1 KB apart would map a
  // pixel's 63 values onto 4 of the first-level cache's 64 sets (measured: the frame 3.2x the
  // frame without the readings layers, 2.3x with the padding).
  static constexpr std::size_t kRowStride = kStripWidth + 4;

  void flush(int x0, int y0) {
    const int columns = std::min(kStripWidth, width_ - x0), rows = std::min(kTileH, height_ - y0);
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      for (int y = 0; y < rows; ++y) {
        std::copy_n(&strip_[(k * kTileH + static_cast<std::size_t>(y)) * kRowStride], columns,
                    planes_[k] + static_cast<std::size_t>(y0 + y) * width_ + x0);
      }
    }
  }

  const std::vector<float*>& planes_;
  int width_, height_;
  std::vector<float> strip_;
};

float* plane(images::LayeredImage& image, const char* layer, const char* channel);
Planes planesOf(images::LayeredImage& image, bool supersampled);
// The frame's layers: the reference's (render_layers.hpp), and the readings layers where asked.
images::LayeredImage referenceImage(int width, int height, const ReferenceSettings& settings);
// The readings layers' planes in readingLayerNames' order, R, G, B each (none without them).
std::vector<float*> readingPlanesOf(images::LayeredImage& image, const ReferenceSettings& settings);

}  // namespace truelight::rt::detail
