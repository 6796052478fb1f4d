// The scene's lights as the shared lighting functions take them: in view space, computed here in
// double precision from the scene's definitions (each spot through its parent's world transform,
// then the reference's own view matrix) and handed over as float. Hypotheses that concern the
// lights (spot direction in world space, lights not following their parent, the opening angle in
// the wrong unit, no cutoff) are applied here, on the inputs, never in the shared formulas.
#pragma once

#include <glm/glm.hpp>

#include "truelight/rt_reference/hypothesis.hpp"
#include "truelight/scenes/scene.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::rt {

struct LightRig {
  shading::DirectionalLight sun{};  // all zero when the scene's sun is off
  shading::SpotLight spots[shading::kMaxSpotLights]{};
  int spotCount = 0;
  glm::vec3 globalAmbient{0.0f};
  // Double-precision view-space copies, for the conditioning mask.
  glm::dvec3 spotPositionView[shading::kMaxSpotLights]{};
  glm::dvec3 spotDirectionView[shading::kMaxSpotLights]{};  // unit, where the spot points
};

LightRig makeLightRig(const scenes::Scene& scene, const glm::dmat4& viewFromWorld,
                      const HypothesisSetting& hypothesis);

}  // namespace truelight::rt
