#include "truelight/rt_reference/packet_tracer.hpp"

#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "test_scenes.hpp"

namespace truelight::rt {
namespace {

// setLanes gives the bytes setLane gives lane by lane (in an x86-64-v3 build its AVX2 transposes
// against the scalar code): random segments, some inactive, some with tiny, huge and non-finite
// values.
TEST(PacketTracer, SetLanesIsSetLaneOnEveryLane) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  const double odd[] = {1e-40,
                        -3e38,
                        5e39,
                        std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::quiet_NaN(),
                        0.1};
  for (int round = 0; round < 20; ++round) {
    SegmentPacket rays;
    for (int i = 0; i < kPacketSize; ++i) {
      RaySegment& r = rays[i];
      r.origin = {value(rng), value(rng), value(rng)};
      r.direction = {value(rng), value(rng), value(rng)};
      r.tnear = value(rng);
      r.tfar = round % 4 == 0 ? odd[i % 6] : value(rng);
      r.active = (i + round) % 3 != 0;
      if (round % 5 == 1) r.origin[i % 3] = odd[(i + round) % 6];
    }
    RTCRayHit16 expected, got;
    std::memset(&expected, 0, sizeof(expected));
    std::memset(&got, 0, sizeof(got));
    for (int i = 0; i < kPacketSize; ++i) setLane(expected, i, rays[i]);
    setLanes(rays, got);
    ASSERT_EQ(std::memcmp(&expected, &got, sizeof(got)), 0) << "round " << round;
  }
}

// `copies` squares of side 2 in the plane z = 0 (testing::handBuiltSquare): triangle 0 below
// the diagonal from (-1, -1) to (1, 1) (y < x), triangle 1 above.
scenes::Scene squares(int copies) {
  scenes::Scene scene;
  scene.meshes.push_back(testing::handBuiltSquare(1.0f));
  scene.materials.push_back({});
  for (int i = 0; i < copies; ++i) {
    scenes::Object object;
    object.name = "square" + std::to_string(i);
    object.mesh = 0;
    object.material = 0;
    scene.objects.push_back(object);
  }
  return scene;
}

// othersNear for the cube of half-side `half` around (x, y, z), triangle `triangle` of surface
// `surface` left out.
bool othersNearCube(const RayScene& set, double x, double y, double z, double half, int surface,
                    int triangle) {
  const glm::dvec3 centre(x, y, z);
  return othersNear(set, centre - half, centre + half, surface, triangle);
}

// The depth-fight pre-test (othersNear) looks at the triangles themselves, not their bounding
// boxes: the other half of the square has the whole square as its box.
TEST(PacketTracer, OthersNearSeesOnlyTrianglesThatMeetTheBox) {
  const EmbreeDevice device;
  const scenes::Scene scene = squares(1);
  const RayScene set(device, scene);
  // Well inside triangle 0 (y < x): only triangle 0 is there.
  EXPECT_FALSE(othersNearCube(set, 0.5, -0.5, 0.0, 0.01, 0, 0));
  // The same box with triangle 1 left out instead: triangle 0 meets it.
  EXPECT_TRUE(othersNearCube(set, 0.5, -0.5, 0.0, 0.01, 0, 1));
  // Across the diagonal: triangle 1 meets it.
  EXPECT_TRUE(othersNearCube(set, 0.2, 0.2, 0.0, 0.01, 0, 0));
  // Above the plane (z from 0.02 to 0.04), over triangle 1: nothing there.
  EXPECT_FALSE(othersNearCube(set, -0.5, 0.5, 0.03, 0.01, 0, 0));
  // Far away: nothing.
  EXPECT_FALSE(othersNearCube(set, 5.0, 5.0, 5.0, 0.5, 0, 0));
  // Unsure (NaN in the box's low corner): near.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(othersNear(set, {nan, -0.01, -0.01}, {0.01, 0.01, 0.01}, 0, 0));
}

// Two coplanar copies fight: the other copy's triangle is near wherever the first one is.
TEST(PacketTracer, OthersNearSeesACoplanarCopy) {
  const EmbreeDevice device;
  const scenes::Scene scene = squares(2);
  const RayScene set(device, scene);
  EXPECT_TRUE(othersNearCube(set, 0.5, -0.5, 0.0, 0.01, 0, 0));
  EXPECT_TRUE(othersNearCube(set, 0.5, -0.5, 0.0, 0.01, 1, 0));
}

}  // namespace
}  // namespace truelight::rt
