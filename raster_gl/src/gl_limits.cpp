#include "truelight/raster_gl/gl_limits.hpp"

#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

GlLimits queryGlLimits() {
  GlLimits limits;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.maxRenderbufferSize);
  GLint viewport[2] = {};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  limits.maxViewportWidth = viewport[0];
  limits.maxViewportHeight = viewport[1];
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.maxTextureSize);
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &limits.maxCubeMapTextureSize);
  glGetIntegerv(GL_MAX_SAMPLES, &limits.maxSamples);
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &limits.maxDrawBuffers);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &limits.maxColorAttachments);
  checkGlErrors("querying the GL limits");
  return limits;
}

void checkRenderTargetSize(const GlLimits& limits, int width, int height, int samples) {
  const std::string size = sizeText(width, height);
  if (width < 1 || height < 1) throw GlLimitError("image size " + size + ": must be at least 1x1");
  if (width > limits.maxRenderbufferSize || height > limits.maxRenderbufferSize) {
    throw GlLimitError("image size " + size + " exceeds this GL implementation's " +
                       "GL_MAX_RENDERBUFFER_SIZE " + std::to_string(limits.maxRenderbufferSize));
  }
  if (width > limits.maxViewportWidth || height > limits.maxViewportHeight) {
    throw GlLimitError("image size " + size + " exceeds this GL implementation's " +
                       "GL_MAX_VIEWPORT_DIMS " +
                       sizeText(limits.maxViewportWidth, limits.maxViewportHeight));
  }
  // OpenGL 3.3 guarantees 8 of each; a driver below 6 cannot hold the render layers.
  if (limits.maxDrawBuffers < kAttachmentCount || limits.maxColorAttachments < kAttachmentCount) {
    throw EnvironmentError("the render layers need " + std::to_string(kAttachmentCount) +
                           " colour targets; this GL implementation has GL_MAX_DRAW_BUFFERS " +
                           std::to_string(limits.maxDrawBuffers) + ", GL_MAX_COLOR_ATTACHMENTS " +
                           std::to_string(limits.maxColorAttachments));
  }
  if (samples > 1 && samples > limits.maxSamples) {
    throw EnvironmentError(std::to_string(samples) + "x multisampling asked for; this GL " +
                           "implementation has GL_MAX_SAMPLES " +
                           std::to_string(limits.maxSamples));
  }
}

void checkTextureSize(const std::string& what, int width, int height, GLint limit,
                      const char* limitName) {
  if (width > limit || height > limit) {
    throw GlLimitError(what + ": " + sizeText(width, height) + " texels exceed this GL " +
                       "implementation's " + limitName + " " + std::to_string(limit));
  }
}

}  // namespace truelight::raster_gl
