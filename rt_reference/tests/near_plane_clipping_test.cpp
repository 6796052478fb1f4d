// The near-miss pass's geometry alone: a triangle clipped at the near plane as GL clips it, in
// image points; inside tests and the probe point just inside an edge.
#include <cmath>

#include <gtest/gtest.h>

#include "edge_pass.hpp"

namespace truelight::rt::detail {
namespace {

// fovY 90 on 100x100: image point (50 + 50 x / d, 50 - 50 y / d) at view depth d; near 0.5.
CameraModel camera() {
  scenes::Camera c;
  c.fovYDegrees = 90.0;
  c.near = 0.5;
  c.far = 100.0;
  return CameraModel(c, 100, 100);
}

glm::dvec2 expectedImagePoint(glm::dvec3 p) {
  return {50.0 + 50.0 * p.x / -p.z, 50.0 - 50.0 * p.y / -p.z};
}

void expectNear(glm::dvec2 a, glm::dvec2 b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-9) << what;
  EXPECT_NEAR(a.y, b.y, 1e-9) << what;
}

TEST(NearPlaneClipping, TriangleInFrontIsItsThreeProjectedVertices) {
  const glm::dvec3 view[3] = {{-1.0, -1.0, -2.0}, {1.0, -1.0, -2.0}, {0.0, 1.0, -4.0}};
  const ClippedTriangle c = clipAtNearPlane(camera(), view);
  ASSERT_EQ(c.n, 3);
  EXPECT_TRUE(c.finite);
  for (int k = 0; k < 3; ++k) expectNear(c.v[k], expectedImagePoint(view[k]), "vertex");
}

TEST(NearPlaneClipping, EdgeThroughTheNearPlaneIsCutWhereItCrossesIt) {
  // Vertex 2 behind the eye: edges 1-2 and 2-0 cross depth 0.5 where the vertex 0/1 side
  // reaches it; the polygon is 0, 1, the crossing on 1-2, the crossing on 2-0.
  const glm::dvec3 view[3] = {{-1.0, 0.0, -2.0}, {1.0, 0.0, -2.0}, {0.0, 1.0, 1.0}};
  const ClippedTriangle c = clipAtNearPlane(camera(), view);
  ASSERT_EQ(c.n, 4);
  EXPECT_TRUE(c.finite);
  // On 1-2, depth 2 at 1 and -1 at 2: depth 0.5 half way, at (0.5, 0.5, -0.5).
  expectNear(c.v[0], expectedImagePoint(view[0]), "vertex 0");
  expectNear(c.v[1], expectedImagePoint(view[1]), "vertex 1");
  expectNear(c.v[2], expectedImagePoint({0.5, 0.5, -0.5}), "crossing on 1-2");
  expectNear(c.v[3], expectedImagePoint({-0.5, 0.5, -0.5}), "crossing on 2-0");
}

TEST(NearPlaneClipping, TriangleWithTwoVerticesBehindIsATriangleAgain) {
  const glm::dvec3 view[3] = {{0.0, 0.0, -3.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  const ClippedTriangle c = clipAtNearPlane(camera(), view);
  ASSERT_EQ(c.n, 3);
  // Depth 3 to 0 along each edge: 0.5 at 5/6 of the way.
  expectNear(c.v[0], expectedImagePoint(view[0]), "vertex 0");
  expectNear(c.v[1], expectedImagePoint({5.0 / 6.0, 0.0, -0.5}), "crossing on 0-1");
  expectNear(c.v[2], expectedImagePoint({0.0, 5.0 / 6.0, -0.5}), "crossing on 2-0");
}

TEST(NearPlaneClipping, TriangleBehindTheNearPlaneIsNothing) {
  const glm::dvec3 view[3] = {{-1.0, 0.0, -0.4}, {1.0, 0.0, -0.2}, {0.0, 1.0, 3.0}};
  EXPECT_LT(clipAtNearPlane(camera(), view).n, 2);
}

TEST(NearPlaneClipping, InsideIsStrictAndTheProbeIsJustInsideTheEdge) {
  ClippedTriangle c;
  c.n = 3;
  c.v[0] = {10.0, 10.0};
  c.v[1] = {20.0, 10.0};
  c.v[2] = {10.0, 20.0};
  const double area = twiceSignedArea(c);
  EXPECT_DOUBLE_EQ(area, 100.0);
  EXPECT_TRUE(strictlyInside(c, area, {12.0, 12.0}));
  EXPECT_FALSE(strictlyInside(c, area, {15.0, 10.0}));  // on an edge
  EXPECT_FALSE(strictlyInside(c, area, {21.0, 10.5}));
  // Wound the other way round: the same inside.
  std::swap(c.v[1], c.v[2]);
  EXPECT_DOUBLE_EQ(twiceSignedArea(c), -100.0);
  EXPECT_TRUE(strictlyInside(c, -100.0, {12.0, 12.0}));
  // Edge 2 is now (20, 10) -> (10, 10); its inward normal points to +y: 1e-3 px in.
  const glm::dvec2 probe = probeInside(c, -100.0, 2, {15.0, 10.0});
  EXPECT_NEAR(probe.x, 15.0, 1e-12);
  EXPECT_NEAR(probe.y, 10.0 + 1e-3, 1e-12);
  EXPECT_TRUE(strictlyInside(c, -100.0, probe));
  // A sliver thinner than 2e-3 px: half way across instead.
  ClippedTriangle sliver;
  sliver.n = 3;
  sliver.v[0] = {0.0, 0.0};
  sliver.v[1] = {10.0, 0.0};
  sliver.v[2] = {5.0, 1e-3};
  const double sliverArea = twiceSignedArea(sliver);
  const glm::dvec2 half = probeInside(sliver, sliverArea, 0, {5.0, 0.0});
  EXPECT_NEAR(half.y, 0.5e-3, 1e-12);
  EXPECT_TRUE(strictlyInside(sliver, sliverArea, half));
}

}  // namespace
}  // namespace truelight::rt::detail
