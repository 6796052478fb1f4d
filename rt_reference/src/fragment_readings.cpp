#include "fragment_readings.hpp"

#include <algorithm>

namespace truelight::rt {

namespace {

namespace sh = shading;

glm::dvec3 rgb(const glm::vec4& c) {
  return {c.r, c.g, c.b};
}

double largest(const sh::LightTerms& t) {
  const glm::vec3 m = glm::max(glm::max(t.ambient, t.diffuse), t.specular);
  return std::max({m.x, m.y, m.z});
}

// The frame's sum of light terms (accumulateLighting's order: the global ambient, the sun, the
// spots in scene order) with the unit normal N, under cfg.
sh::LightTerms lightsUnder(const ReadingLights& lights, const sh::ShadingConfig& cfg,
                           const ShadedFragment& frag, const glm::vec3& N, const glm::vec3& O) {
  const sh::Material& mat = *frag.material;
  sh::LightTerms sum = sh::noLight();
  sum.ambient = lights.globalAmbient * mat.ambient;
  if (lights.sunOn) {
    sum = sh::addLightTerms(sum, sh::directionalLightContribution(mat, N, O, *lights.sun, cfg));
  }
  for (int k = 0; k < frag.reachingCount; ++k) {
    const int i = frag.reaching[k];
    sum = sh::addLightTerms(
        sum, sh::spotLightContributionInCone(mat, frag.position, N, O, lights.spots[i],
                                             lights.cones[i], cfg));
  }
  return sum;
}

// Whether the N.L gate and the model's own can differ with the unit normal N: a light with
// specular colour meets the surface from behind (N.L <= 0), where only one of them keeps its term.
bool behindMayMatter(const ReadingLights& lights, const ShadedFragment& frag, const glm::vec3& N) {
  const glm::vec3 none(0.0f);
  if (lights.sunOn && lights.sun->specular != none &&
      glm::dot(N, sh::safeNormalize(-lights.sun->direction, none)) <= 0.0f) {
    return true;
  }
  for (int k = 0; k < frag.reachingCount; ++k) {
    const sh::SpotLight& spot = lights.spots[frag.reaching[k]];
    if (spot.specular != none &&
        glm::dot(N, sh::safeNormalize(spot.position - frag.position, none)) <= 0.0f) {
      return true;
    }
  }
  return false;
}

// Whether the banded-diffuse gate can differ from the N.L gate with the unit normal N: the sun has
// specular light and meets the surface in front (N.L > 0) where its banded diffuse term is 0.
bool bandsMayMatter(const ReadingLights& lights, const sh::ShadingConfig& frame,
                    const ShadedFragment& frag, const glm::vec3& N) {
  const glm::vec3 none(0.0f);
  if (!lights.sunOn || lights.sun->specular == none || frame.celLevels <= 0) return false;
  const float lambert = sh::lambertFactor(N, sh::safeNormalize(-lights.sun->direction, none));
  if (!(lambert > 0.0f)) return false;
  if (frame.celTerms == sh::CEL_SUN_DIFFUSE_COLOR) {
    return sh::celQuantizeColor(lambert * lights.sun->diffuse * frag.material->diffuse,
                                frame.celLevels) == none;
  }
  return sh::celQuantize(lambert, frame.celLevels) <= 0.0f;
}

// The gates other than the frame's whose terms can differ from the frame's with the unit normal
// N; returns how many.
int otherGates(const ReadingLights& lights, const sh::ShadingConfig& frame,
               const ShadedFragment& frag, const glm::vec3& N, int (&gates)[2]) {
  const bool behind = behindMayMatter(lights, frag, N);
  const bool bands = bandsMayMatter(lights, frame, frag, N);
  int count = 0;
  for (const int gate :
       {sh::SPECULAR_GATE_LAMBERT, sh::SPECULAR_GATE_OWN, sh::SPECULAR_GATE_BANDED_DIFFUSE}) {
    if (gate == frame.specularGate) continue;
    // The pair's difference: behind the surface (the own gate and either other), in front
    // where the bands leave no diffuse light (the banded gate and either other).
    const bool ownInPair =
        gate == sh::SPECULAR_GATE_OWN || frame.specularGate == sh::SPECULAR_GATE_OWN;
    const bool bandedInPair = gate == sh::SPECULAR_GATE_BANDED_DIFFUSE ||
                              frame.specularGate == sh::SPECULAR_GATE_BANDED_DIFFUSE;
    if ((ownInPair && behind) || (bandedInPair && bands)) gates[count++] = gate;
  }
  return count;
}

// The linear readings: what the spot-ambient readings add to the frame's ambient term (every spot
// of the rig with ambient light: under two of them a spot lights outside its cone), then the
// colour of each combination with a texture tint. A spot the frame left out (its cull) has a
// cone factor of exactly 0 there; only its attenuation is computed, as spotReachAt computes it.
void linearDeltas(const ReadingLights& lights, const sh::ShadingConfig& frame,
                  const ShadedFragment& frag, ReadingValues& out) {
  const sh::Material& mat = *frag.material;
  glm::vec3 ambient[kSpotAmbientReadings] = {};
  int next = 0;  // into frag.reaching, in scene order as the rig
  for (int i = 0; i < lights.spotCount; ++i) {
    const bool reaching = next < frag.reachingCount && frag.reaching[next] == i;
    next += reaching ? 1 : 0;
    if (lights.spots[i].ambient == glm::vec3(0.0f)) continue;
    sh::SpotReach reach;
    if (reaching) {
      reach = sh::spotReachAt(frag.position, lights.spots[i], lights.cones[i], frame);
    } else {
      reach.L = glm::vec3(0.0f);
      reach.coneFactor = 0.0f;
      reach.attenuation =
          sh::distanceAttenuation(glm::length(lights.spots[i].position - frag.position));
    }
    for (int w = 0; w < kSpotAmbientReadings; ++w) {
      sh::ShadingConfig cfg = frame;
      cfg.spotAmbient = w;
      sh::LightTerms t = sh::noLight();
      t.ambient = sh::spotAmbientTerm(mat, lights.spots[i], reach, cfg);
      ambient[w] += sh::clampedTermsUnder(cfg, t).ambient;
    }
  }
  const int own = linearReadingIndex({frame.spotAmbient, frame.textureTint});
  for (int k = 0; k < kLinearReadingCount; ++k) {
    if (k == own) {
      out.delta[k] = glm::dvec3(0.0);
      continue;
    }
    const LinearReading reading = linearReading(k);
    sh::ShadingConfig cfg = frame;
    cfg.spotAmbient = reading.spotAmbient;
    cfg.textureTint = reading.textureTint;
    sh::LightTerms terms = frag.terms;
    terms.ambient += ambient[reading.spotAmbient] - ambient[frame.spotAmbient];
    out.delta[k] = rgb(sh::composeColorUnder(mat, terms, frag.texel, cfg)) - glm::dvec3(frag.color);
  }
}

}  // namespace

void clearReadings(const glm::dvec3& color, ReadingValues& pixel) {
  pixel.active = true;
  for (glm::dvec3& d : pixel.delta) d = glm::dvec3(0.0);
  for (glm::dvec3& d : pixel.local) d = glm::dvec3(0.0);
  pixel.low = pixel.high = color;
}

// The local readings: the frame's colour with each combination of two-sided lighting (a back
// face only), the other specular gate (where it can matter) and the clamping levels (where a
// term is above 1) changed; the bounds over all of them, and each reading changed alone (the
// clamping to the course example's, each light's terms, or to none where the frame clamps).
void fragmentReadings(const ReadingLights& lights, const sh::ShadingConfig& frame,
                      const ShadedFragment& frag, ReadingValues& out) {
  clearReadings(glm::dvec3(frag.color), out);
  linearDeltas(lights, frame, frag, out);
  const sh::Material& mat = *frag.material;
  const glm::vec3 O = sh::observerDirection(frag.position);
  const int otherClamp = frame.clampTerms == sh::CLAMP_NONE ? sh::CLAMP_EACH_LIGHT : sh::CLAMP_NONE;
  // The gate named alone: the model's own, or where the frame has it, N.L's.
  const int otherGate = frame.specularGate == sh::SPECULAR_GATE_OWN ? sh::SPECULAR_GATE_LAMBERT
                                                                    : sh::SPECULAR_GATE_OWN;
  const int sides = frag.frontFacing ? 1 : 2;
  for (int side = 0; side < sides; ++side) {
    const glm::vec3 N = sh::surfaceNormal(side == 0 ? frag.normal : -frag.normal);
    int gates[3] = {frame.specularGate, 0, 0};
    int others[2];
    const int count = otherGates(lights, frame, frag, N, others);
    for (int k = 0; k < count; ++k) gates[k + 1] = others[k];
    for (int g = 0; g <= count; ++g) {
      const int gate = gates[g];
      sh::ShadingConfig cfg = frame;
      cfg.specularGate = gate;
      cfg.clampTerms = sh::CLAMP_NONE;
      const bool nominal = side == 0 && g == 0;
      const sh::LightTerms unclamped = nominal && frame.clampTerms == sh::CLAMP_NONE
                                           ? frag.terms
                                           : lightsUnder(lights, cfg, frag, N, O);
      // Clamping changes nothing where no sum of terms is above 1 (each light's terms are <= it).
      const bool clampMatters = largest(unclamped) > 1.0f;
      sh::LightTerms eachLight = unclamped;
      if (clampMatters) {
        cfg.clampTerms = sh::CLAMP_EACH_LIGHT;
        eachLight = lightsUnder(lights, cfg, frag, N, O);
      }
      for (int level = sh::CLAMP_NONE; level <= sh::CLAMP_EACH_LIGHT_AND_SUMS; ++level) {
        if (level != sh::CLAMP_NONE && !clampMatters) break;
        if (nominal && level == frame.clampTerms) continue;  // the frame's own colour
        cfg.clampTerms = level;
        const sh::LightTerms& terms = level == sh::CLAMP_NONE ? unclamped : eachLight;
        const glm::dvec3 c = rgb(sh::composeColorUnder(mat, terms, frag.texel, cfg));
        out.low = glm::min(out.low, c);
        out.high = glm::max(out.high, c);
        if (frag.texelRange) {
          // The colour is linear in the texel, channel by channel: its extremes over the LOD
          // range are at the range's ends.
          for (const glm::vec4& texel : {frag.texelLow, frag.texelHigh}) {
            const glm::dvec3 e = rgb(sh::composeColorUnder(mat, terms, texel, cfg));
            out.low = glm::min(out.low, e);
            out.high = glm::max(out.high, e);
          }
        }
        const glm::dvec3 delta = c - glm::dvec3(frag.color);
        const bool frameClamp = level == frame.clampTerms;
        if (side == 1 && g == 0 && frameClamp) {
          out.local[static_cast<int>(LocalReading::TwoSided)] = delta;
        } else if (side == 0 && gate == otherGate && frameClamp) {
          out.local[static_cast<int>(LocalReading::SpecularGate)] = delta;
        } else if (nominal && level == otherClamp) {
          out.local[static_cast<int>(LocalReading::ClampedTerms)] = delta;
        }
      }
    }
  }
}

void blendReadings(const ReadingValues& fragment, const glm::dvec3& fragmentColor, double alpha,
                   const glm::dvec3& pixelColor, ReadingValues& pixel) {
  if (!pixel.active) clearReadings(pixelColor, pixel);
  ReadingValues still;
  if (!fragment.active) clearReadings(fragmentColor, still);
  const ReadingValues& src = fragment.active ? fragment : still;
  const auto mix = [&](const glm::dvec3& s, glm::dvec3& d) { d = alpha * s + (1.0 - alpha) * d; };
  for (int k = 0; k < kLinearReadingCount; ++k) mix(src.delta[k], pixel.delta[k]);
  for (int k = 0; k < kLocalReadingCount; ++k) mix(src.local[k], pixel.local[k]);
  mix(src.low, pixel.low);
  mix(src.high, pixel.high);
}

}  // namespace truelight::rt
