// The lighting at a point, through the shared functions, and its conditioning mask: the spots
// that may reach a packet's points and a point, and where a light is so close to a cone edge,
// a cel band, a terminator or an ill-conditioned highlight that an implementation's rounding
// may fall either way (the mask bits), with the banded terms' range across a terminator.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "frame.hpp"

namespace truelight::rt::detail {

// The spots that may reach a point, in scene order. A conservative cull, not a formula: a spot
// left out is at least kCullMargin in cosine outside its (outer) cone, where the shared
// functions give all its terms exactly 0, so the sums are unchanged bit for bit.
struct ReachingSpots {
  const sh::SpotLight* spots[sh::kMaxSpotLights];  // the rig's, or one of `moved`
  sh::SpotLight moved[sh::kMaxSpotLights];         // the no-attenuation hypothesis's copies
  int index[sh::kMaxSpotLights];                   // in the rig (its cone: Frame::spotCones)
  bool terminator[sh::kMaxSpotLights];             // where `full`: N.L within the tolerance of 0
  int count = 0;
};

constexpr double kCullMargin = 1e-3;
static_assert(kConeTolerance < kCullMargin,
              "the cone-edge bit is computed for reaching spots only");

inline bool nearBand(double x, int levels, double tolerance) {
  if (levels <= 0) return false;
  const double scaled = x * levels, k = std::round(scaled);
  return k >= 1.0 && k <= levels && std::abs(scaled - k) < tolerance * levels;
}

// x^s (the specular factor) is ill-conditioned where s is large: float rounding of x (R.O or
// B.N, a few ulps near 1) moves it by about s x^s 2^-22, which GL implementations' pow (exp2 of
// s log2 x, llvmpipe's with an absolute error in log2) magnifies alike (measured: 2e-3 at
// s = 10 000, shared_shading's parity test). Flagged where that, times the light's and the
// material's specular colours, may exceed kPowerTolerance; never below s = 419 for colours <= 1.
constexpr double kPowerTolerance = 1e-4;

// The move of x^s, per unit of the factor, times the colours: no highlight of this light on this
// material can be ill-conditioned where it is not above kPowerTolerance.
inline double powerBound(const sh::Material& mat, const glm::vec3& lightSpecular) {
  const glm::vec3 colour = lightSpecular * mat.specular;
  return mat.shininess * 0x1p-22 * std::max({colour.r, colour.g, colour.b});
}

// `bound`: powerBound of the light and the material, above kPowerTolerance.
inline bool powerIllConditioned(const Frame& f, const sh::Material& mat, double bound,
                                const glm::vec3& N, const glm::vec3& L, const glm::vec3& O) {
  return bound * sh::specularFactorUnder(f.config, N, L, O, mat.shininess) > kPowerTolerance;
}

// The spots that may reach any of `points` (view space; a packet's opaque fragments), in scene
// order: each spot left out fails spotMayReach (with the cull's cosine) at every one of them, so
// that spotsAt over the result finds the spots it finds over all, in the same order. Tested once
// for the ball around them: the centre of their bounding box, the greatest distance to it.
inline void spotsNear(const Frame& f, const glm::dvec3* points, int count, SpotCandidates& out) {
  out.count = 0;
  if (count == 0) return;
  if (f.spotsEverywhere) {
    out = f.allSpots;
    return;
  }
  glm::dvec3 low = points[0], high = points[0];
  bool finite = true;
  for (int i = 0; i < count; ++i) {
    low = glm::min(low, points[i]);
    high = glm::max(high, points[i]);
    finite = finite && std::isfinite(points[i].x + points[i].y + points[i].z);
  }
  if (!finite) {  // glm::min and max would pass over a NaN: every spot, as at the point itself
    out = f.allSpots;
    return;
  }
  const glm::dvec3 centre = 0.5 * (low + high);
  double radius2 = 0.0;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 d = points[i] - centre;
    radius2 = std::max(radius2, glm::dot(d, d));
  }
  const double radius = std::sqrt(radius2);
  for (int i = 0; i < f.rig.spotCount; ++i) {
    if (f.spotBalls[i].mayReach(centre, radius)) {
      const glm::dvec3& apex = f.rig.spotPositionView[i];
      out.inside[out.count] = f.spotInteriors[i].containsBall(centre, radius);
      out.lit[out.count] =
          glm::length(centre - apex) + radius < static_cast<double>(sh::kAttenuationEnd) - 0.01;
      out.index[out.count++] = i;
    }
  }
}

