// One fragment of a triangle shaded as the frame's shaders shade it: its texture range, its
// lighting (per fragment or per vertex), its colours over the LOD range and a terminator, and
// its readings layers; and GL's blending.
#pragma once

#include <cstring>

#include <glm/glm.hpp>

#include "exact_geometry.hpp"
#include "fragment_readings.hpp"
#include "frame.hpp"
#include "lighting_mask.hpp"
#include "lod_bounds.hpp"
#include "triangle_cache.hpp"

namespace truelight::rt::detail {

struct Shaded {
  glm::dvec4 color[3];  // nominal, least and greatest over the LOD range (per channel)
  ReadingValues* readings = nullptr;  // where the readings layers are written: this one's
  glm::dvec3 lighting{0.0};
  glm::dvec3 positionView{0.0};
  glm::dvec3 normalView{0.0};
  glm::dvec2 uv{0.0};
  unsigned mask = 0;
};

inline glm::vec4 toFloat(const glm::dvec4& v) {
  return {static_cast<float>(v.r), static_cast<float>(v.g), static_cast<float>(v.b),
          static_cast<float>(v.a)};
}

inline glm::dvec4 compose(const Frame& f, const sh::Material& mat, const sh::LightTerms& terms,
                          const glm::dvec4& tex) {
  return glm::dvec4(sh::composeColorUnder(mat, terms, toFloat(tex), f.config));
}

inline sh::LightTerms mixTerms(const sh::LightTerms (&t)[3], const glm::dvec3& b) {
  sh::LightTerms out;
  const auto mix = [&](auto member) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 3; ++k) sum += b[k] * glm::dvec3(t[k].*member);
    return toFloat(sum);
  };
  out.ambient = mix(&sh::LightTerms::ambient);
  out.diffuse = mix(&sh::LightTerms::diffuse);
  out.specular = mix(&sh::LightTerms::specular);
  return out;
}

// The readings layers of a fragment lit with litNormal and the frame's terms.
inline void readingsOf(const Frame& f, const SurfaceLook& look, const TriangleData& t,
                       const SpotCandidates& spots, const glm::dvec3& positionView,
                       const glm::dvec3& litNormal, const TextureLookup& tex,
                       const sh::LightTerms& terms, Shaded& out) {
  const glm::vec3 p = toFloat(positionView), n = toFloat(litNormal);
  ReachingSpots reaching;
  unsigned ignored = 0;
  spotsAt(f, spots, look.material, positionView, sh::surfaceNormal(n), sh::observerDirection(p),
          false, reaching, ignored);
  ShadedFragment fragment;
  fragment.material = &look.material;
  fragment.position = p;
  fragment.normal = n;
  fragment.frontFacing = t.frontFacing;
  fragment.texel = toFloat(tex.color[0]);
  fragment.texelRange = std::memcmp(&tex.color[1], &tex.color[0], sizeof(glm::dvec4)) != 0 ||
                        std::memcmp(&tex.color[2], &tex.color[0], sizeof(glm::dvec4)) != 0;
  fragment.texelLow = toFloat(tex.color[1]);
  fragment.texelHigh = toFloat(tex.color[2]);
  fragment.reaching = reaching.index;
  fragment.reachingCount = reaching.count;
  fragment.terms = terms;
  fragment.color = compose(f, look.material, terms, tex.color[0]);
  fragmentReadings(f.readingLights, f.config, fragment, *out.readings);
}

// The fragment of t.tri with barycentrics b at `point` (surfacePoint); `spots`: those that may
// reach that point.
[[gnu::flatten]] inline void shade(const Frame& f, const SurfaceLook& look, TriangleData& t,
                                   const glm::dvec3& b, const SurfacePoint& point, double sx,
                                   double sy, bool full, const SpotCandidates& spots, Shaded& out) {
  const glm::dvec3& positionWorld = point.world;
  const glm::dvec3& positionView = point.view;
  glm::dvec3 normalView(0.0);
  for (int k = 0; k < 3; ++k) normalView += b[k] * t.normalViewVertex[k];
  out.positionView = positionView;
  out.normalView = normalView;
  out.uv = uvAt(t, b);

  const scenes::Texture* texture = f.recipe.textured ? look.texture : nullptr;
  const TextureLookup tex =
      texture ? lookUpTexture(f, t, *texture, out.uv, -positionView.z, sx, sy, full, out.mask)
              : TextureLookup{};

  sh::LightTerms terms, unbanded;
  TermsRange range;
  if (f.recipe.perVertexLighting) {
    sh::LightTerms vertexTerms[3], vertexUnbanded[3];
    unsigned ignored = 0;
    TermsRange unused;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 pv = viewPoint(f, t.tri.position(k));
      lightPoint(f, f.allSpots, look.material, pv, t.tri.position(k), t.normalViewVertex[k], false,
                 vertexTerms[k], vertexUnbanded[k], ignored, unused);
    }
    terms = mixTerms(vertexTerms, b);
    unbanded = mixTerms(vertexUnbanded, b);
    if (full) out.mask |= lightingBits(f, look.material, positionView, normalView);
  } else {
    // Two-sided lighting (a reading): a back face lit with its normal reversed.
    const glm::dvec3 litNormal =
        f.config.twoSided != 0 && !t.frontFacing ? -normalView : normalView;
    lightPoint(f, spots, look.material, positionView, positionWorld, litNormal, full, terms,
               unbanded, out.mask, range);
    if (out.readings) readingsOf(f, look, t, spots, positionView, litNormal, tex, terms, out);
  }
  // The same inputs give the same colour: composed once where the LOD range's ends are the
  // nominal texel (bit for bit; untextured fragments, levels that agree).
  out.color[0] = compose(f, look.material, terms, tex.color[0]);
  for (int i = 1; i < 3; ++i) {
    out.color[i] = std::memcmp(&tex.color[i], &tex.color[0], sizeof(glm::dvec4)) == 0
                       ? out.color[0]
                       : compose(f, look.material, terms, tex.color[i]);
  }
  if (range.active) {
    // Either side of a terminator, anywhere in the LOD range: composeColor is linear in the
    // terms and in the texture, so the extremes are among the four corners (exactly so for a
    // texture range >= 0; its least value can be below 0 by the filtering slack, 3/512 of a
    // footprint's spread, where a corner mixing the terms' ends would reach that much further).
    for (const sh::LightTerms* lighting : {&range.low, &range.high}) {
      for (const glm::dvec4* texel : {&tex.color[1], &tex.color[2]}) {
        const glm::dvec4 c = compose(f, look.material, *lighting, *texel);
        out.color[1] = glm::min(out.color[1], c);
        out.color[2] = glm::max(out.color[2], c);
      }
    }
  }
  // Without bands that matter the unbanded terms are the banded ones (lightPoint copies them,
  // per fragment or per vertex), and so is their colour.
  out.lighting =
      glm::dvec3(f.bandsMatter ? compose(f, look.material, unbanded, tex.color[0]) : out.color[0]);
}

inline glm::dvec4 blend(const glm::dvec4& src, const glm::dvec4& dst) {
  // SRC_ALPHA, ONE_MINUS_SRC_ALPHA on every channel, alpha included; GL's blend inputs are the
  // float fragment colour (an RGBA32F target: no clamping).
  const double a = src.a;
  return a * src + (1.0 - a) * dst;
}

inline glm::dvec3 rgbOf(const glm::dvec4& c) {
  return {c.r, c.g, c.b};
}

}  // namespace truelight::rt::detail
