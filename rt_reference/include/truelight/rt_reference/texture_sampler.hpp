// Texture lookups as the OpenGL 4.6 specification defines them (section 8.14 to 8.17), computed
// in double precision on the scene's own texels and mip chain: wrap (REPEAT, CLAMP_TO_EDGE),
// NEAREST and LINEAR filtering within a level, the level of detail from the screen-space
// derivatives of the texture coordinates, LINEAR_MIPMAP_LINEAR / NEAREST_MIPMAP_LINEAR between
// levels, the LOD bias and the level clamp; cubemap face selection (table 8.19).
//
// Texel convention (docs/SCENE_FORMAT.md): v = 0 is row 0 of the image, the row GL uploads
// first, so the texture coordinate t addresses row floor(t * h - 0.5) and the next one under
// LINEAR, floor(t * h) under NEAREST.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "truelight/scenes/scene.hpp"

namespace truelight::rt {

// One level, filtered with `filter`; (s, t) are normalized texture coordinates.
glm::dvec4 sampleLevel(const scenes::Image& image, scenes::Wrap wrap, scenes::Filter filter,
                       glm::dvec2 st);

// Per channel, max - min of the four texels a LINEAR lookup at (s, t) reads.
glm::dvec4 linearFootprintSpread(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st);

// Per channel, max - min of the 4x4 texels around that footprint: every texel a LINEAR lookup
// at a point less than one texel from (s, t) (in each direction) can read.
glm::dvec4 linearNeighbourhoodSpread(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st);

// linearNeighbourhoodSpread of one level, tabulated by footprint: one read at a lookup instead
// of sixteen, the same value bit for bit. Each entry keeps the least and the greatest texel (as
// floats, exactly) of the 4x4 block around one footprint origin; the block depends only on the
// origin after wrapping (REPEAT; one entry per texel) or clamping (CLAMP_TO_EDGE: one column and
// row more, the origin -1). 32 bytes per texel.
class NeighbourhoodSpreadTable {
 public:
  NeighbourhoodSpreadTable(const scenes::Image& image, scenes::Wrap wrap);
  glm::dvec4 at(glm::dvec2 st) const;
  // The same, for the footprint whose first texel (before wrapping) is `origin`: at(st) is
  // atFootprint of the origin of st's footprint (TextureAt::Level::footprint).
  glm::dvec4 atFootprint(glm::ivec2 origin) const;
  // What a table of `image` with `wrap` takes, before building it.
  static std::size_t bytesFor(const scenes::Image& image, scenes::Wrap wrap);
  std::size_t bytes() const { return low_.size() * 2 * sizeof(glm::vec4); }

 private:
  int width_, height_;  // the level's
  scenes::Wrap wrap_;
  int columns_, rows_;  // the table's
  std::vector<glm::vec4> low_, high_;
};

// The distance, in texels of `image`, from (s, t) to the nearest texel boundary that NEAREST
// filtering switches at (after wrapping); large where the boundary cannot matter.
double nearestTexelBoundaryDistance(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st);

// The screen-space derivatives of (s, t) at a fragment, per pixel.
struct UvDerivatives {
  glm::dvec2 dx{0.0};
  glm::dvec2 dy{0.0};
};

// The scale factor rho of GL's equation 8.7 (texels per pixel), exact form. Inline, as the
// two below: the reference computes them for every textured fragment, on derivatives it has
// just computed (out of line, their loads waited on those stores).
inline double scaleFactor(const scenes::Image& level0, const UvDerivatives& d) {
  const double w = level0.width, h = level0.height;
  // sqrt of the sum of squares rather than std::hypot (several times slower here): derivatives
  // of texture coordinates are far from double's overflow and underflow. One square root: IEEE's
  // is correctly rounded, hence monotonic, so max(sqrt x, sqrt y) = sqrt(max(x, y)) exactly
  // (NaNs included: std::max keeps its first argument when either is NaN).
  const double ux = w * d.dx.x, vx = h * d.dx.y, uy = w * d.dy.x, vy = h * d.dy.y;
  return std::sqrt(std::max(ux * ux + vx * vx, uy * uy + vy * vy));
}

// The bounds that GL (8.14.1) allows an implementation's approximate scale factor:
// max(m_u, m_v) <= f <= m_u + m_v.
struct ScaleFactorBounds {
  double low = 0.0, high = 0.0;
};
inline ScaleFactorBounds scaleFactorBounds(const scenes::Image& level0, const UvDerivatives& d) {
  const double mu = level0.width * std::max(std::abs(d.dx.x), std::abs(d.dy.x));
  const double mv = level0.height * std::max(std::abs(d.dx.y), std::abs(d.dy.y));
  return {std::max(mu, mv), mu + mv};
}

// lambda = log2(rho) + bias, as equation 8.6 computes it (TEXTURE_MIN/MAX_LOD at their defaults).
inline double levelOfDetail(const scenes::Texture& texture, double rho) {
  // TEXTURE_MIN_LOD / MAX_LOD default to -1000 / 1000; log2(0) = -inf clamps to -1000.
  const double lambda = std::log2(rho) + texture.sampler.lodBias;
  return std::clamp(std::isnan(lambda) ? 0.0 : lambda, -1000.0, 1000.0);
}

// One texture at one (s, t), looked up at several levels of detail: each level's filtered value
// (and, under LINEAR, the spread of its four texels) is computed once, on first use, so that the
// ends of a LOD range, the whole levels between and the nominal lambda share their texel reads.
// sample(lambda) is sampleTexture(texture, st, lambda), bit for bit.
class TextureAt {
 public:
  // No member initializers: the cache below is filled on first use, not cleared for every
  // lookup (clearing 16 levels per fragment was a measurable part of the reference's frame).
  struct Level {
    glm::dvec4 value;      // the level filtered with the texture's filter
    glm::dvec4 spread;     // LINEAR: per channel, max - min of the four texels read; else 0
    glm::ivec2 footprint;  // LINEAR: the first of those texels, before wrapping
  };

