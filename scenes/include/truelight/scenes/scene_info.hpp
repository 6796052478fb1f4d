// A readable multi-line summary of a loaded scene: objects, textures, lights in world space and
// cameras, for `--info` style output and for checking a scene by eye.
#pragma once

#include <string>

#include "truelight/scenes/scene.hpp"

namespace truelight::scenes {

std::string describeScene(const Scene& scene);

}  // namespace truelight::scenes
