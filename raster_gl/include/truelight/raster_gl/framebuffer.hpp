// The render target of a frame: RGBA32F colour (no 8-bit rounding), the auxiliary targets our
// shaders write, and DEPTH24_STENCIL8. With MSAA, the frame is drawn into 4x multisampled
// renderbuffers and resolved into single-sample ones before reading.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <string>
#include <vector>

namespace truelight::raster_gl {

// Colour attachments, in fragment output locations: our phong.fs.glsl writes them all; a foreign
// shader set that writes only location 0 leaves the others at the clear value (0).
enum Attachment : int {
  kColorTarget = 0,     // RGBA: the final colour
  kPositionTarget = 1,  // XYZ: view-space position
  kNormalTarget = 2,    // XYZ: view-space normal, normalized
  kUvTarget = 3,        // UV
  kObjectTarget = 4,    // R: object index + 1 (0, the clear value, is "nothing drawn")
  kLightingTarget = 5,  // RGB: the colour before cel bands
  kAttachmentCount = 6,
};

class Framebuffer {
 public:
  // Checks the size against the implementation's limits first (gl_limits.hpp: GlLimitError,
  // or EnvironmentError for MSAA the driver lacks), then allocates; GlError, with the status by
  // name and in hex, if the driver cannot complete it.
  Framebuffer(int width, int height, bool msaa, const std::string& label);
  ~Framebuffer();
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // Binds the framebuffer to draw into, with draw buffers for the attachments in `written`
  // (GL_NONE for the others, so a shader that does not write one leaves it at its clear value).
  void bindForDrawing(const std::array<bool, kAttachmentCount>& written) const;
  // Resolves the multisampled attachments (no-op without MSAA).
  void resolve() const;
  // One attachment as floats, `channels` (1..4) per pixel, rows from the TOP of the image.
  std::vector<float> read(Attachment attachment, int channels) const;
  // The framebuffer that holds the final (resolved) pixels, for blits to a window.
  GLuint resolvedId() const { return msaa_ ? resolveFbo_ : drawFbo_; }
  GLuint drawId() const { return drawFbo_; }

  int width() const { return width_; }
  int height() const { return height_; }
  bool msaa() const { return msaa_; }

 private:
  void release() noexcept;
  GLuint makeTargets(bool multisampled, std::array<GLuint, kAttachmentCount + 1>& buffers,
                     const std::string& label);

  int width_ = 0;
  int height_ = 0;
  bool msaa_ = false;
  GLuint drawFbo_ = 0;
  GLuint resolveFbo_ = 0;
  std::array<GLuint, kAttachmentCount + 1> drawBuffers_{};  // colour targets, then depth-stencil
  std::array<GLuint, kAttachmentCount + 1> resolveBuffers_{};
};

}  // namespace truelight::raster_gl
