// A triangle's barycentrics as functions of the image point (x, y), for the reference's
// per-pixel work on a triangle it has hit (texture derivatives, edge distances): the ray
// direction is linear in (x, y), so Moller-Trumbore's triple products are too, and u = U / D,
// v = V / D with U, V, D affine in (x, y). Exact (no finite differences), cheap to evaluate at
// many points.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace truelight::rt {

// The camera's rays as functions of the image point: the world-space ray through (x, y) leaves
// `eye` along x dx + y dy + d0.
struct ScreenRays {
  glm::dvec3 eye{0.0};
  glm::dvec3 dx{0.0}, dy{0.0}, d0{0.0};
};

// A box of image points, [x0, x1] x [y0, y1].
struct ScreenBox {
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
};

class ScreenPlane {
 public:
  ScreenPlane() = default;
  // The triangle (p0, p1, p2), world space; b_0, b_1, b_2 weigh its vertices in that order.
  ScreenPlane(const ScreenRays& rays, const glm::dvec3& p0, const glm::dvec3& p1,
              const glm::dvec3& p2);
  // The barycentrics where the ray through (x, y) meets the triangle's plane; false where the
  // plane is edge-on or behind the eye.
  bool at(double x, double y, glm::dvec3& b) const;
  // d b_k / dx and d b_k / dy at (x, y) (the quotient rule).
  void gradient(double x, double y, glm::dvec3& dx, glm::dvec3& dy) const;
  // For each attributes[c], the vertex values w of an attribute sum_k w_k b_k: bounds on its
  // |d/dx| (out[c].x) and |d/dy| (out[c].y) over `box`, at or above every value that `gradient`
  // gives there, and every difference of `at`'s values at two points of the box a unit apart
  // along x or y, as double computes them (rounding included, with room to spare). False where
  // the plane is not in front of the eye at every point of the box, or a bound is not finite.
  bool slopeBounds(const glm::dvec3 (&attributes)[2], const ScreenBox& box,
                   glm::dvec2 (&out)[2]) const;

 private:
  glm::dvec3 u_{0.0}, v_{0.0}, d_{0.0};  // coefficients of x, y, 1
  double tSign_ = 1.0;                   // the sign D must have for t > 0
};

// Inline, as `gradient`: the reference evaluates them at every textured fragment.
inline bool ScreenPlane::at(double x, double y, glm::dvec3& b) const {
  const double d = d_.x * x + d_.y * y + d_.z;
  if (!(std::abs(d) > 1e-300) || d * tSign_ <= 0.0) return false;
  const double inverse = 1.0 / d;
  const double u = (u_.x * x + u_.y * y + u_.z) * inverse,
               v = (v_.x * x + v_.y * y + v_.z) * inverse;
  b = {1.0 - u - v, u, v};
  return true;
}

inline void ScreenPlane::gradient(double x, double y, glm::dvec3& dx, glm::dvec3& dy) const {
  const double d = d_.x * x + d_.y * y + d_.z;
  const double u = u_.x * x + u_.y * y + u_.z, v = v_.x * x + v_.y * y + v_.z;
  const double inverse = 1.0 / (d * d);
  const double ux = (u_.x * d - u * d_.x) * inverse, uy = (u_.y * d - u * d_.y) * inverse;
  const double vx = (v_.x * d - v * d_.x) * inverse, vy = (v_.y * d - v * d_.y) * inverse;
  dx = {-ux - vx, ux, vx};
  dy = {-uy - vy, uy, vy};
}

}  // namespace truelight::rt
