// The texture at a fragment as GL may sample it: the range of lambda GL allows (quad derivatives,
// the scale factor's bounds, the slack of its approximation), the trilinear lookup's extremes
// over that range, the filtering weights' slack, the precision of the interpolated coordinates
// and the NEAREST texel-boundary bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "frame.hpp"
#include "triangle_cache.hpp"

namespace truelight::rt::detail {

struct TextureLookup {
  // nominal, and the per-channel least and greatest over the LOD range
  glm::dvec4 color[3] = {glm::dvec4(1.0), glm::dvec4(1.0), glm::dvec4(1.0)};
  double lambda[3] = {0.0, 0.0, 0.0};  // nominal, least, greatest (see levelsOfDetail)
};

// levelOfDetail where its value matters. A lambda <= 0 only ever selects level 0 (magnification;
// the first level of the NEAREST boundary test), and rho <= 1 with a bias <= 0 gives one
// (log2(rho) <= 0): 0 is returned there without the logarithm. 81% of the night overview's
// textured fragments are magnified.
inline double levelUnlessMagnified(const scenes::Texture& texture, double rho) {
  if (rho <= 1.0 && texture.sampler.lodBias <= 0.0f) return 0.0;
  return levelOfDetail(texture, rho);
}

// The scale factor below which the texture's LOD ranges end at or below 0 (greatestLevel).
inline double levelZeroBelow(const Frame& f, const scenes::Texture& texture) {
  return (*f.greatestLevelBelowZero)[textureIndex(f, texture)];
}

// levelOfDetail(rho) + kLodSlack, the greatest end of a LOD range, where it may be above 0; 0
// where rho shows without the logarithm that it is not: below the texture's
// greatestLevelBelowZero, 2^-(kLodSlack + bias) less a relative 2^-20 (far beyond log2's error, an
// ulp or two). A range whose every end is <= 0 reads level 0 alone, whatever their values
// (lookUpTexture, nearNearestBoundary). 75% of the night overview's mipmapped fragments.
inline double greatestLevel(const Frame& f, const scenes::Texture& texture, double rho) {
  if (rho < levelZeroBelow(f, texture)) return 0.0;
  return levelOfDetail(texture, rho) + kLodSlack;
}

// The range of lambda GL allows: derivatives per 2x2 quad (fine: this row and column; coarse:
// the quad's other row or column), the scale factor anywhere in GL's bounds; the nominal value
// is equation 8.7 with the exact derivatives at the sample. With `quad` (mipmaps), the nominal
// and the least are levelUnlessMagnified (the least then minus the slack), the greatest is
// greatestLevel: below 0 their values matter nowhere. Without, they are the nominal value and it
// -/+ kLodSlack (the greatest sets the NEAREST test's tolerance).
inline void levelsOfDetail(const Frame& f, TriangleData& t, const scenes::Texture& texture,
                           double sx, double sy, bool quad, double (&lambda)[3]) {
  const scenes::Image& level0 = texture.levels[0];
  const ScreenPlane& plane = t.plane;
  const auto uv = [&](double x, double y) {
    glm::dvec3 b;
    return plane.at(x, y, b) ? uvAt(t, b) : glm::dvec2(0.0);
  };
  UvDerivatives exact;
  {
    glm::dvec3 gx, gy;
    plane.gradient(sx, sy, gx, gy);
    exact.dx = uvAt(t, gx);  // linear in b: the same weights give the derivatives
    exact.dy = uvAt(t, gy);
  }
  const double rho = scaleFactor(level0, exact);
  if (!quad) {
    lambda[0] = levelOfDetail(texture, rho);
    lambda[1] = lambda[0] - kLodSlack;
    lambda[2] = lambda[0] + kLodSlack;
    return;
  }
  lambda[0] = levelUnlessMagnified(texture, rho);

  // Quads are aligned on even window coordinates; window y grows upwards (row 0 is the top).
  const int column = static_cast<int>(std::floor(sx)), row = static_cast<int>(std::floor(sy));
  const int windowY = f.camera.height() - 1 - row;
  TriangleData::QuadBounds& bounds = t.quads[((column >> 1) & 1) + 2 * ((windowY >> 1) & 1)];
  if (bounds.column != (column & ~1) || bounds.windowRow != (windowY & ~1)) {
    // The quad's four centres (its pixels' own and their partners'), as the triangle's plane
    // extends to them (helper invocations): the same four values for each of its pixels.
    const double px = (column % 2 == 0) ? 1.0 : -1.0;   // the quad's other column
    const double py = (windowY % 2 == 0) ? -1.0 : 1.0;  // the quad's other row (image rows)
    const double cx = column + 0.5, cy = row + 0.5;
    const glm::dvec2 c = uv(cx, cy), cxo = uv(cx + px, cy), cyo = uv(cx, cy + py);
    const glm::dvec2 co = uv(cx + px, cy + py);
    const glm::dvec2 dxFine = (cxo - c) * px, dxCoarse = (co - cyo) * px;
    const glm::dvec2 dyFine = (cyo - c) * py, dyCoarse = (co - cxo) * py;
    bounds.low = std::numeric_limits<double>::infinity();
    bounds.high = -bounds.low;
    for (const glm::dvec2& dx : {dxFine, dxCoarse}) {
      for (const glm::dvec2& dy : {dyFine, dyCoarse}) {
        const ScaleFactorBounds candidate = scaleFactorBounds(level0, UvDerivatives{dx, dy});
        bounds.low = std::min(bounds.low, candidate.low);
        bounds.high = std::max(bounds.high, candidate.high);
      }
    }
    bounds.lambdaLow = levelUnlessMagnified(texture, bounds.low);
    bounds.lambdaHigh = greatestLevel(f, texture, bounds.high);
    bounds.column = column & ~1;
    bounds.windowRow = windowY & ~1;
  }
  // The levels of min(exact bound, quad's) and max(exact bound, quad's), std::min and std::max's
  // choices spelt out: the quad's level where the quad's bound is chosen (mostly: the quad's
  // differences straddle the exact derivatives), the exact bound's computed only otherwise.
  const auto [low, high] = scaleFactorBounds(level0, exact);
  lambda[1] =
      (bounds.low < low ? bounds.lambdaLow : levelUnlessMagnified(texture, low)) - kLodSlack;
  lambda[2] = high < bounds.high ? bounds.lambdaHigh : greatestLevel(f, texture, high);
}

// Whether every LOD range of the packet holding image point (sx, sy) has all three ends <= 0
// (so that its lookups read level 0 alone, whatever the ends' values): the scale factor's bound
// over the box of the packet's samples and of their quads' partner centres (half a pixel more
// around it) below greatestLevel's threshold, with a relative 10^-9 to spare. Each end that
// levelsOfDetail would compute is then <= 0: the greatest is greatestLevel of a bound below the
// threshold, the others are below it. Once per packet and triangle; 71% of the night overview's
// mipmapped fragments.
inline bool magnifiedAcrossPacket(const Frame& f, TriangleData& t, const scenes::Texture& texture,
                                  double sx, double sy) {
  const int column = static_cast<int>(std::floor(sx)) & ~(kTileW - 1);
  const int row = static_cast<int>(std::floor(sy)) & ~(kTileH - 1);
  if (t.packetColumn == column && t.packetRow == row) return t.packetMagnified;
  t.packetColumn = column;
  t.packetRow = row;
  const glm::dvec3 attributes[2] = {{t.uv[0].x, t.uv[1].x, t.uv[2].x},
                                    {t.uv[0].y, t.uv[1].y, t.uv[2].y}};
  glm::dvec2 slopes[2];
  const ScreenBox box{column - 0.5, column + kTileW + 0.5, row - 0.5, row + kTileH + 0.5};
  if (!t.plane.slopeBounds(attributes, box, slopes)) {
    return t.packetMagnified = false;
  }
  const scenes::Image& level0 = texture.levels[0];
  const double high = level0.width * std::max(slopes[0].x, slopes[0].y) +
                      level0.height * std::max(slopes[1].x, slopes[1].y);
  return t.packetMagnified = high * (1.0 + 1e-9) < levelZeroBelow(f, texture);
}

// GL interpolates uv / w and 1 / w in float across the triangle and divides: each carries an
// error of a few ulps of its largest value over the vertices, which the division magnifies by w
// at the fragment; the texel coordinate adds a few ulps of its own. Measured on llvmpipe (the
// focused texture_lod strip, 200 m long, v up to 800): v off by 4.4e-4 at v = 159, w = 38.7 and
// by 3.8e-4 at v = 202, w = 96.5, where this bound with 4 ulps gives 1.3e-3 and 1.6e-3.
constexpr double kUvUlps = 4.0 * 0x1p-24;
// Below this, a lookup's move is bounded by the level's whole texel range alone.
constexpr double kNegligibleMove = 1e-6;

// The bound on GL's error in (s, t) at a fragment at view depth `depth`.
inline glm::dvec2 uvPrecision(const TriangleData& t, glm::dvec2 st, double depth) {
  return kUvUlps * (depth * (glm::abs(st) * t.maxInverseDepth + t.maxUvOverDepth) + glm::abs(st));
}

// Where NEAREST filtering is near a texel boundary at any level it may read (in texels of that
// level: 0.01 px worth of texels plus the float precision of the interpolated coordinate).
inline bool nearNearestBoundary(const scenes::Texture& texture, glm::dvec2 st, glm::dvec2 error,
                                const double (&lambda)[3]) {
  if (texture.sampler.filter != scenes::Filter::Nearest) return false;
  const int first = nearestLevel(texture, lambda[1]);
  const int last = std::min(static_cast<int>(texture.levels.size()) - 1,
                            nearestLevel(texture, lambda[2]) + (texture.sampler.mipmaps ? 1 : 0));
  for (int level = first; level <= last; ++level) {
    const scenes::Image& image = texture.levels[level];
    const double texelsPerPixel = std::exp2(std::max(lambda[2], 0.0) - level);
    const double precision = std::max(error.x * image.width, error.y * image.height);
    const double tolerance = kEdgeDistancePixels * texelsPerPixel + precision;
    if (nearestTexelBoundaryDistance(image, texture.sampler.wrap, st) < tolerance) return true;
  }
  return false;
}

// The greater, channel by channel, of `moved` and how far a LINEAR lookup on `level` (its
// footprint `l`) may move with GL's coordinates off by `error`: a lookup moved by d < 1 texels
// changes by at most d times the range of the 4x4 texels around its footprint (it may reach into
// the next one, so not just this one's spread); bounded first by the level's whole range, which
// is enough where that is already negligible or within `moved` (the 4x4 block costs 16 more
// reads, or a table read). `kept`, where given, keeps the table's last value. Inlined (Clang kept
// it out of line).
[[gnu::always_inline]] inline glm::dvec4 widerMove(const Frame& f, const scenes::Texture& texture,
                                                   int level, const TextureAt::Level& l,
                                                   glm::dvec2 st, glm::dvec2 error,
                                                   const glm::dvec4& moved,
                                                   NeighbourhoodAt* kept = nullptr) {
  const scenes::Image& image = texture.levels[level];
  const double texels = error.x * image.width + error.y * image.height;
  const TexelBounds& b = (*f.texelBounds)[textureIndex(f, texture)][level];
  const glm::dvec4 bound = texels * b.range;
  if (glm::all(glm::lessThanEqual(bound, moved))) return moved;
  if (texels < 1.0 && std::max({bound.r, bound.g, bound.b, bound.a}) > kNegligibleMove) {
    if (!b.neighbourhood) {
      return glm::max(moved, texels * linearNeighbourhoodSpread(image, texture.sampler.wrap, st));
    }
    return glm::max(moved, texels * (kept ? kept->at(*b.neighbourhood, l.footprint)
                                          : b.neighbourhood->atFootprint(l.footprint)));
  }
  return glm::max(moved, bound);
}

// GL implementations keep filtering weights to a few bits (8 on common GPUs and llvmpipe): with
// each weight off by up to 2^-9, a bilinear lookup moves by up to 2^-8 of its texels' spread, and
// the blend between levels by 2^-9 of theirs. The range's ends widened by that (spread: the
// greatest of the levels read) and by the coordinates' move.
inline void widen(const glm::dvec4& spread, const glm::dvec4& moved, TextureLookup& tex) {
  const glm::dvec4 slack = spread * (3.0 / 512.0) + moved;
  tex.color[1] -= slack;
  tex.color[2] += slack;
}

// The texture at a fragment: the nominal lookup, and the least and greatest values over the
// LOD range, the filtering slack and the precision of GL's interpolated coordinates; the NEAREST
// texel-boundary bit where `full`.
inline TextureLookup lookUpTexture(const Frame& f, TriangleData& t, const scenes::Texture& texture,
                                   glm::dvec2 st, double depth, double sx, double sy, bool full,
                                   unsigned& bits) {
  const glm::dvec2 error = full ? uvPrecision(t, st, depth) : glm::dvec2(0.0);  // full only
  TextureLookup tex;
  // Without mipmaps one filter reads level 0 at every lambda (c = 0): lambda matters only for
  // the NEAREST boundary test's tolerance.
  const bool mipmapped = texture.sampler.mipmaps && texture.levels.size() > 1;
  const bool nearest = texture.sampler.filter == scenes::Filter::Nearest;
  // Where magnifiedAcrossPacket holds, tex.lambda keeps its 0s: the lookup below is then the one
  // that the ends levelsOfDetail would compute give.
  if ((mipmapped && !(!nearest && magnifiedAcrossPacket(f, t, texture, sx, sy))) ||
      (!mipmapped && full && nearest)) {
    levelsOfDetail(f, t, texture, sx, sy, mipmapped, tex.lambda);
  }
  if (!nearest && (!mipmapped || std::max({tex.lambda[0], tex.lambda[1], tex.lambda[2]}) <= 0.0)) {
    // Level 0 alone at every lambda of the range (no mipmaps, or magnified throughout): its one
    // footprint is the nominal value and both ends, and sets the slack; what the general path
    // below computes for such a range, bit for bit.
    const TextureAt::Level l = t.footprints.level(texture.levels[0], texture.sampler.wrap, st);
    tex.color[0] = tex.color[1] = tex.color[2] = l.value;
    const glm::dvec4 none(0.0);
    widen(glm::max(none, l.spread),
          full ? widerMove(f, texture, 0, l, st, error, none, &t.neighbourhood) : none, tex);
    return tex;
  }
  const TextureAt at(texture, st);
  tex.color[0] = tex.color[1] = tex.color[2] = at.sample(tex.lambda[0]);
  const int last = at.levelCount() - 1;
  if (mipmapped) {
    // Trilinear filtering is piecewise linear in lambda, with its kinks at whole levels: the
    // extremes over [lambda min, lambda max] are at the ends or at the whole levels between.
    const auto extend = [&](double lambda) {
      const glm::dvec4 c = at.sample(lambda);
      tex.color[1] = glm::min(tex.color[1], c);
      tex.color[2] = glm::max(tex.color[2], c);
    };
    extend(tex.lambda[1]);
    extend(tex.lambda[2]);
    for (int level = std::max(0, static_cast<int>(std::ceil(tex.lambda[1])));
         level <= std::min(last, static_cast<int>(std::floor(tex.lambda[2]))); ++level) {
      extend(level);
    }
  }
  if (!nearest) {
    // The slack of every level the range reads (widen).
    const int first =
        mipmapped ? std::clamp(static_cast<int>(std::floor(tex.lambda[1])), 0, last) : 0;
    const int final =
        mipmapped ? std::clamp(static_cast<int>(std::ceil(tex.lambda[2])), 0, last) : 0;
    glm::dvec4 spread(0.0), moved(0.0);
    for (int level = first; level <= final; ++level) {
      const TextureAt::Level& l = at.level(level);
      spread = glm::max(spread, l.spread);
      if (full) moved = widerMove(f, texture, level, l, st, error, moved);
    }
    widen(spread, moved, tex);
  }
  if (full && nearest && nearNearestBoundary(texture, st, error, tex.lambda)) {
    bits |= mask::kNearestTexel;
  }
  return tex;
}

}  // namespace truelight::rt::detail