// The spots reaching positionView and, where `full`, their mask bits at that point (the cone
// edge; the terminator and the specular power of a spot with specular light, on the unit N, O). A
// spot that does not reach the point adds exactly 0 however close to its edge or terminator the
// point lies. One whose shared distance attenuation is 0 there (at or beyond its end) adds its
// ambient term only (N takes no part in it), so neither its terminator nor its specular power
// can matter: where float rounding of the distance decides, the attenuation is below 1e-7
// (coordinates up to 10^4).
inline void spotsAt(const Frame& f, const SpotCandidates& candidates, const sh::Material& mat,
                    const glm::dvec3& positionView, const glm::vec3& N, const glm::vec3& O,
                    bool full, ReachingSpots& out, unsigned& bits) {
  out.count = 0;
  for (int n = 0; n < candidates.count; ++n) {
    const int i = candidates.index[n];
    const glm::dvec3 toLight = f.rig.spotPositionView[i] - positionView;
    if (!candidates.inside[n] && !f.spotsEverywhere && !f.spotBalls[i].reachesAt(toLight)) {
      continue;
    }
    // The distance d = glm::length(toLight) is the square root of d2, bit for bit; d > 0 exactly
    // where d2 > 0. It and the unit L are computed only where a test needs them (their square
    // root and division were a long wait for every spot of every fragment).
    const double d2 = glm::dot(toLight, toLight);
    out.terminator[out.count] = false;
    if (full && d2 > 0.0) {
      // The shared attenuation at this distance (not under the per-vertex hypothesis: its
      // lighting comes from the vertices, which may lie nearer the spot than the fragment).
      const bool attenuated = !candidates.lit[n] &&
                              sh::distanceAttenuation(static_cast<float>(std::sqrt(d2))) == 0.0f &&
                              f.recipe.attenuationAtFragment;
      const bool coneEdge = !candidates.inside[n] && f.config.spotModel == sh::SPOT_OPENGL;
      const bool specular = f.spotSpecular[i] && !attenuated;
      const double bound = specular ? powerBound(mat, f.rig.spots[i].specular) : 0.0;
      const bool power = bound > kPowerTolerance;
      // Where N.toLight is clearly away from 0 (its square above tolerance^2 d2 with a relative
      // 1e-9 to spare, far more than either side's rounding), N.L fails the terminator test.
      const double towards = glm::dot(glm::dvec3(N), toLight);
      const bool nearTerminator =
          specular &&
          towards * towards <= kTerminatorTolerance * kTerminatorTolerance * d2 * (1.0 + 1e-9);
      if (coneEdge || nearTerminator || power) {
        const glm::dvec3 Ld = toLight * (1.0 / std::sqrt(d2));  // glm::normalize, bit for bit
        if (coneEdge && std::abs(glm::dot(Ld, glm::dvec3(f.spotCones[i].axis)) -
                                 f.spotCullCosine[i]) < kConeTolerance) {
          bits |= mask::kSpotCone;
        }
        if (nearTerminator && std::abs(glm::dot(glm::dvec3(N), Ld)) < kTerminatorTolerance) {
          bits |= mask::kTerminator;
          out.terminator[out.count] = true;
        }
        if (power && powerIllConditioned(f, mat, bound, N, toFloat(Ld), O)) {
          bits |= mask::kSpecularPower;
        }
      }
    }
    out.index[out.count] = i;
    out.spots[out.count] = &f.rig.spots[i];
    // no-attenuation: a spot farther than the attenuation start moved along L to distance 1:
    // the same L, cone, Lambert and specular factors, attenuation 1.
    if (f.recipe.spotsMovedToUnitDistance) {
      const double d = std::sqrt(d2);
      if (d > sh::kAttenuationStart) {
        sh::SpotLight& moved = out.moved[out.count];
        moved = f.rig.spots[i];
        moved.position = toFloat(positionView + toLight / d);
        out.spots[out.count] = &moved;
      }
    }
    ++out.count;
  }
}

