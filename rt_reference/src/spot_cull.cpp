#include "truelight/rt_reference/spot_cull.hpp"

#include <algorithm>
#include <cmath>

namespace truelight::rt {

// From the apex P, along the unit axis D a = (C - P).D and across it rho = |C - P - a D|
// (computed so, without the cancellation of sqrt(|C - P|^2 - a^2)): in the half-plane of C, the
// cone's side runs from P along (cos theta, sin theta) = (k, s). Where C projects onto that
// side ahead of P (a k + rho s >= 0), the distance from C to the cone is rho k - a s (< 0
// inside it); elsewhere the nearest point is the apex. The two agree where they meet.
bool spotMayReachBall(const glm::dvec3& apex, const glm::dvec3& axis, double k,
                      const glm::dvec3& centre, double radius) {
  // Near k = 1 the point test's rounding moves the cone's edge by about 2^-52 / sin theta of the
  // distance: below 1e-9 of it for sin theta >= 4.5e-5, k <= 1 - 1e-9.
  if (!(k >= 0.0 && k <= 1.0 - 1e-9)) return true;
  const glm::dvec3 v = centre - apex;
  const double along = glm::dot(v, axis), across = glm::length(v - along * axis);
  const double s = std::sqrt(1.0 - k * k), toApex = glm::length(v);
  const double distance = along * k + across * s >= 0.0 ? across * k - along * s : toApex;
  return !(distance > radius + 1e-9 * (toApex + radius));  // NaN: true
}

}  // namespace truelight::rt
