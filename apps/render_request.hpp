// What every renderer is asked to render: a loaded scene, one of its cameras, an image size.
// `truelight render` (render_command.cpp) builds it; each renderer's file (render_gl.cpp,
// render_rt.cpp) adds its own options and turns it into the layers of render_layers.hpp.
#pragma once

#include <string>

#include "truelight/images/layered_image.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::apps {

struct RenderRequest {
  scenes::Scene scene;
  int camera = 0;  // index into scene.cameras
  int width = 1280;
  int height = 720;
};

// The input is wrong (exit code 2): an option value, a size, a shader folder.
class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "1280x720" -> {1280, 720}; throws BadInput naming the value for anything else, a zero size,
// or a side beyond 16384.
std::pair<int, int> parseImageSize(const std::string& text);

}  // namespace truelight::apps