// The sun's mask bits at a point (cel band thresholds, the terminator), on the unit N and O.
inline unsigned sunMask(const Frame& f, const sh::Material& mat, const glm::vec3& N,
                        const glm::vec3& O) {
  if (!f.sunLit) return 0;
  unsigned bits = 0;
  const int levels = f.config.celLevels;
  const glm::vec3& L = f.sunToLight;
  if (levels > 0) {
    const double specTolerance = kCelTolerance * (1.0 + 0.01 * mat.shininess);
    const float lambert = sh::lambertFactor(N, L);
    bool nearEdge = false;
    if (f.config.celTerms == sh::CEL_SUN_DIFFUSE_COLOR) {
      // The bands are on the diffuse colour, channel by channel.
      const glm::vec3 colour = lambert * f.rig.sun.diffuse * mat.diffuse;
      for (int c = 0; c < 3; ++c) nearEdge = nearEdge || nearBand(colour[c], levels, kCelTolerance);
    } else {
      nearEdge = nearBand(lambert, levels, kCelTolerance);
    }
    if (nearEdge || (f.config.celTerms == sh::CEL_SUN_DIFFUSE_SPECULAR &&
                     nearBand(sh::specularFactorUnder(f.config, N, L, O, mat.shininess), levels,
                              specTolerance))) {
      bits |= mask::kCelBand;
    }
  }
  if (f.sunSpecular && std::abs(glm::dot(N, L)) < kTerminatorTolerance) bits |= mask::kTerminator;
  const double bound = f.sunSpecular ? powerBound(mat, f.rig.sun.specular) : 0.0;
  if (bound > kPowerTolerance && powerIllConditioned(f, mat, bound, N, L, O)) {
    bits |= mask::kSpecularPower;
  }
  return bits;
}

// The mask bits of the lighting alone at a fragment (on N and O as the shaders compute them),
// for the per-vertex hypothesis, whose lighting is evaluated at the vertices.
inline unsigned lightingBits(const Frame& f, const sh::Material& mat,
                             const glm::dvec3& positionView, const glm::dvec3& normalView) {
  const glm::vec3 N = sh::surfaceNormal(toFloat(normalView));
  const glm::vec3 O = sh::observerDirection(toFloat(positionView));
  unsigned bits = sunMask(f, mat, N, O);
  ReachingSpots unused;
  spotsAt(f, f.allSpots, mat, positionView, N, O, true, unused, bits);
  return bits;
}

// The banded lighting's range over the sides of the terminators the point lies on (where
// `active`): the least and greatest of each term, channel by channel.
struct TermsRange {
  bool active = false;
  sh::LightTerms low, high;
};

// A light at the terminator (N.L within kTerminatorTolerance of 0) lights the point with its
// specular term on one side and without it on the other: rounding in any implementation may put
// the point on either. Its terms with N tilted a little towards and away from L (twice the
// tolerance, so that N.L takes each sign; N's length kept, as the normal hypotheses shade with
// it) bound what it may add: `range` grows, channel by channel, by the least and the greatest
// difference of the two to the nominal terms (0 included).
template <class Terms>  // sh::LightTerms (const glm::vec3& N)
void widenAtTerminator(const glm::vec3& N, const glm::vec3& L, const sh::LightTerms& nominal,
                       const Terms& terms, TermsRange& range) {
  constexpr float kTilt = static_cast<float>(2.0 * kTerminatorTolerance);
  const float length = glm::length(N);
  const auto tilted = [&](float sign) {
    return terms(sh::safeNormalize(N + sign * kTilt * L, N) * length);
  };
  const sh::LightTerms towards = tilted(1.0f), away = tilted(-1.0f);
  const auto widen = [](glm::vec3 nominalTerm, glm::vec3 a, glm::vec3 b, glm::vec3& low,
                        glm::vec3& high) {
    low += glm::min(glm::min(a - nominalTerm, b - nominalTerm), glm::vec3(0.0f));
    high += glm::max(glm::max(a - nominalTerm, b - nominalTerm), glm::vec3(0.0f));
  };
  widen(nominal.ambient, towards.ambient, away.ambient, range.low.ambient, range.high.ambient);
  widen(nominal.diffuse, towards.diffuse, away.diffuse, range.low.diffuse, range.high.diffuse);
  widen(nominal.specular, towards.specular, away.specular, range.low.specular, range.high.specular);
  range.active = true;
}

