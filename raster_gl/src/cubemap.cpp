#include "truelight/raster_gl/cubemap.hpp"

#include <utility>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

Cubemap::Cubemap(const scenes::Cubemap& cubemap, const std::string& label) {
  const int size = cubemap.faces[0].width;
  for (const scenes::Image& face : cubemap.faces) {
    if (face.width != size || face.height != size || size < 1) {
      throw GlError("cubemap '" + label + "': faces must be square, of one size, with texels");
    }
  }
  glCreateTextures(GL_TEXTURE_CUBE_MAP, 1, &id_);
  glTextureStorage2D(id_, 1, GL_RGBA32F, size, size);
  for (int face = 0; face < 6; ++face) {
    // For a cube map, DSA's zoffset is the face, in GL's order (+X, -X, +Y, -Y, +Z, -Z).
    glTextureSubImage3D(id_, 0, 0, 0, face, size, size, 1, GL_RGBA, GL_FLOAT,
                        cubemap.faces[static_cast<std::size_t>(face)].texels.data());
  }
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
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
