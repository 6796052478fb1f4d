#include "truelight/scenes/scene.hpp"

#include <algorithm>

#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

std::string errorMessage(const std::string& location, const std::string& pointer,
                         const std::string& problem) {
  if (pointer.empty()) return location + ": " + problem;
  return location + ": " + pointer + ": " + problem;
}

template <typename T>
int findByName(const std::vector<T>& items, const std::string& name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const T& item) { return item.name == name; });
  return it == items.end() ? kNoIndex : static_cast<int>(it - items.begin());
}

}  // namespace

SceneError::SceneError(std::string location, std::string pointer, std::string problem)
    : std::runtime_error(errorMessage(location, pointer, problem)),
      location_(std::move(location)),
      pointer_(std::move(pointer)),
      problem_(std::move(problem)) {}

int Scene::findCamera(const std::string& cameraName) const {
  return findByName(cameras, cameraName);
}

int Scene::findObject(const std::string& objectName) const {
  return findByName(objects, objectName);
}

}  // namespace truelight::scenes