  TextureAt(const scenes::Texture& texture, glm::dvec2 st);
  const Level& level(int index) const;
  glm::dvec4 sample(double lambda) const;
  bool mipmapped() const { return mipmapped_; }
  int levelCount() const { return static_cast<int>(texture_->levels.size()); }

 private:
  static constexpr int kCachedLevels = 16;  // a 32768-texel level 0 has 16 levels
  Level compute(int index) const;
  const Level& computeLevel(int index) const;  // level() where not cached yet

  const scenes::Texture* texture_;
  glm::dvec2 st_;
  bool mipmapped_;
  mutable unsigned known_ = 0;  // bit i: cache_[i] is computed
  mutable Level cache_[kCachedLevels];
  mutable Level overflow_;
};

// Inline, as sample below: a textured fragment reads a few levels through them, most already
// computed.
inline const TextureAt::Level& TextureAt::level(int index) const {
  if (index >= 0 && index < kCachedLevels && (known_ & (1u << index)) != 0) return cache_[index];
  return computeLevel(index);
}

inline glm::dvec4 TextureAt::sample(double lambda) const {
  // c = 0: the magnification filter equals the minification one within a level (8.14.3).
  if (lambda <= 0.0 || !mipmapped_) return level(0).value;
  const int q = levelCount() - 1;
  if (lambda >= q) return level(q).value;
  const int d1 = static_cast<int>(std::floor(lambda));
  const double f = lambda - d1;
  return (1.0 - f) * level(d1).value + f * level(d1 + 1).value;
}

// One LINEAR level at (s, t): TextureAt::level of a LINEAR texture's level `image`.
TextureAt::Level linearLevel(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st);

// The four texels a LINEAR lookup reads (its footprint), as doubles.
struct LinearFootprintTexels {
  glm::dvec4 t00, t10, t01, t11;
};

// linearLevel with the last footprint's texels and their spread kept: a lookup in the same
// footprint of the same image (with the same wrap) reads no texel. Magnified lookups of one
// triangle mostly fall in the last one's footprint (70% of the night overview's).
class LinearFootprintCache {
 public:
  // linearLevel(image, wrap, st), bit for bit. `image` must not change while it is kept here.
  TextureAt::Level level(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st);

 private:
  const scenes::Image* image_ = nullptr;  // none kept yet
  scenes::Wrap wrap_ = scenes::Wrap::Repeat;
  glm::ivec2 origin_{0};
  LinearFootprintTexels texels_;
  glm::dvec4 spread_{0.0};
};

// The texture at (s, t) with level of detail lambda: magnification for lambda <= 0 (the
// magnification filter), minification otherwise (the level 0 filter without mipmaps, between
// the two nearest levels with them).
glm::dvec4 sampleTexture(const scenes::Texture& texture, glm::dvec2 st, double lambda);

// The level whose texels a NEAREST-filtered lookup reads at lambda (0 without mipmaps), for the
// texel-boundary test; with mipmaps both levels of the pair are tested by the caller.
int nearestLevel(const scenes::Texture& texture, double lambda);

// GL's cubemap lookup: the face by the major axis of `direction` (table 8.19), (s, t) on that
// face, LINEAR filtering with CLAMP_TO_EDGE, no mipmaps (the scene format's cubemap sampler).
struct CubeFaceCoordinates {
  int face = 0;  // +X, -X, +Y, -Y, +Z, -Z
  glm::dvec2 st{0.5};
};
CubeFaceCoordinates cubeFaceCoordinates(glm::dvec3 direction);
glm::dvec4 sampleCubemap(const scenes::Cubemap& cubemap, glm::dvec3 direction);
// The same lookup at the face coordinates of a direction (cubeFaceCoordinates).
glm::dvec4 sampleCubemap(const scenes::Cubemap& cubemap, const CubeFaceCoordinates& c);

}  // namespace truelight::rt
