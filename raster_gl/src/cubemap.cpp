#include "truelight/raster_gl/cubemap.hpp"

#include <utility>

#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"

namespace truelight::raster_gl {

Cubemap::Cubemap(const scenes::Cubemap& cubemap, const std::string& label) {
  const int size = cubemap.faces[0].width;
  for (const scenes::Image& face : cubemap.faces) {
    if (face.width != size || face.height != size || size < 1) {
      throw GlError("cubemap '" + label + "': faces must be square, of one size, with texels");
    }
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &maxSize);
  checkTextureSize("cubemap '" + label + "'", size, size, maxSize, "GL_MAX_CUBE_MAP_TEXTURE_SIZE");
  glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_CUBE_MAP, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (int face = 0; face < 6; ++face) {
    // GL's face order (+X, -X, +Y, -Y, +Z, -Z) is the scene's.
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(face), 0, GL_RGBA32F, size,
                 size, 0, GL_RGBA, GL_FLOAT,
                 cubemap.faces[static_cast<std::size_t>(face)].texels.data());
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  labelObject(GL_TEXTURE, id_, "cubemap " + label);
  checkGlErrors("cubemap '" + label + "'");
}

Cubemap::~Cubemap() {
  if (id_ != 0) glDeleteTextures(1, &id_);
}

Cubemap::Cubemap(Cubemap&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

Cubemap& Cubemap::operator=(Cubemap&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteTextures(1, &id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

}  // namespace truelight::raster_gl
