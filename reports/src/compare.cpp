#include "truelight/reports/compare.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "truelight/images/render_layers.hpp"

namespace truelight::reports {

namespace {

// An error that stands for a non-finite colour: larger than any threshold, finite in JSON.
constexpr float kNonFiniteError = 1e9f;

const std::array<std::string, 3> kRgb{"R", "G", "B"};

// mask.Y's meaning (images/render_layers.hpp, layers::mask), an EXR header attribute.

// The loops over pixels run on TBB's threads in fixed blocks of rows: sums kept per block and
// added in block order come out the same on every run, whatever the threads did.
constexpr int kRowsPerBlock = 8;

int rowBlocks(int h) {
  return (h + kRowsPerBlock - 1) / kRowsPerBlock;
}

// Calls body(block, firstRow, endRow) for every block of rows, in parallel.
template <class Body>
void forEachRowBlock(int h, const Body& body) {
  tbb::parallel_for(0, rowBlocks(h), [&](int b) {
    body(b, b * kRowsPerBlock, std::min(h, (b + 1) * kRowsPerBlock));
  });
}

std::string channelOf(const char* layer, const std::string& c) {
  return std::string(layer) + "." + c;
}

// A reading's layer's plane for channel c (R, G or B), or none; throws BadImages where the
// reference has no such layer.
const float* readingPlane(const images::LayeredImage& reference, const std::string& layer, int c) {
  if (layer.empty()) return nullptr;
  const std::string name = layer + "." + kRgb[c];
  if (!reference.hasChannel(name)) {
    throw BadImages("the reference has no layer " + layer +
                    " (a reading's layer: rendered with the readings layers?)");
  }
  return reference.channel(name).data();
}

// What the reference accepts at a pixel, channel by channel: its colour widened to its LOD
// range layers (a GL implementation may sample anywhere in between) and to the reading's bounds,
// moved by the reading's delta, then clamped to [0, 1] as an 8-bit framebuffer stores it.
struct IntervalSources {
  const float* color[3] = {};
  const float* lodMin[3] = {};
  const float* lodMax[3] = {};
  const float* boundsMin[3] = {};
  const float* boundsMax[3] = {};
  const float* delta[3] = {};

  IntervalSources(const images::LayeredImage& reference, const ReadingView& reading) {
    const bool lod = reference.hasChannel(channelOf(images::layers::kColorLodMin, "R")) &&
                     reference.hasChannel(channelOf(images::layers::kColorLodMax, "R"));
    for (int c = 0; c < 3; ++c) {
      color[c] = reference.channel(channelOf(images::layers::kColor, kRgb[c])).data();
      if (lod) {
        lodMin[c] = reference.channel(channelOf(images::layers::kColorLodMin, kRgb[c])).data();
        lodMax[c] = reference.channel(channelOf(images::layers::kColorLodMax, kRgb[c])).data();
      }
      boundsMin[c] = readingPlane(reference, reading.boundsMin, c);
      boundsMax[c] = readingPlane(reference, reading.boundsMax, c);
      delta[c] = readingPlane(reference, reading.delta, c);
    }
  }

