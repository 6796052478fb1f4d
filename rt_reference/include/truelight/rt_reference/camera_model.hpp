// The reference's own camera: the course's view matrix and OpenGL's perspective, computed here
// in double precision from the scene's camera parameters (never from the rasterizer's
// matrices), and the ray through each image point.
#pragma once

#include <glm/glm.hpp>

#include "truelight/scenes/scene.hpp"

namespace truelight::rt {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit, world space
  double tnear = 0.0, tfar = 0.0;        // where it crosses the near and the far plane
};

class CameraModel {
 public:
  // Throws std::invalid_argument for a size of zero or beyond kMaxImageSize, a non-finite
  // position or angle, or a field of view outside (0, 180) degrees.
  CameraModel(const scenes::Camera& camera, int width, int height);

  // view = rotateX(-pitch) * rotateY(-yaw) * translate(-position), as the course builds it.
  const glm::dmat4& viewFromWorld() const { return viewFromWorld_; }
  const glm::dmat4& worldFromView() const { return worldFromView_; }
  // OpenGL's perspective (glm::perspective's convention: clip z in [-w, w]).
  const glm::dmat4& clipFromView() const { return clipFromView_; }
  double near() const { return near_; }
  double far() const { return far_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // The view-space direction (not normalized, z = -1) through the image point (x, y), in pixels
  // from the top-left corner of the image: the pixel centre of column i, row j is
  // (i + 0.5, j + 0.5). Row 0 is the top of the image.
  glm::dvec3 viewDirectionThrough(double x, double y) const;
  // Its inverse: the image point (x, y) of a view-space point at view depth `depth` (> 0; the
  // caller passes -p.z, or a clamped value for points cut at a plane).
  glm::dvec2 imagePoint(const glm::dvec3& p, double depth) const;
  // The world-space ray through the image point (x, y) (pixel centres at + 0.5), as the
  // reference traces every ray: from the eye (worldFromView's translation), along the view
  // direction times the inverse of its length (one division, not three), between the near and
  // the far plane (view depth 1 lies at distance |view direction|, whose z is -1).
  Ray rayThrough(double x, double y) const;

 private:
  int width_;
  int height_;
  double near_;
  double far_;
  double tanHalfFovY_;
  double aspect_;
  glm::dmat4 viewFromWorld_;
  glm::dmat4 worldFromView_;
  glm::dmat4 clipFromView_;
};

inline constexpr int kMaxImageSize = 16384;

// Inline: the reference sets up every ray of a frame with them.
inline glm::dvec3 CameraModel::viewDirectionThrough(double x, double y) const {
  const double ndcX = 2.0 * x / width_ - 1.0;
  const double ndcY = 1.0 - 2.0 * y / height_;
  return {ndcX * aspect_ * tanHalfFovY_, ndcY * tanHalfFovY_, -1.0};
}

inline Ray CameraModel::rayThrough(double x, double y) const {
  const glm::dvec3 view = viewDirectionThrough(x, y);
  const double length = glm::length(view);
  Ray ray;
  ray.origin = glm::dvec3(worldFromView_[3]);
  ray.direction = glm::dmat3(worldFromView_) * (view * (1.0 / length));
  ray.tnear = near_ * length;
  ray.tfar = far_ * length;
  return ray;
}

}  // namespace truelight::rt
