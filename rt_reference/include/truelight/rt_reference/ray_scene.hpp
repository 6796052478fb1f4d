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

// Which objects a RayScene holds. The frame's passes trace each set on its own Embree scene:
// the opaque objects (outlined ones included), the outline shells, the glass.
enum class SurfaceSet {
  All,            // every visible mesh object, as it is drawn
  Opaque,         // every visible mesh object that is not glass
  Glass,          // the visible glass objects
  OutlineShells,  // each visible outlined object's shell (see kOutlineOffset)
};

// The outline's shell: the outlined object's mesh with every vertex pushed this far along its
// normal in OBJECT space (position + 0.05 * normal, before the model matrix), as the course's
// edge vertex shader does; the shell is then placed by the object's model matrix like the object.
inline constexpr double kOutlineOffset = 0.05;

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
  bool shell = false;  // an outline shell (positions pushed along the normals)
};

class RayScene {
 public:
  // The Embree scene accepts context filter functions (RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION),
  // which packet_tracer.hpp uses to collect several hits along one ray.
  RayScene(const EmbreeDevice& device, const scenes::Scene& scene,
           RTCBuildQuality quality = RTC_BUILD_QUALITY_HIGH, SurfaceSet set = SurfaceSet::All);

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