  void at(int c, std::size_t q, float& lo, float& hi) const {
    lo = hi = color[c][q];
    if (lodMin[c]) {
      lo = std::min({lo, lodMin[c][q], lodMax[c][q]});
      hi = std::max({hi, lodMin[c][q], lodMax[c][q]});
    }
    if (boundsMin[c]) lo = std::min(lo, boundsMin[c][q]);
    if (boundsMax[c]) hi = std::max(hi, boundsMax[c][q]);
    if (delta[c]) {
      lo += delta[c][q];
      hi += delta[c][q];
    }
    lo = std::clamp(lo, 0.0f, 1.0f);
    hi = std::clamp(hi, 0.0f, 1.0f);
  }
};

// The reference's accepted colour interval per pixel and channel (IntervalSources::at).
struct Intervals {
  std::array<images::Plane, 3> lo, hi;
};

Intervals referenceIntervals(const images::LayeredImage& reference, const ReadingView& reading) {
  Intervals out;
  const IntervalSources sources(reference, reading);
  const int w = reference.width();
  const std::size_t n = static_cast<std::size_t>(w) * reference.height();
  for (int c = 0; c < 3; ++c) {
    out.lo[c].resize(n);
    out.hi[c].resize(n);
    forEachRowBlock(reference.height(), [&](int, int y0, int y1) {
      for (std::size_t i = std::size_t(y0) * w; i < std::size_t(y1) * w; ++i) {
        sources.at(c, i, out.lo[c][i], out.hi[c][i]);
      }
    });
  }
  return out;
}

// The colour of the image at pixel i as three pointers into its planes.
struct Rgb {
  const float* c[3];
  Rgb(const images::LayeredImage& image) {
    for (int k = 0; k < 3; ++k)
      c[k] = image.channel(channelOf(images::layers::kColor, kRgb[k])).data();
  }
  explicit Rgb(const std::array<images::Plane, 4>& planes) {
    for (int k = 0; k < 3; ++k) c[k] = planes[k].data();
  }
};

// The raster's colour as the framebuffer stores it; no finite value for a non-finite one.
bool storedColor(const Rgb& raster, std::size_t p, float (&v)[3]) {
  for (int k = 0; k < 3; ++k) {
    v[k] = raster.c[k][p];
    if (!std::isfinite(v[k])) return false;
    v[k] = std::clamp(v[k], 0.0f, 1.0f);
  }
  return true;
}

float distanceToInterval(const Rgb& raster, std::size_t p, const Intervals& iv, std::size_t q) {
  float v[3];
  if (!storedColor(raster, p, v)) return kNonFiniteError;
  float worst = 0.0f;
  for (int k = 0; k < 3; ++k) worst = std::max({worst, iv.lo[k][q] - v[k], v[k] - iv.hi[k][q]});
  return worst;
}

float neighbourhoodDistance(const Rgb& raster, int x, int y, int w, int h, const Intervals& iv) {
  const std::size_t p = static_cast<std::size_t>(y) * w + x;
  float best = distanceToInterval(raster, p, iv, p);
  for (int dy = -1; dy <= 1 && best > 0.0f; ++dy) {
    const int yy = y + dy;
    if (yy < 0 || yy >= h) continue;
    for (int dx = -1; dx <= 1; ++dx) {
      const int xx = x + dx;
      if (xx < 0 || xx >= w || (dx == 0 && dy == 0)) continue;
      best =
          std::min(best, distanceToInterval(raster, p, iv, static_cast<std::size_t>(yy) * w + xx));
    }
  }
  return best;
}

void checkComparable(const images::LayeredImage& raster, const images::LayeredImage& reference) {
  if (raster.width() != reference.width() || raster.height() != reference.height()) {
    throw BadImages("the images differ in size: " + std::to_string(raster.width()) + "x" +
                    std::to_string(raster.height()) + " against " +
                    std::to_string(reference.width()) + "x" + std::to_string(reference.height()));
  }
  for (const auto* image : {&raster, &reference}) {
    for (const std::string& name : colorChannels()) {
      if (!image->hasChannel(name)) {
        throw BadImages(
            std::string(image == &raster ? "the first (raster)" : "the second (reference)") +
            " image has no channel " + name + " (a truelight render has color.RGBA)");
      }
    }
  }
}

// Sums for one set of pixels, turned into ErrorStats at the end.
struct Accumulator {
  long long n = 0;
  double sum = 0.0, sumSq = 0.0;
  long long over = 0;
  ErrorStats stats;

