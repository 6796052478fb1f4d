#include "truelight/rt_reference/camera_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace truelight::rt {

namespace {

double radians(double degrees) {
  return degrees * (std::numbers::pi / 180.0);
}

// Rotations written out (column-major, as GLM stores them): right-handed, about a main axis.
glm::dmat4 rotationX(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat4 m(1.0);
  m[1][1] = c;
  m[1][2] = s;
  m[2][1] = -s;
  m[2][2] = c;
  return m;
}

glm::dmat4 rotationY(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat4 m(1.0);
  m[0][0] = c;
  m[0][2] = -s;
  m[2][0] = s;
  m[2][2] = c;
  return m;
}

glm::dmat4 translation(const glm::dvec3& t) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void validate(const scenes::Camera& camera, int width, int height) {
  const std::string where = "camera '" + camera.name + "': ";
  if (width <= 0 || height <= 0 || width > kMaxImageSize || height > kMaxImageSize) {
    throw std::invalid_argument(where + "image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is outside 1.." +
                                std::to_string(kMaxImageSize));
  }
  if (!finite(camera.position) || !std::isfinite(camera.yawDegrees) ||
      !std::isfinite(camera.pitchDegrees)) {
    throw std::invalid_argument(where + "position, yaw and pitch must be finite");
  }
  if (!(camera.fovYDegrees > 0.0 && camera.fovYDegrees < 180.0)) {
    throw std::invalid_argument(where + "fovY must be in (0, 180) degrees, got " +
                                std::to_string(camera.fovYDegrees));
  }
  if (!(camera.near > 0.0 && camera.far > camera.near && std::isfinite(camera.far))) {
    throw std::invalid_argument(where + "near and far must satisfy 0 < near < far");
  }
}

}  // namespace

CameraModel::CameraModel(const scenes::Camera& camera, int width, int height)
    : width_(width), height_(height) {
  validate(camera, width, height);
  near_ = camera.near;
  far_ = camera.far;
  const double yaw = radians(camera.yawDegrees);
  const double pitch = radians(camera.pitchDegrees);
  viewFromWorld_ = rotationX(-pitch) * rotationY(-yaw) * translation(-camera.position);
  worldFromView_ = translation(camera.position) * rotationY(yaw) * rotationX(pitch);

  tanHalfFovY_ = std::tan(radians(camera.fovYDegrees) / 2.0);
  aspect_ = static_cast<double>(width) / static_cast<double>(height);
  const double n = camera.near, f = camera.far;
  clipFromView_ = glm::dmat4(0.0);
  clipFromView_[0][0] = 1.0 / (aspect_ * tanHalfFovY_);
  clipFromView_[1][1] = 1.0 / tanHalfFovY_;
  clipFromView_[2][2] = -(f + n) / (f - n);
  clipFromView_[2][3] = -1.0;
  clipFromView_[3][2] = -(2.0 * f * n) / (f - n);
}

glm::dvec2 CameraModel::imagePoint(const glm::dvec3& p, double depth) const {
  // viewDirectionThrough's x factor at ndc 1 is aspect * tan, its y factor tan.
  const double ax = aspect_ * tanHalfFovY_, ay = tanHalfFovY_;
  return {(p.x / (depth * ax) + 1.0) * 0.5 * width_, (1.0 - p.y / (depth * ay)) * 0.5 * height_};
}

}  // namespace truelight::rt
