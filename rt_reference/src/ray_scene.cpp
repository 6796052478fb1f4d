#include "truelight/rt_reference/ray_scene.hpp"

#include <string>

#include "truelight/scenes/world_transform.hpp"

namespace truelight::rt {

namespace {

bool belongs(const scenes::Object& object, SurfaceSet set) {
  switch (set) {
    case SurfaceSet::All:
      return true;
    case SurfaceSet::Opaque:
      return !object.glass;
    case SurfaceSet::Glass:
      return object.glass;
    case SurfaceSet::OutlineShells:
      return object.outlined;
  }
  return false;
}

Surface flatten(const scenes::Scene& scene, int objectIndex, bool shell) {
  const scenes::Object& object = scene.objects[objectIndex];
  const scenes::Mesh& mesh = scene.meshes[object.mesh];
  Surface surface;
  surface.object = objectIndex;
  surface.mesh = object.mesh;
  surface.glass = object.glass;
  surface.outlined = object.outlined;
  surface.shell = shell;
  surface.worldFromObject = scenes::worldFromObject(scene, objectIndex);
  surface.normalFromObject = glm::transpose(glm::inverse(glm::dmat3(surface.worldFromObject)));
  surface.positions.reserve(mesh.vertices.size());
  for (const scenes::Vertex& v : mesh.vertices) {
    glm::dvec3 p(v.position);
    if (shell) p += kOutlineOffset * glm::dvec3(v.normal);
    surface.positions.push_back(glm::dvec3(surface.worldFromObject * glm::dvec4(p, 1.0)));
  }
  return surface;
}

void attach(const EmbreeDevice& device, RTCScene embreeScene, const Surface& surface,
            const scenes::Mesh& mesh, unsigned expectedId) {
  RTCGeometry geometry = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               surface.positions.size()));
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), mesh.triangleCount()));
  device.check("rtcSetNewGeometryBuffer");
  for (std::size_t i = 0; i < surface.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(surface.positions[i][k]);
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) indices[i] = mesh.indices[i];
  rtcCommitGeometry(geometry);
  const unsigned id = rtcAttachGeometry(embreeScene, geometry);
  rtcReleaseGeometry(geometry);
  device.check("rtcAttachGeometry");
  if (id != expectedId) {
    throw EmbreeError("Embree gave geometry id " + std::to_string(id) + ", expected " +
                      std::to_string(expectedId));
  }
}

}  // namespace

RayScene::RayScene(const EmbreeDevice& device, const scenes::Scene& scene, RTCBuildQuality quality,
                   SurfaceSet set)
    : scene_(&scene), embree_(device) {
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const scenes::Object& object = scene.objects[i];
    if (object.mesh == scenes::kNoIndex || !object.visible) continue;
    if (scene.meshes[object.mesh].triangleCount() == 0 || !belongs(object, set)) continue;
    surfaces_.push_back(flatten(scene, i, set == SurfaceSet::OutlineShells));
    attach(device, embree_.handle(), surfaces_.back(), scene.meshes[object.mesh],
           static_cast<unsigned>(surfaces_.size() - 1));
    triangleCount_ += scene.meshes[object.mesh].triangleCount();
  }
  rtcSetSceneBuildQuality(embree_.handle(), quality);
  rtcSetSceneFlags(embree_.handle(),
                   RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  rtcCommitScene(embree_.handle());
  device.check("rtcCommitScene");
}

}  // namespace truelight::rt
