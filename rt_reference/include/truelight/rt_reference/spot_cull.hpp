// Which spots may reach a point, or any point of a sphere: the reference's conservative cull of
// spots, not a formula. A spot is left out only where its shared terms are exactly 0 (the caller
// chooses the cosine k with a margin outside the cone, see src/lighting_mask.hpp), so that the
// sums over the spots kept are those over all, bit for bit.
#pragma once

#include <cmath>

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

// spotMayReachBall for one spot and many balls, its per-spot parts computed once (the same
// answers, bit for bit). Inline: the reference tests every spot for every packet.
class SpotBallTest {
 public:
  SpotBallTest() = default;
  SpotBallTest(const glm::dvec3& apex, const glm::dvec3& axis, double k);
  bool mayReach(const glm::dvec3& centre, double radius) const;
  // Whether every point of the ball lies inside the cone (spotMayReach holds at each): the ball's
  // centre inside it and farther from its side than the radius, by 1e-9 of the distances. False
  // for the cones mayReach always reaches (k outside [0, 1 - 1e-9], NaNs).
  bool containsBall(const glm::dvec3& centre, double radius) const;
  // spotMayReach at a point toLight away from the spot, with this cone.
  bool reachesAt(const glm::dvec3& toLight) const { return spotMayReach(toLight, axis_, k_); }

 private:
  // A point C from the apex P: along the axis, across it, and |C - P|.
  struct Placement {
    double along, across, toApex;
  };
  Placement place(const glm::dvec3& centre) const {
    const glm::dvec3 v = centre - apex_;
    const double along = glm::dot(v, axis_);
    return {along, glm::length(v - along * axis_), glm::length(v)};
  }

  glm::dvec3 apex_{0.0}, axis_{0.0, 0.0, -1.0};
  double k_ = 0.0, s_ = 1.0;  // cos and sin of the cone's half-angle
  bool always_ = true;        // k outside [0, 1 - 1e-9] or NaN
};

// Near k = 1 the point test's rounding moves the cone's edge by about 2^-52 / sin theta of the
// distance: below 1e-9 of it for sin theta >= 4.5e-5, k <= 1 - 1e-9.
inline SpotBallTest::SpotBallTest(const glm::dvec3& apex, const glm::dvec3& axis, double k)
    : apex_(apex), axis_(axis), k_(k), always_(!(k >= 0.0 && k <= 1.0 - 1e-9)) {
  if (!always_) s_ = std::sqrt(1.0 - k * k);
}

// From the apex P, along the unit axis D a = (C - P).D and across it rho = |C - P - a D|
// (computed so, without the cancellation of sqrt(|C - P|^2 - a^2)): in the half-plane of C, the
// cone's side runs from P along (cos theta, sin theta) = (k, s). Where C projects onto that
// side ahead of P (a k + rho s >= 0), the distance from C to the cone is rho k - a s (< 0
// inside it); elsewhere the nearest point is the apex. The two agree where they meet.
inline bool SpotBallTest::mayReach(const glm::dvec3& centre, double radius) const {
  if (always_) return true;
  const auto [along, across, toApex] = place(centre);
  const double distance = along * k_ + across * s_ >= 0.0 ? across * k_ - along * s_ : toApex;
  return !(distance > radius + 1e-9 * (toApex + radius));  // NaN: true
}

// Inside the cone (an angle from the axis below the half-angle, k >= 0) the centre projects onto
// the side ahead of the apex, and the nearest point of the cone's surface is on that side.
inline bool SpotBallTest::containsBall(const glm::dvec3& centre, double radius) const {
  if (always_) return false;
  const auto [along, across, toApex] = place(centre);
  if (!(along * k_ + across * s_ >= 0.0)) return false;
  return -(across * k_ - along * s_) > radius + 1e-9 * (toApex + radius);  // NaN: false
}

}  // namespace truelight::rt
