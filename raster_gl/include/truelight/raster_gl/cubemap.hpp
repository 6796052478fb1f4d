// A cube map texture (RGBA32F) from the scene's six faces, in OpenGL's face order. Linear
// filtering and clamping to the edges, so that the seams between faces do not show.
#pragma once

#include <epoxy/gl.h>

#include <string>

#include "truelight/scenes/scene.hpp"

namespace truelight::raster_gl {

class Cubemap {
 public:
  Cubemap(const scenes::Cubemap& cubemap, const std::string& label);
  ~Cubemap();
  Cubemap(Cubemap&& other) noexcept;
  Cubemap& operator=(Cubemap&& other) noexcept;
  Cubemap(const Cubemap&) = delete;
  Cubemap& operator=(const Cubemap&) = delete;

  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

}  // namespace truelight::raster_gl