  void add(float e, double threshold, std::size_t p, int w, const Rgb& raster, const Rgb& ref) {
    ++n;
    sum += e;
    sumSq += double(e) * e;
    if (e > threshold) ++over;
    if (e > stats.max || stats.maxX < 0) {
      stats.max = e;
      stats.maxX = static_cast<int>(p % w);
      stats.maxY = static_cast<int>(p / w);
      for (int k = 0; k < 3; ++k) {
        stats.maxRaster[k] = raster.c[k][p];
        stats.maxReference[k] = ref.c[k][p];
      }
    }
  }
  // Adds the sums of pixels that come after this one's (the first maximum stays).
  void merge(const Accumulator& later) {
    n += later.n;
    sum += later.sum;
    sumSq += later.sumSq;
    over += later.over;
    if (later.stats.maxX >= 0 && (stats.maxX < 0 || later.stats.max > stats.max)) {
      stats = later.stats;
    }
  }
  ErrorStats finish() const {
    ErrorStats s = stats;
    s.pixels = n;
    if (n == 0) return s;
    s.mean = sum / n;
    s.rms = std::sqrt(sumSq / n);
    s.psnr = s.rms > 0.0 ? std::min(200.0, -20.0 * std::log10(s.rms)) : 200.0;
    s.fractionOver = double(over) / n;
    return s;
  }
};

// The reference's colour under the reading: its colour plus the reading's delta (RGBA; alpha as
// it is).
std::array<images::Plane, 4> colorUnder(const images::LayeredImage& reference,
                                        const ReadingView& reading) {
  std::array<images::Plane, 4> out;
  for (int c = 0; c < 4; ++c) {
    out[c] = reference.channel(channelOf(images::layers::kColor, c < 3 ? kRgb[c] : "A"));
    const float* delta = c < 3 ? readingPlane(reference, reading.delta, c) : nullptr;
    if (!delta) continue;
    for (std::size_t i = 0; i < out[c].size(); ++i) out[c][i] += delta[i];
  }
  return out;
}

void addErrorLayers(ViewComparison& out, const images::LayeredImage& raster,
                    const std::array<images::Plane, 4>& referenceColor, const float* mask) {
  images::LayeredImage& L = out.layers;
  const std::size_t n = static_cast<std::size_t>(out.width) * out.height;
  L.addLayer("raster", {"R", "G", "B", "A"});
  L.addLayer("reference", {"R", "G", "B", "A"});
  const char* rgba[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    L.channel(std::string("raster.") + rgba[c]) =
        raster.channel(channelOf(images::layers::kColor, rgba[c]));
    L.channel(std::string("reference.") + rgba[c]) = referenceColor[c];
  }
  L.addLayer("diff", {"R", "G", "B"});
  L.addLayer("absdiff", {"R", "G", "B"});
  L.addLayer("relerr", {"Y"});
  L.addLayer("error", {"Y"});
  // The heat map, what the file is for, is the layer a plain viewer shows first.
  L.addLayer(images::kDefaultLayer, {"R", "G", "B"});
  L.addLayer("mask", {"Y"});
  float* rel = L.channel("relerr.Y").data();
  const float *r[3], *f[3];
  float *d[3], *a[3], *heat[3];
  for (int k = 0; k < 3; ++k) {
    r[k] = L.channel("raster." + kRgb[k]).data();
    f[k] = L.channel("reference." + kRgb[k]).data();
    d[k] = L.channel("diff." + kRgb[k]).data();
    a[k] = L.channel("absdiff." + kRgb[k]).data();
    heat[k] = L.channel(std::string(images::kDefaultLayer) + "." + kRgb[k]).data();
  }
  L.channel("error.Y").assign(out.error.begin(), out.error.end());
  std::copy(mask, mask + n, L.channel("mask.Y").begin());
  // Single-channel layers are `.Y`, as viewers expect; what a value means is in the header.
  L.setAttribute("layer.mask.Y", images::layers::mask::kMeaning);
  const std::size_t w = static_cast<std::size_t>(out.width);
  forEachRowBlock(out.height, [&](int, int y0, int y1) {
    for (std::size_t i = y0 * w; i < y1 * w; ++i) {
      for (int k = 0; k < 3; ++k) {
        d[k][i] = r[k][i] - f[k][i];
        a[k][i] = std::abs(d[k][i]);
        rel[i] = std::max(rel[i], a[k][i] / std::max(std::abs(f[k][i]), 1e-2f));
      }
      const auto h = heatColor(out.error[i]);
      for (int k = 0; k < 3; ++k) heat[k][i] = h[k];
    }
  });
}

bool hasAll(const images::LayeredImage& image, const char* layer,
            std::initializer_list<const char*> cs) {
  for (const char* c : cs) {
    if (!image.hasChannel(std::string(layer) + "." + c)) return false;
  }
  return true;
}

void addAuxLayers(ViewComparison& out, const images::LayeredImage& raster,
                  const images::LayeredImage& reference) {
  const std::string id = channelOf(images::layers::kObject, "id");
  if (!raster.hasChannel(id) || !reference.hasChannel(id) ||
      !hasAll(raster, images::layers::kNormal, {"X", "Y", "Z"}) ||
      !hasAll(reference, images::layers::kNormal, {"X", "Y", "Z"}) ||
      !hasAll(raster, images::layers::kPosition, {"X", "Y", "Z"}) ||
      !hasAll(reference, images::layers::kPosition, {"X", "Y", "Z"}) ||
      !hasAll(raster, images::layers::kUv, {"U", "V"}) ||
      !hasAll(reference, images::layers::kUv, {"U", "V"})) {
    return;
  }
  AuxStats& s = out.aux;
  s.present = true;
  images::LayeredImage& L = out.layers;
  L.addLayer("normalAngle", {"Y"});
  L.setAttribute("layer.normalAngle.Y",
                 "degrees between the raster's and the reference's view-space normals (0 where "
                 "both sides show the sky or they show different objects)");
  L.addLayer("positionError", {"Y"});
  L.addLayer("uvError", {"Y"});
  L.addLayer("objectMismatch", {"Y"});
  const auto& ra = raster.channel(id);
  const auto& fa = reference.channel(id);
  auto ch = [](const images::LayeredImage& im, const char* layer, const char* c) {
    return im.channel(std::string(layer) + "." + c).data();
  };
  const float* rn[3] = {ch(raster, images::layers::kNormal, "X"),
                        ch(raster, images::layers::kNormal, "Y"),
                        ch(raster, images::layers::kNormal, "Z")};
  const float* fn[3] = {ch(reference, images::layers::kNormal, "X"),
                        ch(reference, images::layers::kNormal, "Y"),
                        ch(reference, images::layers::kNormal, "Z")};
  const float* rp[3] = {ch(raster, images::layers::kPosition, "X"),
                        ch(raster, images::layers::kPosition, "Y"),
                        ch(raster, images::layers::kPosition, "Z")};
  const float* fp[3] = {ch(reference, images::layers::kPosition, "X"),
                        ch(reference, images::layers::kPosition, "Y"),
                        ch(reference, images::layers::kPosition, "Z")};
  const float* ru[2] = {ch(raster, images::layers::kUv, "U"), ch(raster, images::layers::kUv, "V")};
  const float* fu[2] = {ch(reference, images::layers::kUv, "U"),
                        ch(reference, images::layers::kUv, "V")};
  auto& angle = L.channel("normalAngle.Y");
  auto& pos = L.channel("positionError.Y");
  auto& uv = L.channel("uvError.Y");
  auto& mismatch = L.channel("objectMismatch.Y");
  // Per block of rows: the sums (in the mean fields), the maxima, the mismatches and the number
  // of pixels where both sides drew the same object.
  struct Partial {
    AuxStats stats;
    long long same = 0;
  };
  std::vector<Partial> blocks(static_cast<std::size_t>(rowBlocks(out.height)));
  const std::size_t w = static_cast<std::size_t>(out.width);
  forEachRowBlock(out.height, [&](int b, int y0, int y1) {
    AuxStats& t = blocks[b].stats;
    for (std::size_t i = y0 * w; i < y1 * w; ++i) {
      if (ra[i] != fa[i]) {
        mismatch[i] = 1.0f;
        ++t.objectMismatches;
        continue;
      }
      if (fa[i] < 0.0f) continue;  // the sky on both sides
      ++blocks[b].same;
      double dot = 0.0, lr = 0.0, lf = 0.0, dp = 0.0;
      for (int k = 0; k < 3; ++k) {
        dot += double(rn[k][i]) * fn[k][i];
        lr += double(rn[k][i]) * rn[k][i];
        lf += double(fn[k][i]) * fn[k][i];
        dp += (double(rp[k][i]) - fp[k][i]) * (double(rp[k][i]) - fp[k][i]);
      }
      const double cosA =
          (lr > 0 && lf > 0) ? std::clamp(dot / std::sqrt(lr * lf), -1.0, 1.0) : 1.0;
      angle[i] = static_cast<float>(std::acos(cosA) * 180.0 / 3.14159265358979323846);
      pos[i] = static_cast<float>(std::sqrt(dp));
      uv[i] = std::hypot(ru[0][i] - fu[0][i], ru[1][i] - fu[1][i]);
      t.meanNormalAngleDeg += angle[i];
      t.maxNormalAngleDeg = std::max(t.maxNormalAngleDeg, double(angle[i]));
      t.meanPositionError += pos[i];
      t.maxPositionError = std::max(t.maxPositionError, double(pos[i]));
      t.meanUvError += uv[i];
      t.maxUvError = std::max(t.maxUvError, double(uv[i]));
    }
  });
  long long same = 0;
  for (const Partial& block : blocks) {
    const AuxStats& t = block.stats;
    same += block.same;
    s.objectMismatches += t.objectMismatches;
    s.meanNormalAngleDeg += t.meanNormalAngleDeg;
    s.maxNormalAngleDeg = std::max(s.maxNormalAngleDeg, t.maxNormalAngleDeg);
    s.meanPositionError += t.meanPositionError;
    s.maxPositionError = std::max(s.maxPositionError, t.maxPositionError);
    s.meanUvError += t.meanUvError;
    s.maxUvError = std::max(s.maxUvError, t.maxUvError);
  }
  if (same > 0) {
    s.meanNormalAngleDeg /= same;
    s.meanPositionError /= same;
    s.meanUvError /= same;
  }
}

// Where the reference has no conditioning mask (an image that is not a truelight reference), the
// pixels next to an edge in it (a different object id, or a black outline pixel, in their 3x3
// neighbourhood) are judged with the neighbourhood tolerance too, counted in the result so that
// the report shows them. A reference's own mask already marks its edges: measured after the
// reference's probes around edges, on the gate's 21 views and on 16 street views at 1280x720
// and 640x360, no pixel its mask calls stable shows another object than the raster's, and
// without this rule our shaders pass every view with the same stable maxima (within 1.5e-7).
//
// A texture LOD range is not a reason: those pixels are judged strictly against the range
// (distanceToInterval). Measured on llvmpipe with the reference's LOD slack of 1/16 (the gate's
// eight street views at 640x360, day and night: 1.13 million stable pixels with a LOD range,
// 110 000 to 199 000 per view), the rasterizer lies at most 7.5e-7 outside the range, 1 300x
// under the strict threshold.
std::vector<char> supplementaryUnstable(const images::LayeredImage& reference, const float* mask,
                                        bool edgeRule, const Intervals& iv, ViewComparison& out) {
  const int w = reference.width(), h = reference.height();
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<char> extra(n, 0);
  const std::string idName = channelOf(images::layers::kObject, "id");
  const float* id = reference.hasChannel(idName) ? reference.channel(idName).data() : nullptr;
  const Rgb f(reference);
  const auto black = [&](std::size_t q) {
    return f.c[0][q] == 0.0f && f.c[1][q] == 0.0f && f.c[2][q] == 0.0f;
  };
  std::vector<std::array<long long, 2>> counts(static_cast<std::size_t>(rowBlocks(h)));
  forEachRowBlock(h, [&](int b, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        if (mask[p] != 0.0f) continue;
        bool edge = false;
        for (int dy = -1; dy <= 1 && edgeRule && !edge; ++dy) {
          for (int dx = -1; dx <= 1 && !edge; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
            const std::size_t q = static_cast<std::size_t>(yy) * w + xx;
            edge = (id && id[q] != id[p]) || black(q) != black(p);
          }
        }
        if (edge) {
          extra[p] = 1;
          ++counts[b][0];
          continue;
        }
        for (int k = 0; k < 3; ++k) {
          if (iv.hi[k][p] - iv.lo[k][p] > 1e-6f) {
            ++counts[b][1];
            break;
          }
        }
      }
    }
  });
  for (const auto& c : counts) {
    out.edgeUnstable += c[0];
    out.lodRange += c[1];
  }
  return extra;
}

}  // namespace

