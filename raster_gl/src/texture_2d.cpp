#include "truelight/raster_gl/texture_2d.hpp"

#include <utility>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

void upload(GLuint texture, GLint level, const scenes::Image& image) {
  // glTexImage2D on the bound texture, as the course's Texture2D does; the unit and binding are
  // restored to none so that the state cache's view stays true.
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA32F, image.width, image.height, 0, GL_RGBA, GL_FLOAT,
               image.texels.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace

Texture2D::Texture2D(const scenes::Image& level0, const std::string& label)
    : width_(level0.width), height_(level0.height) {
  if (level0.width < 1 || level0.height < 1 ||
      level0.texels.size() != 4u * static_cast<std::size_t>(level0.width) * level0.height) {
    throw GlError("texture '" + label + "': no texels (the scene was loaded without images?)");
  }
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  upload(id_, 0, level0);
  // Level 0 only until enableMipmap: a texture with missing levels would be incomplete.
  glTextureParameteri(id_, GL_TEXTURE_MAX_LEVEL, 0);
  setFiltering(scenes::Filter::Linear);
  labelObject(GL_TEXTURE, id_, "texture " + label);
  checkGlErrors("texture '" + label + "'");
}

Texture2D::~Texture2D() {
  release();
}

Texture2D::Texture2D(Texture2D&& other) noexcept
    : id_(std::exchange(other.id_, 0)),
      width_(other.width_),
      height_(other.height_),
      filter_(other.filter_) {}

Texture2D& Texture2D::operator=(Texture2D&& other) noexcept {
  if (this != &other) {
    release();
    id_ = std::exchange(other.id_, 0);
    width_ = other.width_;
    height_ = other.height_;
    filter_ = other.filter_;
  }
  return *this;
}

void Texture2D::release() noexcept {
  if (id_ != 0) glDeleteTextures(1, &id_);
  id_ = 0;
}

void Texture2D::setFiltering(scenes::Filter filter) {
  filter_ = filter;
  const GLint mode = filter == scenes::Filter::Nearest ? GL_NEAREST : GL_LINEAR;
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, mode);
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, mode);
}

void Texture2D::setWrap(scenes::Wrap wrap) {
  const GLint mode = wrap == scenes::Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, mode);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, mode);
}

void Texture2D::enableMipmap(const std::vector<scenes::Image>& levels) {
  if (levels.size() < 2) throw GlError("enableMipmap: the scene built no mip chain");
  for (std::size_t level = 1; level < levels.size(); ++level) {
    upload(id_, static_cast<GLint>(level), levels[level]);
  }
  glTextureParameteri(id_, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size() - 1));
  glTextureParameteri(
      id_, GL_TEXTURE_MIN_FILTER,
      filter_ == scenes::Filter::Nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
  checkGlErrors("enableMipmap");
}

void Texture2D::setLodBias(float bias) {
  glTextureParameterf(id_, GL_TEXTURE_LOD_BIAS, bias);
}

}  // namespace truelight::raster_gl
