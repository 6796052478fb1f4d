#include "truelight/scenes/world_transform.hpp"

#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

namespace truelight::scenes {

glm::dmat4 objectFromSteps(const std::vector<TransformStep>& steps) {
  glm::dmat4 matrix(1.0);
  for (const TransformStep& step : steps) {
    // Each later step acts after the ones before it, so it multiplies on the left.
    glm::dmat4 stepMatrix(1.0);
    switch (step.kind) {
      case TransformStep::Kind::Scale:
        stepMatrix = glm::scale(glm::dmat4(1.0), step.value);
        break;
      case TransformStep::Kind::Rotate:
        stepMatrix = glm::rotate(glm::dmat4(1.0), glm::radians(step.degrees), step.value);
        break;
      case TransformStep::Kind::Translate:
        stepMatrix = glm::translate(glm::dmat4(1.0), step.value);
        break;
    }
    matrix = stepMatrix * matrix;
  }
  return matrix;
}

glm::dmat4 worldFromObject(const Scene& scene, int objectIndex) {
  glm::dmat4 world(1.0);
  // Walk up the parent chain: each ancestor's steps act after its child's.
  std::size_t steps = 0;
  for (int index = objectIndex; index != kNoIndex; index = scene.objects.at(index).parent) {
    if (++steps > scene.objects.size())
      throw std::invalid_argument("worldFromObject: parent cycle");
    world = objectFromSteps(scene.objects.at(index).transform) * world;
  }
  return world;
}

WorldSpot worldSpot(const Scene& scene, const SpotLight& spot) {
  const glm::dmat4 world =
      spot.parent == kNoIndex ? glm::dmat4(1.0) : worldFromObject(scene, spot.parent);
  WorldSpot result;
  result.position = glm::dvec3(world * glm::dvec4(glm::dvec3(spot.position), 1.0));
  result.direction = glm::normalize(glm::dmat3(world) * glm::dvec3(spot.direction));
  return result;
}

}  // namespace truelight::scenes
