#include "truelight/rt_reference/spot_cull.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace truelight::rt {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return glm::normalize(glm::dvec3(n(rng), n(rng), n(rng)));
}

// A unit vector at angle `theta` from the unit `axis`, turned by `turn` around it.
glm::dvec3 atAngle(const glm::dvec3& axis, double theta, double turn) {
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(axis, helper)), w = glm::cross(axis, u);
  return std::cos(theta) * axis + std::sin(theta) * (std::cos(turn) * u + std::sin(turn) * w);
}

bool reaches(const glm::dvec3& apex, const glm::dvec3& axis, double k, const glm::dvec3& point) {
  return spotMayReach(apex - point, axis, k);  // the cone opens along axis from the apex
}

TEST(SpotCull, PointTestIsTheConeOfItsCosine) {
  const glm::dvec3 apex(1.0, 5.0, -2.0), axis(0.0, -1.0, 0.0);
  const double k = std::cos(30.0 * kPi / 180.0);
  EXPECT_TRUE(reaches(apex, axis, k, apex + 3.0 * atAngle(axis, 0.999 * kPi / 6.0, 1.0)));
  EXPECT_FALSE(reaches(apex, axis, k, apex + 3.0 * atAngle(axis, 1.001 * kPi / 6.0, 1.0)));
  EXPECT_FALSE(reaches(apex, axis, k, apex - 3.0 * axis));  // behind the spot
  EXPECT_TRUE(reaches(apex, axis, k, apex));                // at the spot: the shading decides
  // Wider than a half-space: everything but a cone behind it.
  EXPECT_TRUE(reaches(apex, axis, -0.5, apex + atAngle(axis, 0.6 * kPi, 2.0)));
  EXPECT_FALSE(reaches(apex, axis, -0.5, apex - axis));
}

// The ball test never leaves out a spot that reaches a point of the ball: random cones and
// balls, each ball left out probed at random inner points, on its surface and at the surface
// point nearest the cone's axis line. Enough of them are left out for that to mean something.
TEST(SpotCull, BallLeftOutOnlyWhereNoPointOfItIsReached) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), box(-20.0, 20.0);
  int leftOut = 0;
  constexpr int kBalls = 3000;
  for (int n = 0; n < kBalls; ++n) {
    const glm::dvec3 apex(box(rng), box(rng), box(rng)), axis = randomUnit(rng);
    const double k = 0.999 * unit(rng);
    const glm::dvec3 centre(box(rng), box(rng), box(rng));
    const double radius = std::exp(std::log(0.01) + unit(rng) * std::log(2000.0));  // 0.01 .. 20
    if (spotMayReachBall(apex, axis, k, centre, radius)) continue;
    ++leftOut;
    for (int p = 0; p < 200; ++p) {
      const double r = radius * (p < 100 ? std::cbrt(unit(rng)) : 1.0);
      const glm::dvec3 point = centre + r * randomUnit(rng);
      ASSERT_FALSE(reaches(apex, axis, k, point)) << "ball " << n << " point " << p;
    }
    // The ball's point nearest the cone: towards the cone's nearest point, on its side or at
    // the apex (the ball lies outside the cone).
    const glm::dvec3 v = centre - apex;
    const double along = glm::dot(v, axis);
    const glm::dvec3 radial = v - along * axis;
    const double across = glm::length(radial), s = std::sqrt(1.0 - k * k);
    glm::dvec3 nearest = apex;
    if (across > 0.0 && along * k + across * s > 0.0) {
      const glm::dvec3 side = k * axis + s * (radial / across);
      nearest = apex + glm::dot(v, side) * side;
    }
    ASSERT_FALSE(reaches(apex, axis, k, centre + radius * glm::normalize(nearest - centre)));
  }
  EXPECT_GT(leftOut, kBalls / 5);
}

