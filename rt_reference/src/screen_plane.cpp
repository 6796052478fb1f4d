#include "truelight/rt_reference/screen_plane.hpp"

#include <algorithm>
#include <limits>

namespace truelight::rt {

ScreenPlane::ScreenPlane(const ScreenRays& rays, const glm::dvec3& p0, const glm::dvec3& p1,
                         const glm::dvec3& p2) {
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 t = rays.eye - p0;
  const auto coefficients = [&](const glm::dvec3& a) {
    return glm::dvec3(glm::dot(rays.dx, a), glm::dot(rays.dy, a), glm::dot(rays.d0, a));
  };
  u_ = coefficients(glm::cross(e2, t));
  v_ = coefficients(glm::cross(t, e1));
  d_ = coefficients(glm::cross(e2, e1));
  tSign_ = glm::dot(e2, glm::cross(t, e1)) >= 0.0 ? 1.0 : -1.0;
}

// With A = N / D (N = w_0 D + (w_1 - w_0) U + (w_2 - w_0) V, affine), dA/dx = (N_x D - N D_x) /
// D^2, whose numerator is affine in y alone, a y + b_x, and dA/dy's in x alone, -a x + b_y: their
// greatest magnitudes over the box are at its edges, and D's least magnitude is at a corner
// (affine, of one sign throughout where it has that sign at the four). A difference of A at two
// points a unit apart is its derivative somewhere between them (the mean value theorem). The
// margin is 10^-12 of the magnitudes that the double computations round (the products of the
// quotient rule; the attribute's values, which a difference subtracts), several hundred times
// their rounding.
bool ScreenPlane::slopeBounds(const glm::dvec3 (&attributes)[2], const ScreenBox& box,
                              glm::dvec2 (&out)[2]) const {
  double leastD = std::numeric_limits<double>::infinity();
  for (const double x : {box.x0, box.x1}) {
    for (const double y : {box.y0, box.y1}) {
      const double d = d_.x * x + d_.y * y + d_.z;
      if (!(std::abs(d) > 1e-300) || d * tSign_ <= 0.0) return false;  // as `at` requires
      leastD = std::min(leastD, std::abs(d));
    }
  }
  const double X = std::max(std::abs(box.x0), std::abs(box.x1));
  const double Y = std::max(std::abs(box.y0), std::abs(box.y1));
  const glm::dvec3 magnitudes = glm::abs(u_) + glm::abs(v_) + glm::abs(d_);
  const double largest = magnitudes.x * X + magnitudes.y * Y + magnitudes.z;  // >= |U|, |V|, |D|
  const double slopes = magnitudes.x + magnitudes.y;
  const double inverse = 1.0 / (leastD * leastD);
  for (int c = 0; c < 2; ++c) {
    const glm::dvec3& w = attributes[c];
    const glm::dvec3 n = w.x * d_ + (w.y - w.x) * u_ + (w.z - w.x) * v_;
    const double a = n.x * d_.y - n.y * d_.x;
    const double bx = n.x * d_.z - n.z * d_.x, by = n.y * d_.z - n.z * d_.y;
    const double alongX = std::max(std::abs(a * box.y0 + bx), std::abs(a * box.y1 + bx));
    const double alongY = std::max(std::abs(by - a * box.x0), std::abs(by - a * box.x1));
    const double weights = std::abs(w.x) + std::abs(w.y) + std::abs(w.z);
    const double margin = 1e-12 * weights * largest * (slopes * inverse + 1.0 / leastD);
    out[c] = {alongX * inverse + margin, alongY * inverse + margin};
  }
  return std::isfinite(out[0].x + out[0].y + out[1].x + out[1].y);
}

}  // namespace truelight::rt
