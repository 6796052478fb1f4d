#include "truelight/rt_reference/packet_tracer.hpp"

#include <limits>

#include <gtest/gtest.h>

#include "test_scenes.hpp"

namespace truelight::rt {
namespace {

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
