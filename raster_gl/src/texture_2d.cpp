#include "truelight/raster_gl/texture_2d.hpp"

#include <algorithm>
#include <utility>

#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"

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

// glTexParameteri on the texture, bound for it (OpenGL 3.3 has no direct state access).
void parameter(GLuint texture, GLenum name, GLint value) {
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, name, value);
  glBindTexture(GL_TEXTURE_2D, 0);
}

bool hasTexels(const scenes::Image& image) {
  return image.width >= 1 && image.height >= 1 &&
         image.texels.size() == 4u * static_cast<std::size_t>(image.width) * image.height;
}

// The number of levels of a full mip chain from a width x height level 0 (1 for 1x1).
std::size_t fullChainLength(int width, int height) {
  std::size_t levels = 1;
  for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
  return levels;
}

}  // namespace

Texture2D::Texture2D(const scenes::Image& level0, const std::string& label)
    : width_(level0.width), height_(level0.height), label_(label) {
  if (!hasTexels(level0)) {
    throw GlError("texture '" + label + "': no texels (the scene was loaded without images?)");
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  checkTextureSize("texture '" + label + "'", level0.width, level0.height, maxSize,
                   "GL_MAX_TEXTURE_SIZE");
  glGenTextures(1, &id_);
  upload(id_, 0, level0);
  // Level 0 only until enableMipmap: a texture with missing levels would be incomplete.
  parameter(id_, GL_TEXTURE_MAX_LEVEL, 0);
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
      filter_(other.filter_),
      label_(std::move(other.label_)) {}

Texture2D& Texture2D::operator=(Texture2D&& other) noexcept {
  if (this != &other) {
    release();
    id_ = std::exchange(other.id_, 0);
    width_ = other.width_;
    height_ = other.height_;
    filter_ = other.filter_;
    label_ = std::move(other.label_);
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
  parameter(id_, GL_TEXTURE_MAG_FILTER, mode);
  parameter(id_, GL_TEXTURE_MIN_FILTER, mode);
}

void Texture2D::setWrap(scenes::Wrap wrap) {
  const GLint mode = wrap == scenes::Wrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  parameter(id_, GL_TEXTURE_WRAP_S, mode);
  parameter(id_, GL_TEXTURE_WRAP_T, mode);
}

void Texture2D::enableMipmap(const std::vector<scenes::Image>& levels) {
  // The full chain down to 1x1, each level half the previous (rounded down, at least 1): a 1x1
  // texture's chain is its level 0 alone.
  const std::size_t expected = fullChainLength(width_, height_);
  const std::string what = "texture '" + label_ + "'";
  if (levels.size() != expected) {
    throw GlError(what + ": mipmaps need " + std::to_string(expected) + " levels for " +
                  std::to_string(width_) + "x" + std::to_string(height_) + ", the scene built " +
                  std::to_string(levels.size()));
  }
  int width = width_, height = height_;
  for (std::size_t level = 1; level < levels.size(); ++level) {
    width = std::max(width / 2, 1);
    height = std::max(height / 2, 1);
    const scenes::Image& image = levels[level];
    if (!hasTexels(image) || image.width != width || image.height != height) {
      throw GlError(what + ": mip level " + std::to_string(level) + " is " +
                    std::to_string(image.width) + "x" + std::to_string(image.height) +
                    ", expected " + std::to_string(width) + "x" + std::to_string(height));
    }
    upload(id_, static_cast<GLint>(level), image);
  }
  parameter(id_, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(levels.size() - 1));
  parameter(
      id_, GL_TEXTURE_MIN_FILTER,
      filter_ == scenes::Filter::Nearest ? GL_NEAREST_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
  checkGlErrors(what + ": mipmaps");
}

void Texture2D::setLodBias(float bias) {
  glBindTexture(GL_TEXTURE_2D, id_);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace truelight::raster_gl
