// worldFromObject and worldSpot: step order, parent chains and spots on parents.
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/scenes/world_transform.hpp"

namespace truelight::scenes {
namespace {

TransformStep scale(glm::dvec3 s) {
  return {TransformStep::Kind::Scale, s, 0.0};
}
TransformStep rotate(glm::dvec3 axis, double degrees) {
  return {TransformStep::Kind::Rotate, axis, degrees};
}
TransformStep translate(glm::dvec3 t) {
  return {TransformStep::Kind::Translate, t, 0.0};
}

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) {
  return glm::dvec3(m * glm::dvec4(p, 1.0));
}

void expectNear(glm::dvec3 actual, glm::dvec3 expected) {
  EXPECT_NEAR(glm::distance(actual, expected), 0.0, 1e-12)
      << "got [" << actual.x << ", " << actual.y << ", " << actual.z << "], expected ["
      << expected.x << ", " << expected.y << ", " << expected.z << "]";
}

TEST(WorldTransform, StepsActInTheOrderWritten) {
  const auto rotateThenScale = objectFromSteps({rotate({0, 0, 1}, 90), scale({4, 1, 0.5})});
  const auto scaleThenRotate = objectFromSteps({scale({4, 1, 0.5}), rotate({0, 0, 1}, 90)});
  // (1, 0, 0) rotated to (0, 1, 0), then scaled: y is kept.
  expectNear(apply(rotateThenScale, {1, 0, 0}), {0, 1, 0});
  // (1, 0, 0) scaled to (4, 0, 0), then rotated to (0, 4, 0).
  expectNear(apply(scaleThenRotate, {1, 0, 0}), {0, 4, 0});
  expectNear(apply(objectFromSteps({scale({2, 2, 2}), translate({1, 0, 0})}), {1, 0, 0}),
             {3, 0, 0});
  expectNear(apply(objectFromSteps({translate({1, 0, 0}), scale({2, 2, 2})}), {1, 0, 0}),
             {4, 0, 0});
}

TEST(WorldTransform, RotationIsRightHanded) {
  // +90 degrees about +Y takes +Z to +X.
  expectNear(apply(objectFromSteps({rotate({0, 1, 0}, 90)}), {0, 0, 1}), {1, 0, 0});
}

TEST(WorldTransform, ChildrenFollowTheirParents) {
  Scene scene;
  scene.objects.resize(3);
  scene.objects[0].transform = {rotate({0, 1, 0}, 90), translate({10, 0, 0})};
  scene.objects[1].parent = 0;
  scene.objects[1].transform = {translate({0, 0, 1})};
  scene.objects[2].parent = 1;
  scene.objects[2].transform = {scale({2, 2, 2})};
  // Child origin: (0, 0, 1) in the parent, rotated to (1, 0, 0), then moved to (11, 0, 0).
  expectNear(apply(worldFromObject(scene, 1), {0, 0, 0}), {11, 0, 0});
  // Grandchild point (0, 0, 1): scaled to (0, 0, 2), + (0, 0, 1) = (0, 0, 3), rotated to
  // (3, 0, 0), + (10, 0, 0).
  expectNear(apply(worldFromObject(scene, 2), {0, 0, 1}), {13, 0, 0});
}

TEST(WorldTransform, SpotOnAParent) {
  Scene scene;
  scene.objects.resize(1);
  scene.objects[0].transform = {rotate({0, 0, 1}, 90), scale({1, 3, 1}), translate({5, 0, 0})};
  SpotLight spot;
  spot.parent = 0;
  spot.position = {1, 0, 0};
  spot.direction = {1, 0, 0};
  const WorldSpot world = worldSpot(scene, spot);
  // (1, 0, 0) rotated to (0, 1, 0), scaled to (0, 3, 0), moved to (5, 3, 0).
  expectNear(world.position, {5, 3, 0});
  expectNear(world.direction, {0, 1, 0});
  spot.parent = kNoIndex;
  expectNear(worldSpot(scene, spot).position, {1, 0, 0});
}

TEST(WorldTransform, LoadedSceneParentChain) {
  // In the test scene the lamp is moved to x = 2 and the crate, its child, is scaled by 0.5 and
  // turned 90 degrees about +Y; the lamp's spot sits 3 above the lamp.
  const Scene scene = test_scenes::loadText(test_scenes::baseScene().dump());
  const int crate = scene.findObject("crate");
  expectNear(apply(worldFromObject(scene, crate), {0, 0, 1}), {2.5, 0, 0});
  const WorldSpot spot = worldSpot(scene, scene.lights.spots[0]);
  expectNear(spot.position, {2, 3, 0});
  expectNear(spot.direction, {0, -1, 0});
}

}  // namespace
}  // namespace truelight::scenes
