#include "truelight/rt_reference/screen_plane.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace truelight::rt {
namespace {

// A pinhole at the origin looking down -z, 1280x720, 60 degrees vertically; image y grows
// downwards.
ScreenRays pinhole() {
  const double s = std::tan(3.14159265358979323846 / 6.0) / 360.0;
  return {glm::dvec3(0.0), glm::dvec3(s, 0.0, 0.0), glm::dvec3(0.0, -s, 0.0),
          glm::dvec3(-640.0 * s, 360.0 * s, -1.0)};
}

// The attribute with vertex values w at (x, y), as the reference interpolates it.
bool attributeAt(const ScreenPlane& plane, const glm::dvec3& w, double x, double y, double& out) {
  glm::dvec3 b;
  if (!plane.at(x, y, b)) return false;
  out = b.x * w.x + b.y * w.y + b.z * w.z;
  return true;
}

// Random triangles in front of the eye (some huge, some seen almost edge-on), random texture
// coordinates, random 6x6-pixel boxes: wherever slopeBounds answers, every gradient it can meet
// and every unit difference between two of the box's points along x or y is within its bound.
// Most boxes are answered, and 90% of the bounds are within 10% of what a point of the box
// reaches: the bound is neither vacuous nor loose.
TEST(ScreenPlane, SlopeBoundsHoldEverywhereInTheBox) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0), coordinate(-60.0, 60.0);
  const ScreenRays rays = pinhole();
  int answered = 0, tight = 0;
  constexpr int kTriangles = 400, kBoxes = 20;
  for (int n = 0; n < kTriangles; ++n) {
    const double spread = std::exp(std::log(0.1) + unit(rng) * std::log(2000.0));  // 0.1 .. 200
    const glm::dvec3 centre(coordinate(rng), coordinate(rng), -1.0 - 150.0 * unit(rng));
    glm::dvec3 p[3];
    for (glm::dvec3& v : p) {
      v = centre + spread * glm::dvec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
    }
    const ScreenPlane plane(rays, p[0], p[1], p[2]);
    const glm::dvec3 attributes[2] = {{coordinate(rng), coordinate(rng), coordinate(rng)},
                                      {unit(rng), unit(rng), 3.0 * unit(rng)}};
    for (int k = 0; k < kBoxes; ++k) {
      const double x0 = -100.0 + 1480.0 * unit(rng), y0 = -100.0 + 920.0 * unit(rng);
      const ScreenBox box{x0, x0 + 6.0, y0, y0 + 6.0};
      glm::dvec2 bounds[2];
      if (!plane.slopeBounds(attributes, box, bounds)) continue;
      ++answered;
      for (int c = 0; c < 2; ++c) {
        const glm::dvec3& w = attributes[c];
        double reached = 0.0;
        for (int i = 0; i <= 12; ++i) {
          for (int j = 0; j <= 12; ++j) {
            const double x = x0 + 0.5 * i, y = y0 + 0.5 * j;
            glm::dvec3 gx, gy;
            plane.gradient(x, y, gx, gy);
            const double dx = std::abs(glm::dot(gx, w)), dy = std::abs(glm::dot(gy, w));
            ASSERT_LE(dx, bounds[c].x)
                << "triangle " << n << " box " << k << " at " << x << ", " << y;
            ASSERT_LE(dy, bounds[c].y)
                << "triangle " << n << " box " << k << " at " << x << ", " << y;
            reached = std::max({reached, dx / bounds[c].x, dy / bounds[c].y});
            double here = 0.0, right = 0.0, below = 0.0;
            ASSERT_TRUE(attributeAt(plane, w, x, y, here));
            if (x + 1.0 <= box.x1) {
              ASSERT_TRUE(attributeAt(plane, w, x + 1.0, y, right));
              ASSERT_LE(std::abs(right - here), bounds[c].x) << "triangle " << n << " box " << k;
            }
            if (y + 1.0 <= box.y1) {
              ASSERT_TRUE(attributeAt(plane, w, x, y + 1.0, below));
              ASSERT_LE(std::abs(below - here), bounds[c].y) << "triangle " << n << " box " << k;
            }
          }
        }
        if (reached > 0.9) ++tight;
      }
    }
  }
  EXPECT_GT(answered, kTriangles * kBoxes / 2);
  EXPECT_GT(tight, 2 * answered * 9 / 10);  // of the 2 x answered bounds
}

// The ground plane seen from 1.7 m above it: the attribute x (texture coordinate per metre) has
// a known slope at every pixel, and the bound over a box is the largest of them but for the
// margin; a box that reaches above the horizon (where the rays miss the plane) gets no bound.
TEST(ScreenPlane, SlopeBoundsOfTheGroundAndTheHorizon) {
  const ScreenRays rays = pinhole();
  const glm::dvec3 p0(0.0, -1.7, 0.0), p1(1.0, -1.7, 0.0), p2(0.0, -1.7, -1.0);
  const ScreenPlane plane(rays, p0, p1, p2);
  const glm::dvec3 attributes[2] = {{0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};  // world x, -z
  // Along an image row, world x = (x - 640) s t with t = 1.7 / (s (y - 360)): slope 1.7 / (y -
  // 360) metres per pixel, largest on the box's row nearest the horizon. The bound divides the
  // largest numerator of the quotient rule (on the farthest row) by the least denominator (on the
  // nearest): above the slope by the ratio of the rows' distances to the horizon.
  for (const double top : {500.0, 400.0}) {
    glm::dvec2 bounds[2];
    ASSERT_TRUE(plane.slopeBounds(attributes, {600.0, 606.0, top, top + 6.0}, bounds));
    const double slope = 1.7 / (top - 360.0), ratio = (top + 6.0 - 360.0) / (top - 360.0);
    EXPECT_GE(bounds[0].x, slope) << top;
    EXPECT_LE(bounds[0].x, slope * ratio * (1.0 + 1e-6)) << top;  // the margin: 2e-9 of it here
  }
  glm::dvec2 bounds[2];
  EXPECT_FALSE(plane.slopeBounds(attributes, {600.0, 606.0, 357.0, 363.0}, bounds));
  EXPECT_FALSE(plane.slopeBounds(attributes, {600.0, 606.0, 100.0, 106.0}, bounds));
}

}  // namespace
}  // namespace truelight::rt