const std::vector<std::string>& colorChannels() {
  static const std::vector<std::string> names{"color.R", "color.G", "color.B", "color.A"};
  return names;
}

std::array<float, 3> heatColor(float error) {
  if (!(error > 0.0f)) return {0.0f, 0.0f, 0.0f};
  if (error >= 1.0f) return {1.0f, 1.0f, 1.0f};
  // t in [0, 1] over 1e-6 .. 1; stops: blue, cyan, green, yellow, red.
  const float t = std::clamp((std::log10(error) + 6.0f) / 6.0f, 0.0f, 1.0f);
  static const std::array<std::array<float, 3>, 5> stops{{{0.0f, 0.0f, 1.0f},
                                                          {0.0f, 1.0f, 1.0f},
                                                          {0.0f, 1.0f, 0.0f},
                                                          {1.0f, 1.0f, 0.0f},
                                                          {1.0f, 0.0f, 0.0f}}};
  const float s = t * 4.0f;
  const int i = std::min(3, static_cast<int>(s));
  const float f = s - i;
  std::array<float, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return c;
}

std::vector<float> neighbourhoodError(const images::LayeredImage& raster,
                                      const images::LayeredImage& candidate,
                                      const ReadingView& reading) {
  checkComparable(raster, candidate);
  const int w = raster.width(), h = raster.height();
  const Intervals iv = referenceIntervals(candidate, reading);
  const Rgb r(raster);
  std::vector<float> out(static_cast<std::size_t>(w) * h);
  forEachRowBlock(h, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x)
        out[static_cast<std::size_t>(y) * w + x] = neighbourhoodDistance(r, x, y, w, h, iv);
    }
  });
  return out;
}