// The lighting at one point, banded (the frame's cel levels) and unbanded (for the lighting
// layer), as accumulateLighting sums it: the global ambient, the sun, then each spot in scene
// order, every term from the shared functions. The per-light terms are evaluated once: the cel
// bands change only the sun's. A sun that is off (all colours zero) adds exactly 0 and is
// skipped. Where `full`, the mask bits of the lighting (on N and O as the shaders compute them,
// whatever the hypothesis) and, where a light is at the terminator, the banded terms' range.
// Flattened (everything it calls inlined into it, as into shade below): measured, 3% fewer
// instructions a frame each; the same flag on the edge pass's functions or on renderPacket
// gave more (docs/PERFORMANCE.md, session 8).
[[gnu::flatten]] inline void lightPoint(const Frame& f, const SpotCandidates& candidates,
                                        const sh::Material& mat, const glm::dvec3& positionView,
                                        const glm::dvec3& positionWorld,
                                        const glm::dvec3& normalView, bool full,
                                        sh::LightTerms& banded, sh::LightTerms& unbanded,
                                        unsigned& bits, TermsRange& range) {
  const glm::vec3 p = toFloat(positionView), n = toFloat(normalView);
  const glm::vec3 shaderN = sh::surfaceNormal(n), shaderO = sh::observerDirection(p);
  glm::vec3 N = shaderN, O = shaderO;
  if (f.recipe.observerFromWorld) {
    O = sh::observerDirection(toFloat(positionWorld));
  } else if (f.recipe.unitVertexNormals) {
    N = n;  // interpolated unit normals, not renormalized
  }
  ReachingSpots spots;
  spotsAt(f, candidates, mat, positionView, shaderN, shaderO, full, spots, bits);
  const unsigned sunBits = full ? sunMask(f, mat, shaderN, shaderO) : 0u;
  bits |= sunBits;

  sh::LightTerms spotTerms[sh::kMaxSpotLights];
  for (int i = 0; i < spots.count; ++i) {
    spotTerms[i] = sh::spotLightContributionInCone(mat, p, N, O, *spots.spots[i],
                                                   f.spotCones[spots.index[i]], f.config);
  }
  const auto sum = [&](const sh::ShadingConfig& cfg) {
    sh::LightTerms s = sh::noLight();
    s.ambient = f.rig.globalAmbient * mat.ambient;
    if (f.sunOn)
      s = sh::addLightTerms(s, sh::directionalLightContribution(mat, N, O, f.rig.sun, cfg));
    for (int i = 0; i < spots.count; ++i) s = sh::addLightTerms(s, spotTerms[i]);
    return s;
  };
  banded = sum(f.config);
  unbanded = f.bandsMatter ? sum(f.unbanded) : banded;
  if (!full) return;
  range.low = range.high = sh::noLight();
  for (int i = 0; i < spots.count; ++i) {
    if (!spots.terminator[i]) continue;
    const sh::SpotLight& spot = *spots.spots[i];
    const sh::SpotCone& cone = f.spotCones[spots.index[i]];
    const glm::vec3 L = sh::safeNormalize(spot.position - p, glm::vec3(0.0f));
    widenAtTerminator(
        N, L, spotTerms[i],
        [&](const glm::vec3& tilted) {
          return sh::spotLightContributionInCone(mat, p, tilted, O, spot, cone, f.config);
        },
        range);
  }
  if (sunBits & mask::kTerminator) {
    const auto sun = [&](const glm::vec3& tilted) {
      return sh::directionalLightContribution(mat, tilted, O, f.rig.sun, f.config);
    };
    widenAtTerminator(N, f.sunToLight, sun(N), sun, range);
  }
  if (range.active) {
    range.low = sh::addLightTerms(range.low, banded);
    range.high = sh::addLightTerms(range.high, banded);
  }
}

}  // namespace truelight::rt::detail
