// The double-precision geometry on known triangles: where a line meets a triangle's plane, with
// its unbounded barycentrics; which triangles meet without a discontinuity; a depth buffer's
// resolution.
#include "exact_geometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace truelight::rt::detail {
namespace {

const glm::dvec3 p0(-1.0, -1.0, -2.0), p1(3.0, -1.0, -2.0), p2(-1.0, 3.0, -2.0);

TEST(ExactGeometry, LineMeetsTheTrianglesPlaneWithItsBarycentrics) {
  // From the origin towards (0.5, 0.25, -1): the plane z = -2 at t = |(1, 0.5, -2)|, the point
  // (1, 0.5, -2) = (1 - u - v) p0 + u p1 + v p2 with u = 2 / 4, v = 1.5 / 4.
  const glm::dvec3 direction = glm::normalize(glm::dvec3(0.5, 0.25, -1.0));
  const PlaneHit hit = intersectPlane(glm::dvec3(0.0), direction, p0, p1, p2);
  ASSERT_TRUE(hit.ok);
  EXPECT_NEAR(hit.t, std::sqrt(1.0 + 0.25 + 4.0), 1e-15);
  EXPECT_NEAR(hit.b[1], 0.5, 1e-15);
  EXPECT_NEAR(hit.b[2], 0.375, 1e-15);
  EXPECT_NEAR(hit.b[0], 0.125, 1e-15);
}

TEST(ExactGeometry, BarycentricsAreUnboundedOutsideTheTriangle) {
  // (3, 3, -2) lies beyond the edge p1 p2: u + v = 2, so 1 - u - v = -1.
  const glm::dvec3 direction = glm::normalize(glm::dvec3(3.0, 3.0, -2.0));
  const PlaneHit hit = intersectPlane(glm::dvec3(0.0), direction, p0, p1, p2);
  ASSERT_TRUE(hit.ok);
  EXPECT_NEAR(hit.b[0], -1.0, 1e-14);
  EXPECT_NEAR(hit.b[1], 1.0, 1e-14);
  EXPECT_NEAR(hit.b[2], 1.0, 1e-14);
  // Behind the origin: a negative distance, still the plane's point.
  const PlaneHit behind = intersectPlane(glm::dvec3(0.0), -direction, p0, p1, p2);
  ASSERT_TRUE(behind.ok);
  EXPECT_NEAR(behind.t, -std::sqrt(22.0), 1e-14);
}

TEST(ExactGeometry, LineInThePlanesDirectionMeetsNothing) {
  EXPECT_FALSE(intersectPlane(glm::dvec3(0.0), glm::dvec3(1.0, 0.0, 0.0), p0, p1, p2).ok);
  // A degenerate triangle (its vertices on one line) has no plane.
  EXPECT_FALSE(
      intersectPlane(glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0), p0, p1, 0.5 * (p0 + p1)).ok);
}

TEST(ExactGeometry, TrianglesAreContinuousAcrossASharedEdgeOfOneSurface) {
  Surface a, b;
  TriangleRef t0{&a, nullptr, 0, 0, {0, 1, 2}};
  TriangleRef t1{&a, nullptr, 0, 1, {0, 2, 3}};  // shares the edge 0-2
  TriangleRef t2{&a, nullptr, 0, 2, {2, 4, 5}};  // shares the vertex 2 only
  TriangleRef other{&b, nullptr, 1, 1, {0, 2, 3}};
  EXPECT_TRUE(continuous(t0, t0));
  EXPECT_TRUE(continuous(t0, t1));
  EXPECT_FALSE(continuous(t0, t2));
  EXPECT_FALSE(continuous(t0, other));  // the same indices on another surface
}

TEST(ExactGeometry, DepthStepIsA24BitBuffersResolution) {
  scenes::Camera c;
  c.near = 0.1;
  c.far = 100.0;
  const CameraModel camera(c, 16, 16);
  // Window depth (f / (f - n)) (1 - n / d): its derivative n f / ((f - n) d^2), one step 2^-24.
  for (const double d : {0.1, 1.0, 50.0}) {
    const double expected = 0x1p-24 * (100.0 - 0.1) * d * d / (100.0 * 0.1);
    EXPECT_DOUBLE_EQ(depthStep(camera, d), expected) << d;
  }
  EXPECT_NEAR(depthStep(camera, 1.0), 5.95e-7, 1e-9);
}

}  // namespace
}  // namespace truelight::rt::detail