// The reference's mask where it has one (all stable where it has not).
struct MaskOf {
  std::vector<float> none;
  const float* bits;
  MaskOf(const images::LayeredImage& reference, std::size_t n) {
    const std::string name = channelOf(images::layers::kMask, "Y");
    if (!reference.hasChannel(name)) none.assign(n, 0.0f);
    bits = none.empty() ? reference.channel(name).data() : none.data();
  }
  bool present() const { return none.empty(); }
};

bool passes(const images::LayeredImage& raster, const images::LayeredImage& reference,
            const Thresholds& thresholds, const ReadingView& reading) {
  checkComparable(raster, reference);
  const int w = raster.width(), h = raster.height();
  const MaskOf mask(reference, static_cast<std::size_t>(w) * h);
  const Intervals iv = referenceIntervals(reference, reading);
  ViewComparison counts;
  const std::vector<char> extra =
      supplementaryUnstable(reference, mask.bits, !mask.present(), iv, counts);
  const Rgb r(raster);
  std::atomic<bool> failed{false};
  std::vector<std::array<long long, 2>> unstable(static_cast<std::size_t>(rowBlocks(h)));
  forEachRowBlock(h, [&](int b, int y0, int y1) {
    for (int y = y0; y < y1 && !failed.load(std::memory_order_relaxed); ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        if (mask.bits[p] == 0.0f && !extra[p]) {
          if (distanceToInterval(r, p, iv, p) > thresholds.stableMaxError) failed = true;
          continue;
        }
        ++unstable[b][0];
        if (neighbourhoodDistance(r, x, y, w, h, iv) > thresholds.unstableTolerance) {
          ++unstable[b][1];
        }
      }
    }
  });
  if (failed) return false;
  long long pixels = 0, over = 0;
  for (const auto& u : unstable) {
    pixels += u[0];
    over += u[1];
  }
  // As compareViews: the fraction over the tolerance, 0 without unstable pixels.
  const double fraction = pixels > 0 ? double(over) / pixels : 0.0;
  return fraction <= thresholds.unstableMaxFraction;
}

