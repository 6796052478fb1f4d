// The limits of the current GL implementation that truelight's input can exceed: the image size
// (`--size`), the scene's texture and cubemap sizes, the samples of `--msaa`. Each is checked
// before the object is allocated, so an input over a limit is refused with the limit's name and
// value instead of failing inside the driver.
#pragma once

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace truelight::raster_gl {

// An input beyond what this GL implementation allows (exit code 2: the input, not the machine,
// must change). The message names the size, the limit and its value.
class GlLimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GlLimits {
  GLint maxRenderbufferSize = 0;  // GL_MAX_RENDERBUFFER_SIZE
  GLint maxViewportWidth = 0;     // GL_MAX_VIEWPORT_DIMS
  GLint maxViewportHeight = 0;
  GLint maxTextureSize = 0;         // GL_MAX_TEXTURE_SIZE
  GLint maxCubeMapTextureSize = 0;  // GL_MAX_CUBE_MAP_TEXTURE_SIZE
  GLint maxSamples = 0;             // GL_MAX_SAMPLES
  GLint maxDrawBuffers = 0;         // GL_MAX_DRAW_BUFFERS
  GLint maxColorAttachments = 0;    // GL_MAX_COLOR_ATTACHMENTS
};

// The current context's limits.
GlLimits queryGlLimits();

// Throws GlLimitError when a width x height render target exceeds GL_MAX_RENDERBUFFER_SIZE or
// GL_MAX_VIEWPORT_DIMS, or the six colour targets exceed the draw buffers or colour attachments;
// EnvironmentError when `samples` > 1 exceeds GL_MAX_SAMPLES (the driver cannot multisample).
void checkRenderTargetSize(const GlLimits& limits, int width, int height, int samples);

// Throws GlLimitError naming `what` when a width x height texture exceeds `limit` (named
// `limitName`: GL_MAX_TEXTURE_SIZE or GL_MAX_CUBE_MAP_TEXTURE_SIZE).
void checkTextureSize(const std::string& what, int width, int height, GLint limit,
                      const char* limitName);

}  // namespace truelight::raster_gl