// Balls just outside the cone's side, and just inside it, at several scales and cosines: left
// out at a gap of 1e-6 of the distances, kept (and a point of them reached) at an overlap of as
// much. The margin is far below what a packet's ball needs, and never on the wrong side.
TEST(SpotCull, BallTangentToTheConeFromEitherSide) {
  for (double k : {0.0, 0.2, 0.5, 0.866, 0.999}) {
    for (double scale : {1e-2, 1.0, 1e3}) {
      const glm::dvec3 apex = scale * glm::dvec3(0.3, 2.0, -1.0);
      const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
      const double theta = std::acos(k);
      const glm::dvec3 side = atAngle(axis, theta, 0.7);               // along the cone's side
      const glm::dvec3 outward = atAngle(axis, theta + kPi / 2, 0.7);  // its normal, outwards
      const glm::dvec3 onSide = apex + 5.0 * scale * side;
      const double radius = 0.5 * scale, gap = 1e-6 * 5.0 * scale;
      const glm::dvec3 outside = onSide + (radius + gap) * outward;
      EXPECT_FALSE(spotMayReachBall(apex, axis, k, outside, radius)) << k << " " << scale;
      const glm::dvec3 overlapping = onSide + (radius - gap) * outward;
      EXPECT_TRUE(spotMayReachBall(apex, axis, k, overlapping, radius)) << k << " " << scale;
      EXPECT_TRUE(reaches(apex, axis, k, overlapping - radius * outward)) << k << " " << scale;
    }
  }
}

// Within rounding of the cone the ball is kept: touching it, or 1e-11 of the distances clear of
// it, at coordinates near 1e4 with a small ball (where the margin matters); a margin of 0, or of
// the wrong sign, fails this.
TEST(SpotCull, BallWithinRoundingOfTheConeIsKept) {
  for (double k : {0.0, 0.5, 0.999}) {
    const glm::dvec3 apex(9000.0, 200.0, -7000.0);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
    const double theta = std::acos(k);
    const glm::dvec3 side = atAngle(axis, theta, 2.0),
                     outward = atAngle(axis, theta + kPi / 2, 2.0);
    const glm::dvec3 onSide = apex + 3000.0 * side;
    const double radius = 0.01;
    EXPECT_TRUE(spotMayReachBall(apex, axis, k, onSide + radius * outward, radius)) << k;
    EXPECT_TRUE(spotMayReachBall(apex, axis, k, onSide + (radius + 3e-8) * outward, radius)) << k;
    EXPECT_FALSE(spotMayReachBall(apex, axis, k, onSide + (radius + 1e-3) * outward, radius)) << k;
  }
}

TEST(SpotCull, BallBehindTheApexOrAroundIt) {
  const glm::dvec3 apex(0.0, 4.0, 0.0), axis(0.0, -1.0, 0.0);
  const double k = 0.5;
  // Behind the spot: left out while the ball stays clear of the apex, kept once it holds it.
  EXPECT_FALSE(spotMayReachBall(apex, axis, k, apex - 2.0 * axis, 1.9));
  EXPECT_TRUE(spotMayReachBall(apex, axis, k, apex - 2.0 * axis, 2.1));
  // Above it and aside, more than 90 degrees from the cone's side (60 degrees from the axis):
  // the nearest point is the apex, sqrt(10) away.
  EXPECT_FALSE(spotMayReachBall(apex, axis, k, apex + glm::dvec3(1.0, 3.0, 0.0), 3.1));
  EXPECT_TRUE(spotMayReachBall(apex, axis, k, apex + glm::dvec3(1.0, 3.0, 0.0), 3.2));
  // Beside it, less than 90 degrees from the side: 3 cos 60 + 0.5 sin 60 from the side.
  const double fromSide = 1.5 + 0.25 * std::sqrt(3.0);
  EXPECT_FALSE(spotMayReachBall(apex, axis, k, apex + glm::dvec3(3.0, 0.5, 0.0), 0.999 * fromSide));
  EXPECT_TRUE(spotMayReachBall(apex, axis, k, apex + glm::dvec3(3.0, 0.5, 0.0), 1.001 * fromSide));
}

