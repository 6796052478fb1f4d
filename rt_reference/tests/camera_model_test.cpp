#include "truelight/rt_reference/camera_model.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace truelight::rt {
namespace {

scenes::Camera makeCamera(double yaw, double pitch, glm::dvec3 position = {0.0, 0.0, 0.0}) {
  scenes::Camera camera;
  camera.name = "test";
  camera.position = position;
  camera.yawDegrees = yaw;
  camera.pitchDegrees = pitch;
  camera.fovYDegrees = 70.0;
  camera.near = 0.1;
  camera.far = 100.0;
  return camera;
}

// The centre of an odd-sized image is the centre of its middle pixel.
glm::dvec3 centreRay(const scenes::Camera& camera) {
  const CameraModel model(camera, 101, 51);
  return model.rayThrough(50.5, 25.5).direction;
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraModel, YawAndPitchZeroLooksDownMinusZ) {
  expectNear(centreRay(makeCamera(0.0, 0.0)), {0.0, 0.0, -1.0}, 1e-12);
}

TEST(CameraModel, PositiveYawTurnsLeft) {
  // Seen from +Y, looking down -Z and turning counter-clockwise by 90 degrees faces -X.
  expectNear(centreRay(makeCamera(90.0, 0.0)), {-1.0, 0.0, 0.0}, 1e-12);
  const double s = std::sqrt(0.5);
  expectNear(centreRay(makeCamera(-45.0, 0.0)), {s, 0.0, -s}, 1e-12);
}

TEST(CameraModel, PositivePitchTiltsUp) {
  const double a = 30.0 * M_PI / 180.0;
  expectNear(centreRay(makeCamera(0.0, 30.0)), {0.0, std::sin(a), -std::cos(a)}, 1e-12);
  // Pitch acts after yaw: yaw 90 then pitch 30 tilts up while facing -X.
  expectNear(centreRay(makeCamera(90.0, 30.0)), {-std::cos(a), std::sin(a), 0.0}, 1e-12);
}

TEST(CameraModel, ViewMatricesAreInverses) {
  const CameraModel model(makeCamera(37.0, -12.0, {3.0, -2.0, 40.0}), 640, 360);
  const glm::dmat4 product = model.viewFromWorld() * model.worldFromView();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(product[c][r], c == r ? 1.0 : 0.0, 1e-12);
  }
}

TEST(CameraModel, ProjectionIsOpenGLPerspective) {
  const CameraModel model(makeCamera(0.0, 0.0), 640, 360);
  const glm::dmat4 expected = glm::perspective(glm::radians(70.0), 640.0 / 360.0, 0.1, 100.0);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(model.clipFromView()[c][r], expected[c][r], 1e-12);
  }
}

// A point along the ray through a pixel centre projects back onto that pixel centre through
// the view and projection matrices and the viewport transform (row 0 at the top).
TEST(CameraModel, RaysProjectBackOntoTheirPixelCentres) {
  const int width = 320, height = 180;
  const CameraModel model(makeCamera(-52.0, -8.0, {-3.0, 1.5, 5.0}), width, height);
  const glm::dmat4 clipFromWorld = model.clipFromView() * model.viewFromWorld();
  for (int row : {0, 17, 90, 179}) {
    for (int column : {0, 1, 160, 319}) {
      const Ray ray = model.rayThrough(column + 0.5, row + 0.5);
      for (double t : {0.5, 7.0, 60.0}) {
        const glm::dvec4 clip = clipFromWorld * glm::dvec4(ray.origin + t * ray.direction, 1.0);
        const double x = (clip.x / clip.w + 1.0) * 0.5 * width;
        const double y = (1.0 - clip.y / clip.w) * 0.5 * height;
        EXPECT_NEAR(x, column + 0.5, 1e-8) << "pixel " << column << "," << row << " t " << t;
        EXPECT_NEAR(y, row + 0.5, 1e-8) << "pixel " << column << "," << row << " t " << t;
      }
      // The ray is unit and its segment's ends lie on the near and the far plane.
      EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-14);
      const auto depth = [&](double t) {
        return -(model.viewFromWorld() * glm::dvec4(ray.origin + t * ray.direction, 1.0)).z;
      };
      EXPECT_NEAR(depth(ray.tnear), model.near(), 1e-12 * model.far());
      EXPECT_NEAR(depth(ray.tfar), model.far(), 1e-12 * model.far());
    }
  }
}

TEST(CameraModel, RefusesAbsurdInput) {
  const scenes::Camera good = makeCamera(0.0, 0.0);
  EXPECT_THROW(CameraModel(good, 0, 100), std::invalid_argument);
  EXPECT_THROW(CameraModel(good, 100, kMaxImageSize + 1), std::invalid_argument);
  scenes::Camera bad = good;
  bad.fovYDegrees = 0.0;
  EXPECT_THROW(CameraModel(bad, 10, 10), std::invalid_argument);
  bad = good;
  bad.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(CameraModel(bad, 10, 10), std::invalid_argument);
  bad = good;
  bad.far = bad.near;
  EXPECT_THROW(CameraModel(bad, 10, 10), std::invalid_argument);
  try {
    CameraModel(good, 0, 5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0x5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truelight::rt
