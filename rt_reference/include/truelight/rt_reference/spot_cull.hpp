// Which spots may reach a point, or any point of a sphere: the reference's conservative cull of
// spots, not a formula. A spot is left out only where its shared terms are exactly 0 (the caller
// chooses the cosine k with a margin outside the cone, see reference_renderer.cpp), so that the
// sums over the spots kept are those over all, bit for bit.
#pragma once

#include <glm/glm.hpp>

namespace truelight::rt {

// Whether a point toLight away from a spot (the spot's position minus the point) lies within the
// cone of cosine k around the spot's unit `axis`: dot(toLight / |toLight|, -axis) >= k, without a
// square root or a division. At the spot itself (toLight = 0), or with NaNs: true. Inline: it
// runs for every candidate spot at every fragment.
inline bool spotMayReach(const glm::dvec3& toLight, const glm::dvec3& axis, double k) {
  const double c = -glm::dot(toLight, axis), d2 = glm::dot(toLight, toLight);
  if (!(d2 > 0.0)) return true;  // at the spot itself: the shared functions decide
  const double kd2 = k * k * d2;
  const bool outside = k >= 0.0 ? (c < 0.0 || c * c < kd2) : (c < 0.0 && c * c > kd2);
  return !outside;
}

// Whether spotMayReach may hold anywhere in the ball (centre, radius) for the spot at `apex`:
// false only where the ball's distance to the cone exceeds its radius by 1e-9 of the distances
// (far above the rounding of either test), so that every point of it lies outside. Cones wider
// than a half-space (k < 0), k above 1 - 1e-9 and NaNs: true.
bool spotMayReachBall(const glm::dvec3& apex, const glm::dvec3& axis, double k,
                      const glm::dvec3& centre, double radius);

}  // namespace truelight::rt
