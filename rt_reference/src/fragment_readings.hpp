// What a fragment would look like under the other accepted readings (readings.hpp), computed
// beside the frame's own shading where ReferenceSettings::readingLayers asks for it. Every value
// comes from the shared lighting functions under a changed shading::ShadingConfig: nothing of
// the formulas is written here.
#pragma once

#include <glm/glm.hpp>

#include "truelight/rt_reference/readings.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::rt {

// One fragment's (or, once blended, one pixel's) readings layers. Inactive: every delta 0 and
// the bounds the colour itself (the sky, an outline, nothing drawn).
struct ReadingValues {
  bool active = false;
  glm::dvec3 delta[kLinearReadingCount];  // the linear reading's colour minus the frame's
  glm::dvec3 local[kLocalReadingCount];   // the one local reading changed, minus the frame's
  // The colour over every combination of local readings, each anywhere in the LOD range.
  glm::dvec3 low{0.0}, high{0.0};
};

// The frame's lights in view space, as its shading has them.
struct ReadingLights {
  const shading::DirectionalLight* sun = nullptr;
  bool sunOn = false;  // any colour of the sun non-zero (the frame skips it otherwise)
  const shading::SpotLight* spots = nullptr;
  const shading::SpotCone* cones = nullptr;
  int spotCount = 0;
  glm::vec3 globalAmbient{0.0f};
};

// One fragment as the frame shaded it.
struct ShadedFragment {
  const shading::Material* material = nullptr;
  glm::vec3 position{0.0f};  // view space, in float as the shaders have it
  glm::vec3 normal{0.0f};    // the interpolated normal the frame lit with (after facingNormal)
  bool frontFacing = true;
  glm::vec4 texel{1.0f};  // the nominal texel
  // The per-channel least and greatest texel over the LOD range (a GL implementation may sample
  // anywhere in between), when they differ from the nominal one.
  bool texelRange = false;
  glm::vec4 texelLow{1.0f}, texelHigh{1.0f};
  // The spots the frame summed (indices into ReadingLights::spots, scene order).
  const int* reaching = nullptr;
  int reachingCount = 0;
  shading::LightTerms terms{};  // the frame's banded terms
  glm::dvec4 color{0.0};        // the frame's colour
};

// The fragment's readings layers, the frame shaded under `frame`.
void fragmentReadings(const ReadingLights& lights, const shading::ShadingConfig& frame,
                      const ShadedFragment& fragment, ReadingValues& out);

// `pixel` becomes the SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend of `fragment` (colour fragmentColor,
// alpha `alpha`) over it (colour pixelColor): the deltas over 0, the bounds as colours.
void blendReadings(const ReadingValues& fragment, const glm::dvec3& fragmentColor, double alpha,
                   const glm::dvec3& pixelColor, ReadingValues& pixel);

// Makes `pixel` active with the values of a pixel of colour `color` that no reading changes.
void clearReadings(const glm::dvec3& color, ReadingValues& pixel);

}  // namespace truelight::rt
