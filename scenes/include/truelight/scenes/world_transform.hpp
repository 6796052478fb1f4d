// The scene's own evaluation of object transforms in double precision, for inspection
// (scene_info.hpp) and for the reference renderer. The rasterizer computes its own matrices from
// the same TransformSteps; this is what they are compared against.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "truelight/scenes/scene.hpp"

namespace truelight::scenes {

// The matrix of a list of steps applied to points in the order listed: the first step acts
// first, so objectFromSteps({a, b}) = B * A. Rotation axes are expected unit (the loader
// normalizes them).
glm::dmat4 objectFromSteps(const std::vector<TransformStep>& steps);

// The world transform of scene.objects[objectIndex]: its parent's world transform applied after
// its own steps.
glm::dmat4 worldFromObject(const Scene& scene, int objectIndex);

struct WorldSpot {
  glm::dvec3 position{0.0};
  glm::dvec3 direction{0.0, -1.0, 0.0};  // unit
};

// A spot's position (a point) and direction through its parent's world transform. The
// direction is a vector along which the light travels, so it is transformed by the matrix's
// linear part (not by the normal matrix) and then normalized.
WorldSpot worldSpot(const Scene& scene, const SpotLight& spot);

}  // namespace truelight::scenes
