// A 2D texture holding one of the scene's images as RGBA32F (the texels as loaded, no 8-bit
// rounding). As in the course, the constructor only uploads level 0: filtering, wrapping and
// mipmaps are set by the scene set-up (E3), which calls setFiltering, setWrap and enableMipmap.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "truelight/scenes/scene.hpp"

namespace truelight::raster_gl {

class Texture2D {
 public:
  // Uploads `level0` with glTexImage2D (GlLimitError beyond GL_MAX_TEXTURE_SIZE, before any
  // upload); rows go up in memory order, so the image's row 0 (its
  // top) is at t = 0, where the scene's texture coordinates put v = 0.
  Texture2D(const scenes::Image& level0, const std::string& label);
  ~Texture2D();
  Texture2D(Texture2D&& other) noexcept;
  Texture2D& operator=(Texture2D&& other) noexcept;
  Texture2D(const Texture2D&) = delete;
  Texture2D& operator=(const Texture2D&) = delete;

  // Magnification and minification (without mipmaps; enableMipmap then picks the mip mode).
  void setFiltering(scenes::Filter filter);
  void setWrap(scenes::Wrap wrap);
  // Uploads levels[1..] (the chain the scenes module built on the CPU, so that both renderers
  // sample identical texels) and switches minification to *_MIPMAP_LINEAR of the current filter.
  // `levels` must be the full chain down to 1x1 (one level for a 1x1 texture); GlError naming
  // the texture otherwise.
  void enableMipmap(const std::vector<scenes::Image>& levels);
  void setLodBias(float bias);

  GLuint id() const { return id_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release() noexcept;

  GLuint id_ = 0;
  int width_ = 0;
  int height_ = 0;
  scenes::Filter filter_ = scenes::Filter::Linear;
  std::string label_;  // for messages
};

}  // namespace truelight::raster_gl