// A ball the test says is inside the cone has every point inside it: random cones and balls,
// each ball said inside probed at random inner points, on its surface and at the surface point
// nearest the cone's side. Enough of them are said inside for that to mean something, and a
// ball that reaches out of the cone is never.
TEST(SpotCull, BallContainedOnlyWhereEveryPointOfItIsInside) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0), box(-20.0, 20.0);
  int contained = 0, straddling = 0;
  constexpr int kBalls = 3000;
  for (int n = 0; n < kBalls; ++n) {
    const glm::dvec3 apex(box(rng), box(rng), box(rng)), axis = randomUnit(rng);
    const double k = 0.999 * unit(rng);
    // Centres inside the cone, mostly: along the axis, turned off it by up to the half-angle.
    const double theta = std::acos(k) * 1.2 * unit(rng), along = 30.0 * unit(rng);
    const glm::dvec3 centre = apex + along * atAngle(axis, theta, 6.3 * unit(rng));
    const double radius = std::exp(std::log(0.01) + unit(rng) * std::log(1000.0));  // 0.01 .. 10
    const SpotBallTest test(apex, axis, k);
    const glm::dvec3 v = centre - apex;
    const glm::dvec3 radial = v - glm::dot(v, axis) * axis;
    const double across = glm::length(radial), s = std::sqrt(1.0 - k * k);
    // The ball's point nearest the cone's side, outward from the axis (its farthest angle).
    const glm::dvec3 outward =
        across > 0.0 ? s * axis * -1.0 + k * (radial / across) : atAngle(axis, 0.5 * 3.14159, 0.0);
    const glm::dvec3 nearestSide = centre + radius * glm::normalize(outward);
    if (!test.containsBall(centre, radius)) {
      straddling += !reaches(apex, axis, k, nearestSide) && reaches(apex, axis, k, centre);
      continue;
    }
    ++contained;
    ASSERT_TRUE(test.mayReach(centre, radius)) << "ball " << n;
    ASSERT_TRUE(reaches(apex, axis, k, nearestSide)) << "ball " << n;
    for (int p = 0; p < 200; ++p) {
      const double r = radius * (p < 100 ? std::cbrt(unit(rng)) : 1.0);
      ASSERT_TRUE(reaches(apex, axis, k, centre + r * randomUnit(rng))) << "ball " << n;
    }
  }
  EXPECT_GT(contained, kBalls / 5);
  EXPECT_GT(straddling, kBalls / 20);
}

// Balls on the axis, just inside the side and just across it: contained at a gap of 1e-6 of the
// distances, not at an overlap of as much; narrow cones, wide ones and NaNs never.
TEST(SpotCull, BallContainedAtTheSideAndNeverWhereUnsure) {
  const glm::dvec3 apex(0.0, 4.0, 0.0), axis(0.0, -1.0, 0.0);
  const double k = 0.5, s = std::sqrt(0.75);
  const SpotBallTest test(apex, axis, k);
  // 10 along the axis: the side is 10 sin 60 degrees away.
  const glm::dvec3 onAxis = apex + 10.0 * axis;
  EXPECT_TRUE(test.containsBall(onAxis, 10.0 * s * (1.0 - 1e-6)));
  EXPECT_FALSE(test.containsBall(onAxis, 10.0 * s * (1.0 + 1e-6)));
  EXPECT_FALSE(test.containsBall(apex - 10.0 * axis, 1.0));  // behind the spot
  EXPECT_FALSE(SpotBallTest(apex, axis, 1.0).containsBall(onAxis, 1e-6));
  EXPECT_FALSE(SpotBallTest(apex, axis, -0.1).containsBall(onAxis, 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(test.containsBall(glm::dvec3(nan, 0.0, 0.0), 1.0));
  EXPECT_FALSE(test.containsBall(onAxis, nan));
}

TEST(SpotCull, WideConesAndNaNsAreKept) {
  const glm::dvec3 apex(0.0, 4.0, 0.0), axis(0.0, -1.0, 0.0);
  EXPECT_TRUE(spotMayReachBall(apex, axis, -0.1, apex - 10.0 * axis, 1.0));
  // A cone too narrow for the margin: kept even well off its axis.
  EXPECT_TRUE(spotMayReachBall(apex, axis, 1.0, apex + 10.0 * axis + glm::dvec3(3, 0, 0), 1.0));
  EXPECT_TRUE(
      spotMayReachBall(apex, axis, 1.0 - 1e-12, apex + 10.0 * axis + glm::dvec3(3, 0, 0), 1.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(spotMayReachBall(apex, axis, 0.5, glm::dvec3(nan, 0.0, 0.0), 1.0));
  EXPECT_TRUE(spotMayReachBall(apex, axis, 0.5, apex - 10.0 * axis, nan));
}

}  // namespace
}  // namespace truelight::rt
