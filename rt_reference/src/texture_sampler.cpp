#include "truelight/rt_reference/texture_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace truelight::rt {

namespace {

int wrapIndex(int i, int size, scenes::Wrap wrap) {
  if (wrap == scenes::Wrap::Repeat) {
    // Power-of-two sizes (the common case) wrap with a mask: the same index, no division.
    if ((size & (size - 1)) == 0) return i & (size - 1);
    const int r = i % size;
    return r < 0 ? r + size : r;
  }
  return std::clamp(i, 0, size - 1);
}

// CLAMP_TO_EDGE clamps the coordinate to [0, 1] before it is scaled (8.14.2); REPEAT wraps the
// texel indices instead, so the coordinate is used as is.
double prepare(double s, scenes::Wrap wrap) {
  return wrap == scenes::Wrap::ClampToEdge ? std::clamp(s, 0.0, 1.0) : s;
}

glm::dvec4 texel(const scenes::Image& image, int x, int y) {
  return glm::dvec4(image.texel(x, y));
}

// A checked floor to int: coordinates from finite scene data stay far inside int's range, but a
// NaN or huge value must not become undefined behaviour.
int floorIndex(double u) {
  const double f = std::floor(u);
  if (!(f > -1e9 && f < 1e9)) return 0;
  return static_cast<int>(f);
}

// Where a LINEAR lookup at (s, t) falls: its footprint's first texel (before wrapping) and its
// weights along s and t.
struct FootprintPosition {
  glm::ivec2 origin{0};  // (i0, j0) before wrapping
  double a = 0.0, b = 0.0;
};

[[gnu::always_inline]] inline FootprintPosition footprintPosition(const scenes::Image& image,
                                                                  scenes::Wrap wrap,
                                                                  glm::dvec2 st) {
  const double u = prepare(st.x, wrap) * image.width;
  const double v = prepare(st.y, wrap) * image.height;
  FootprintPosition q;
  q.origin = {floorIndex(u - 0.5), floorIndex(v - 0.5)};
  q.a = (u - 0.5) - std::floor(u - 0.5);
  q.b = (v - 0.5) - std::floor(v - 0.5);
  return q;
}

// The four texels of the footprint whose first texel is `origin`.
[[gnu::always_inline]] inline void footprintTexels(const scenes::Image& image, scenes::Wrap wrap,
                                                   glm::ivec2 origin, LinearFootprintTexels& p) {
  const int x0 = wrapIndex(origin.x, image.width, wrap);
  const int x1 = wrapIndex(origin.x + 1, image.width, wrap);
  const int y0 = wrapIndex(origin.y, image.height, wrap);
  const int y1 = wrapIndex(origin.y + 1, image.height, wrap);
  p.t00 = texel(image, x0, y0);
  p.t10 = texel(image, x1, y0);
  p.t01 = texel(image, x0, y1);
  p.t11 = texel(image, x1, y1);
}

// The four texels a LINEAR lookup at (s, t) reads and its weights along s and t.
struct LinearFootprint : LinearFootprintTexels, FootprintPosition {};

// Inlined into its callers: returned through memory (four texels, 144 bytes), it cost linearLevel
// 7% more instructions and the cubemap's lookup 3%.
[[gnu::always_inline]] inline LinearFootprint linearFootprint(const scenes::Image& image,
                                                              scenes::Wrap wrap, glm::dvec2 st) {
  LinearFootprint p;
  static_cast<FootprintPosition&>(p) = footprintPosition(image, wrap, st);
  footprintTexels(image, wrap, p.origin, p);
  return p;
}

glm::dvec4 filtered(const LinearFootprintTexels& p, double a, double b) {
  return (1.0 - a) * (1.0 - b) * p.t00 + a * (1.0 - b) * p.t10 + (1.0 - a) * b * p.t01 +
         a * b * p.t11;
}

glm::dvec4 filtered(const LinearFootprint& p) {
  return filtered(p, p.a, p.b);
}

// Inlined: a LINEAR level lookup computes it on every call (GCC kept it out of line).
[[gnu::always_inline]] inline glm::dvec4 spreadOf(const LinearFootprintTexels& p) {
  return glm::max(glm::max(p.t00, p.t10), glm::max(p.t01, p.t11)) -
         glm::min(glm::min(p.t00, p.t10), glm::min(p.t01, p.t11));
}

glm::dvec4 nearestTexel(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  const double u = prepare(st.x, wrap) * image.width;
  const double v = prepare(st.y, wrap) * image.height;
  return texel(image, wrapIndex(floorIndex(u), image.width, wrap),
               wrapIndex(floorIndex(v), image.height, wrap));
}

}  // namespace

glm::dvec4 sampleLevel(const scenes::Image& image, scenes::Wrap wrap, scenes::Filter filter,
                       glm::dvec2 st) {
  if (filter == scenes::Filter::Nearest) return nearestTexel(image, wrap, st);
  return filtered(linearFootprint(image, wrap, st));
}