ViewComparison compareViews(const images::LayeredImage& raster,
                            const images::LayeredImage& reference, const Thresholds& thresholds,
                            const ReadingView& reading) {
  checkComparable(raster, reference);
  ViewComparison out;
  out.width = raster.width();
  out.height = raster.height();
  out.layers = images::LayeredImage(out.width, out.height);
  const int w = out.width, h = out.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;

  // The reference's mask and ids where it has them (all stable, all sky where it has not).
  const MaskOf maskOf(reference, n);
  const float* mask = maskOf.bits;
  const std::string idName = channelOf(images::layers::kObject, "id");
  const std::vector<float> noIds(reference.hasChannel(idName) ? 0 : n, -1.0f);
  const float* ids = noIds.empty() ? reference.channel(idName).data() : noIds.data();

  const Intervals iv = referenceIntervals(reference, reading);
  const std::array<images::Plane, 4> referenceColor = colorUnder(reference, reading);
  const Rgb r(raster), f(referenceColor);
  const std::vector<char> extra =
      supplementaryUnstable(reference, mask, !maskOf.present(), iv, out);
  out.error.resize(n);
  // Per block of rows: the view's two sets, and both per object by id + 1 (the sky is -1; ids
  // are small indices into the scene's objects).
  struct Partial {
    Accumulator stable, unstable;
    std::vector<std::pair<Accumulator, Accumulator>> objects;
    std::vector<char> seen;
  };
  std::vector<Partial> blocks(static_cast<std::size_t>(rowBlocks(h)));
  forEachRowBlock(h, [&](int b, int y0, int y1) {
    Partial& part = blocks[b];
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t p = static_cast<std::size_t>(y) * w + x;
        const bool isStable = mask[p] == 0.0f && !extra[p];
        const float e =
            isStable ? distanceToInterval(r, p, iv, p) : neighbourhoodDistance(r, x, y, w, h, iv);
        out.error[p] = e;
        const std::size_t slot =
            static_cast<std::size_t>(std::max(0, static_cast<int>(ids[p]) + 1));
        if (slot >= part.objects.size()) {
          part.objects.resize(slot + 1);
          part.seen.resize(slot + 1, 0);
        }
        part.seen[slot] = 1;
        auto& object = part.objects[slot];
        if (isStable) {
          part.stable.add(e, thresholds.stableMaxError, p, w, r, f);
          object.first.add(e, thresholds.stableMaxError, p, w, r, f);
        } else {
          part.unstable.add(e, thresholds.unstableTolerance, p, w, r, f);
          object.second.add(e, thresholds.unstableTolerance, p, w, r, f);
        }
      }
    }
  });
  Accumulator stable, unstable;
  std::vector<std::pair<Accumulator, Accumulator>> objects;
  std::vector<char> seen;
  for (const Partial& part : blocks) {
    stable.merge(part.stable);
    unstable.merge(part.unstable);
    if (part.objects.size() > objects.size()) {
      objects.resize(part.objects.size());
      seen.resize(part.objects.size(), 0);
    }
    for (std::size_t slot = 0; slot < part.objects.size(); ++slot) {
      if (!part.seen[slot]) continue;
      seen[slot] = 1;
      objects[slot].first.merge(part.objects[slot].first);
      objects[slot].second.merge(part.objects[slot].second);
    }
  }
  out.stable = stable.finish();
  out.unstable = unstable.finish();
  for (std::size_t slot = 0; slot < objects.size(); ++slot) {
    if (!seen[slot]) continue;
    out.objects.push_back(
        {static_cast<int>(slot) - 1, objects[slot].first.finish(), objects[slot].second.finish()});
  }
  constexpr double kNothingOver = std::numeric_limits<double>::infinity();
  out.stableMargin =
      out.stable.max > 0.0 ? thresholds.stableMaxError / out.stable.max : kNothingOver;
  out.unstableMargin = out.unstable.fractionOver > 0.0
                           ? thresholds.unstableMaxFraction / out.unstable.fractionOver
                           : kNothingOver;
  out.pass = out.stable.max <= thresholds.stableMaxError &&
             out.unstable.fractionOver <= thresholds.unstableMaxFraction;
  addErrorLayers(out, raster, referenceColor, mask);
  addAuxLayers(out, raster, reference);
  return out;
}

}  // namespace truelight::reports
