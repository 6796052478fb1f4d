#include "truelight/rt_reference/light_rig.hpp"

#include <numbers>

#include "truelight/scenes/world_transform.hpp"

namespace truelight::rt {

namespace {

glm::vec3 toFloat(const glm::dvec3& v) {
  return glm::vec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

}  // namespace

LightRig makeLightRig(const scenes::Scene& scene, const glm::dmat4& viewFromWorld,
                      const HypothesisSetting& hypothesis) {
  LightRig rig;
  rig.globalAmbient = scene.lights.globalAmbient;
  const glm::dmat3 viewLinear(viewFromWorld);
  if (scene.lights.sun) {
    const scenes::DirectionalLight& sun = *scene.lights.sun;
    rig.sun.ambient = sun.ambient;
    rig.sun.diffuse = sun.diffuse;
    rig.sun.specular = sun.specular;
    rig.sun.direction = toFloat(viewLinear * glm::dvec3(sun.direction));
  }
  for (const scenes::SpotLight& spot : scene.lights.spots) {
    if (rig.spotCount == shading::kMaxSpotLights) break;  // the loader allows no more
    scenes::WorldSpot world = scenes::worldSpot(scene, spot);
    if (hypothesis.kind == Hypothesis::LightsIgnoreParent) {
      world.position = glm::dvec3(spot.position);
      world.direction = glm::normalize(glm::dvec3(spot.direction));
    }
    const glm::dvec3 position = glm::dvec3(viewFromWorld * glm::dvec4(world.position, 1.0));
    glm::dvec3 direction = viewLinear * world.direction;
    if (hypothesis.kind == Hypothesis::SpotDirectionWorld) direction = world.direction;
    double angle = spot.openingAngleDegrees;
    if (hypothesis.kind == Hypothesis::NoSpotCutoff) angle = 90.0;
    if (hypothesis.kind == Hypothesis::OpeningAngleRadians) angle *= std::numbers::pi / 180.0;

    shading::SpotLight& out = rig.spots[rig.spotCount];
    out.ambient = spot.ambient;
    out.diffuse = spot.diffuse;
    out.specular = spot.specular;
    out.position = toFloat(position);
    out.direction = toFloat(direction);
    out.exponent = spot.exponent;
    out.openingAngle = static_cast<float>(angle);
    rig.spotPositionView[rig.spotCount] = position;
    rig.spotDirectionView[rig.spotCount] = glm::normalize(direction);
    ++rig.spotCount;
  }
  return rig;
}

}  // namespace truelight::rt
