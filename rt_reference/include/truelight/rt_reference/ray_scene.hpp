// The scene as the reference sees it: every visible mesh object flattened into world space in
// double precision (through scenes::worldFromObject), with normals through the inverse
// transpose of the model matrix, and an Embree scene built from the same positions.
#pragma once

#include <vector>

#include <embree3/rtcore.h>
#include <glm/glm.hpp>

#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::rt {

// One Embree geometry: an object's triangles in world space. Its index in RayScene::surfaces()
// is its Embree geometry id.
struct Surface {
  int object = scenes::kNoIndex;  // index into Scene::objects
  int mesh = scenes::kNoIndex;    // index into Scene::meshes
  glm::dmat4 worldFromObject{1.0};
  glm::dmat3 normalFromObject{1.0};   // inverse transpose of the model matrix's linear part
  std::vector<glm::dvec3> positions;  // world space, one per mesh vertex
  bool glass = false;
  bool outlined = false;
};

class RayScene {
 public:
  RayScene(const EmbreeDevice& device, const scenes::Scene& scene,
           RTCBuildQuality quality = RTC_BUILD_QUALITY_HIGH);

  RTCScene handle() const { return embree_.handle(); }
  const std::vector<Surface>& surfaces() const { return surfaces_; }
  const scenes::Scene& scene() const { return *scene_; }
  std::size_t triangleCount() const { return triangleCount_; }

 private:
  const scenes::Scene* scene_;
  EmbreeScene embree_;
  std::vector<Surface> surfaces_;
  std::size_t triangleCount_ = 0;
};

}  // namespace truelight::rt