glm::dvec4 linearFootprintSpread(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  return spreadOf(linearFootprint(image, wrap, st));
}

glm::dvec4 linearNeighbourhoodSpread(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  const double u = prepare(st.x, wrap) * image.width - 0.5;
  const double v = prepare(st.y, wrap) * image.height - 0.5;
  const int i0 = floorIndex(u), j0 = floorIndex(v);
  glm::dvec4 low(std::numeric_limits<double>::infinity()), high(-low);
  for (int j = j0 - 1; j <= j0 + 2; ++j) {
    const int y = wrapIndex(j, image.height, wrap);
    for (int i = i0 - 1; i <= i0 + 2; ++i) {
      const glm::dvec4 t = texel(image, wrapIndex(i, image.width, wrap), y);
      low = glm::min(low, t);
      high = glm::max(high, t);
    }
  }
  return high - low;
}

namespace {

// The table's index of a footprint origin i (floorIndex of the coordinate), and back: REPEAT
// reads texels i - 1 .. i + 2 modulo the size, so i modulo the size names the block;
// CLAMP_TO_EDGE clamps the coordinate to [0, 1] first, so i lies in -1 .. size - 1 (the clamp
// below only keeps an index in the table).
int blockKey(int i, int size, scenes::Wrap wrap) {
  if (wrap == scenes::Wrap::Repeat) return wrapIndex(i, size, wrap);
  return std::clamp(i, -1, size - 1) + 1;
}

int blockOrigin(int key, scenes::Wrap wrap) {
  return wrap == scenes::Wrap::Repeat ? key : key - 1;
}

int extraEntries(scenes::Wrap wrap) {
  return wrap == scenes::Wrap::Repeat ? 0 : 1;  // CLAMP_TO_EDGE: the origin -1
}

}  // namespace

std::size_t NeighbourhoodSpreadTable::bytesFor(const scenes::Image& image, scenes::Wrap wrap) {
  return static_cast<std::size_t>(image.width + extraEntries(wrap)) *
         static_cast<std::size_t>(image.height + extraEntries(wrap)) * 2 * sizeof(glm::vec4);
}

NeighbourhoodSpreadTable::NeighbourhoodSpreadTable(const scenes::Image& image, scenes::Wrap wrap)
    : width_(image.width), height_(image.height), wrap_(wrap) {
  if (width_ < 1 || height_ < 1) throw std::invalid_argument("an image without texels");
  columns_ = width_ + extraEntries(wrap);
  rows_ = height_ + extraEntries(wrap);
  // Separable: the least and greatest of four texels along each row, then of four such rows.
  const std::size_t rowEntries = static_cast<std::size_t>(columns_) * height_;
  std::vector<glm::vec4> rowLow(rowEntries), rowHigh(rowEntries);
  for (int y = 0; y < height_; ++y) {
    for (int key = 0; key < columns_; ++key) {
      const int i0 = blockOrigin(key, wrap);
      glm::vec4 low(std::numeric_limits<float>::infinity()), high(-low);
      for (int i = i0 - 1; i <= i0 + 2; ++i) {
        const glm::vec4 t = image.texel(wrapIndex(i, width_, wrap), y);
        low = glm::min(low, t);
        high = glm::max(high, t);
      }
      rowLow[static_cast<std::size_t>(y) * columns_ + key] = low;
      rowHigh[static_cast<std::size_t>(y) * columns_ + key] = high;
    }
  }
  low_.resize(static_cast<std::size_t>(columns_) * rows_);
  high_.resize(low_.size());
  for (int key = 0; key < rows_; ++key) {
    const int j0 = blockOrigin(key, wrap);
    for (int x = 0; x < columns_; ++x) {
      glm::vec4 low(std::numeric_limits<float>::infinity()), high(-low);
      for (int j = j0 - 1; j <= j0 + 2; ++j) {
        const std::size_t from =
            static_cast<std::size_t>(wrapIndex(j, height_, wrap)) * columns_ + x;
        low = glm::min(low, rowLow[from]);
        high = glm::max(high, rowHigh[from]);
      }
      low_[static_cast<std::size_t>(key) * columns_ + x] = low;
      high_[static_cast<std::size_t>(key) * columns_ + x] = high;
    }
  }
}

glm::dvec4 NeighbourhoodSpreadTable::at(glm::dvec2 st) const {
  const double u = prepare(st.x, wrap_) * width_ - 0.5;
  const double v = prepare(st.y, wrap_) * height_ - 0.5;
  return atFootprint({floorIndex(u), floorIndex(v)});
}

glm::dvec4 NeighbourhoodSpreadTable::atFootprint(glm::ivec2 origin) const {
  const std::size_t i = static_cast<std::size_t>(blockKey(origin.y, height_, wrap_)) * columns_ +
                        blockKey(origin.x, width_, wrap_);
  return glm::dvec4(high_[i]) - glm::dvec4(low_[i]);
}

