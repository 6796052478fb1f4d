// A headless OpenGL 3.3 core context (the course's TP2 version; a driver may give a later core
// version) made through EGL, current on the creating thread, with GL
// entry points loaded through libepoxy. No window and no surface: render into framebuffers.
//
// Displays are tried in order: each EGL device (EGL_EXT_platform_device: GPUs, and Mesa's
// software device), then Mesa's surfaceless platform (EGL_MESA_platform_surfaceless). The first
// that initializes, creates a 3.3 core context and makes it current without a surface
// (EGL_KHR_surfaceless_context) wins. Failing all, the constructor throws EnvironmentError naming
// every step that failed with its EGL error code and, where the version was refused, the version
// the driver offers instead.
#pragma once

#include <epoxy/gl.h>

#include <memory>
#include <string>
#include <vector>

#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/gl_error.hpp"  // glErrorName, for the users of the context

namespace truelight::raster_gl {

struct GlDebugMessage {
  GLenum source;
  GLenum type;  // GL_DEBUG_TYPE_ERROR for GL errors
  GLenum severity;
  GLuint id;
  std::string text;
};

struct EglContextOptions {
#ifdef NDEBUG
  bool debugOutput = false;
#else
  bool debugOutput = true;  // debug builds record KHR_debug messages
#endif
};

class EglContext {
 public:
  explicit EglContext(const EglContextOptions& options = {});
  ~EglContext();
  EglContext(EglContext&& other) noexcept;
  EglContext& operator=(EglContext&& other) noexcept;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on the calling thread (the constructor already did on its own).
  void makeCurrent() const;

  // "device N (NAME)" or "surfaceless": the display that was used.
  const std::string& platform() const { return platform_; }
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) ..."
  // or "softpipe, 3.3 (Core Profile) Mesa 22.3.6".
  std::string description() const;

  bool debugOutputEnabled() const { return debugLog_ != nullptr; }
  // The KHR_debug messages recorded since the last call (notifications are not recorded).
  std::vector<GlDebugMessage> takeDebugMessages();

 private:
  struct DebugLog;

  void release() noexcept;

  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
  std::unique_ptr<DebugLog> debugLog_;
};

}  // namespace truelight::raster_gl