TextureAt::TextureAt(const scenes::Texture& texture, glm::dvec2 st)
    : texture_(&texture),
      st_(st),
      mipmapped_(texture.sampler.mipmaps && texture.levels.size() > 1) {
  if (texture.levels.empty()) throw std::invalid_argument("a texture without levels");
}

const TextureAt::Level& TextureAt::computeLevel(int index) const {
  if (index < 0 || index >= static_cast<int>(texture_->levels.size())) {
    throw std::out_of_range("texture level " + std::to_string(index) + " does not exist");
  }
  if (index >= kCachedLevels) {
    overflow_ = compute(index);
    return overflow_;
  }
  cache_[index] = compute(index);
  known_ |= 1u << index;
  return cache_[index];
}

TextureAt::Level linearLevel(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  const LinearFootprint p = linearFootprint(image, wrap, st);
  TextureAt::Level out;
  out.value = filtered(p);
  out.spread = spreadOf(p);
  out.footprint = p.origin;
  return out;
}

TextureAt::Level LinearFootprintCache::level(const scenes::Image& image, scenes::Wrap wrap,
                                             glm::dvec2 st) {
  const FootprintPosition q = footprintPosition(image, wrap, st);
  if (&image != image_ || wrap != wrap_ || q.origin != origin_) {
    footprintTexels(image, wrap, q.origin, texels_);
    spread_ = spreadOf(texels_);
    image_ = &image;
    wrap_ = wrap;
    origin_ = q.origin;
  }
  TextureAt::Level out;
  out.value = filtered(texels_, q.a, q.b);
  out.spread = spread_;
  out.footprint = q.origin;
  return out;
}

TextureAt::Level TextureAt::compute(int index) const {
  const scenes::Image& image = texture_->levels[index];
  const scenes::Sampler& sampler = texture_->sampler;
  if (sampler.filter == scenes::Filter::Linear) return linearLevel(image, sampler.wrap, st_);
  Level out;
  out.value = nearestTexel(image, sampler.wrap, st_);
  out.spread = glm::dvec4(0.0);
  return out;
}

glm::dvec4 sampleTexture(const scenes::Texture& texture, glm::dvec2 st, double lambda) {
  return TextureAt(texture, st).sample(lambda);
}

double nearestTexelBoundaryDistance(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  double distance = std::numeric_limits<double>::infinity();
  const double coords[2] = {st.x, st.y};
  const int sizes[2] = {image.width, image.height};
  for (int k = 0; k < 2; ++k) {
    const double u = coords[k] * sizes[k];
    if (wrap == scenes::Wrap::ClampToEdge && (coords[k] <= 0.0 || coords[k] >= 1.0)) continue;
    if (sizes[k] == 1 && wrap == scenes::Wrap::Repeat) continue;  // every texel is the same
    const double nearest = std::round(u);
    // Under CLAMP_TO_EDGE the image's own borders are not boundaries between two texels.
    if (wrap == scenes::Wrap::ClampToEdge && (nearest <= 0.0 || nearest >= sizes[k])) {
      distance = std::min(distance, std::min(std::abs(u - 1.0), std::abs(u - (sizes[k] - 1.0))));
      continue;
    }
    distance = std::min(distance, std::abs(u - nearest));
  }
  return distance;
}

int nearestLevel(const scenes::Texture& texture, double lambda) {
  if (lambda <= 0.0 || !texture.sampler.mipmaps) return 0;
  const int q = static_cast<int>(texture.levels.size()) - 1;
  return std::min(q, static_cast<int>(std::floor(lambda)));
}

CubeFaceCoordinates cubeFaceCoordinates(glm::dvec3 r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  CubeFaceCoordinates out;
  double sc = 0.0, tc = 0.0, ma = 1.0;
  if (ax >= ay && ax >= az) {
    out.face = r.x >= 0.0 ? 0 : 1;
    sc = r.x >= 0.0 ? -r.z : r.z;
    tc = -r.y;
    ma = ax;
  } else if (ay >= az) {
    out.face = r.y >= 0.0 ? 2 : 3;
    sc = r.x;
    tc = r.y >= 0.0 ? r.z : -r.z;
    ma = ay;
  } else {
    out.face = r.z >= 0.0 ? 4 : 5;
    sc = r.z >= 0.0 ? r.x : -r.x;
    tc = -r.y;
    ma = az;
  }
  if (ma > 0.0) out.st = {0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
  return out;
}

glm::dvec4 sampleCubemap(const scenes::Cubemap& cubemap, glm::dvec3 direction) {
  return sampleCubemap(cubemap, cubeFaceCoordinates(direction));
}

// sampleLevel's LINEAR lookup with the wrap mode known here, so that the compiler folds it away
// (through sampleLevel, the sky's lookups took 57% more instructions).
glm::dvec4 sampleCubemap(const scenes::Cubemap& cubemap, const CubeFaceCoordinates& c) {
  return filtered(linearFootprint(cubemap.faces[c.face], scenes::Wrap::ClampToEdge, c.st));
}

}  // namespace truelight::rt
