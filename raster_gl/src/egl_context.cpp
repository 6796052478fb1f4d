#include "truelight/raster_gl/egl_context.hpp"

#include "truelight/raster_gl/gl_error.hpp"

#include <epoxy/egl.h>

#include <cstring>
#include <map>
#include <mutex>
#include <utility>

namespace truelight::raster_gl {

namespace {

const char* eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}

// "STEP failed (EGL_BAD_MATCH)" with the error eglGetError() reports now.
std::string failure(const std::string& step) {
  return step + " failed (" + eglErrorName(eglGetError()) + ")";
}

bool hasExtension(const char* extensions, const char* name) {
  if (extensions == nullptr) return false;
  size_t length = std::strlen(name);
  for (const char* p = extensions; (p = std::strstr(p, name)) != nullptr; p += length) {
    bool startsWord = p == extensions || p[-1] == ' ';
    bool endsWord = p[length] == ' ' || p[length] == '\0';
    if (startsWord && endsWord) return true;
  }
  return false;
}

// eglTerminate is per display, and eglGetPlatformDisplay returns the same display to every
// caller: terminate only when the last context made on it goes.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayUsers;

void retainDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  ++gDisplayUsers[display];
}

void releaseDisplay(EGLDisplay display) {
  std::lock_guard lock(gDisplayMutex);
  if (--gDisplayUsers[display] == 0) {
    gDisplayUsers.erase(display);
    eglTerminate(display);
  }
}

struct Candidate {
  std::string name;
  EGLDisplay display;
};

std::vector<Candidate> candidateDisplays(std::string& problems) {
  std::vector<Candidate> candidates;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (hasExtension(clientExtensions, "EGL_EXT_platform_device") &&
      hasExtension(clientExtensions, "EGL_EXT_device_enumeration")) {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (eglQueryDevicesEXT(16, devices, &count) != EGL_TRUE) {
      problems += "; " + failure("eglQueryDevicesEXT");
    }
    for (EGLint i = 0; i < count; ++i) {
      const char* deviceExtensions = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
      std::string name = "device " + std::to_string(i);
      if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) name += " (software)";
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      if (display == EGL_NO_DISPLAY) {
        problems += "; " + name + ": " + failure("eglGetPlatformDisplayEXT");
      } else {
        candidates.push_back({name, display});
      }
    }
  } else {
    problems += "; no EGL_EXT_platform_device";
  }
  if (hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
      problems += "; surfaceless: " + failure("eglGetPlatformDisplayEXT");
    } else {
      candidates.push_back({"surfaceless", display});
    }
  } else {
    problems += "; no EGL_MESA_platform_surfaceless";
  }
  return candidates;
}

// The OpenGL version the course's TP2 needs, and all truelight asks for.
constexpr EGLint kMajor = 3;
constexpr EGLint kMinor = 3;

std::string glString(GLenum name) {
  const GLubyte* value = glGetString(name);
  return value != nullptr ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
}

// What the display gives a context that asks for no version (the driver's default): its
// GL_VERSION, for the message when a 3.3 core context cannot be made. Empty if none either.
std::string offeredVersion(EGLDisplay display, EGLConfig config) {
  const EGLint attributes[] = {EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) return "";
  std::string version;
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) == EGL_TRUE) {
    version = glString(GL_VERSION) + " (" + glString(GL_RENDERER) + ")";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display, context);
  return version;
}

// A current 3.3 core context (or a later core version: drivers may give more) on `display`
// (initialized here), or EGL_NO_CONTEXT with the reason in `problem` (the display is then
// terminated again).
EGLContext makeContext(EGLDisplay display, bool debug, std::string& problem) {
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    problem = failure("eglInitialize");
    return EGL_NO_CONTEXT;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  EGLContext context = EGL_NO_CONTEXT;
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    problem = "no EGL_KHR_surfaceless_context";
  } else if (!hasExtension(extensions, "EGL_KHR_create_context")) {
    problem = "no EGL_KHR_create_context (needed to ask for a core profile)";
  } else if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    problem = failure("eglBindAPI(EGL_OPENGL_API)");
  } else {
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                         EGL_NONE};
      EGLint count = 0;
      if (eglChooseConfig(display, configAttributes, &config, 1, &count) != EGL_TRUE ||
          count == 0) {
        problem = failure("eglChooseConfig(EGL_OPENGL_BIT)");
      }
    }
    if (problem.empty()) {
      // EGL_KHR_create_context's attributes, not EGL 1.5's: Mesa's softpipe display is EGL 1.4,
      // which refuses EGL_CONTEXT_OPENGL_DEBUG (EGL_BAD_ATTRIBUTE).
      const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR,
                                          kMajor,
                                          EGL_CONTEXT_MINOR_VERSION_KHR,
                                          kMinor,
                                          EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
                                          EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                          EGL_CONTEXT_FLAGS_KHR,
                                          debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
                                          EGL_NONE};
      context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
      if (context == EGL_NO_CONTEXT) {
        problem = failure("eglCreateContext(OpenGL 3.3 core)");
        const std::string offered = offeredVersion(display, config);
        problem += offered.empty() ? "; no OpenGL context of any version either"
                                   : "; the driver offers OpenGL " + offered;
      } else if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
        problem = failure("eglMakeCurrent(no surface)");
        eglDestroyContext(display, context);
        context = EGL_NO_CONTEXT;
      } else if (epoxy_gl_version() < 10 * kMajor + kMinor) {
        problem = "asked for OpenGL 3.3 core, the driver made OpenGL " + glString(GL_VERSION);
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        context = EGL_NO_CONTEXT;
      }
    }
  }
  if (context == EGL_NO_CONTEXT) eglTerminate(display);
  return context;
}

}  // namespace

struct EglContext::DebugLog {
  std::mutex mutex;
  std::vector<GlDebugMessage> messages;

  static void GLAPIENTRY record(GLenum source, GLenum type, GLuint id, GLenum severity,
                                GLsizei length, const GLchar* message, const void* userParam) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    auto* log = static_cast<DebugLog*>(const_cast<void*>(userParam));
    std::string text =
        length >= 0 ? std::string(message, static_cast<size_t>(length)) : std::string(message);
    std::lock_guard lock(log->mutex);
    log->messages.push_back({source, type, severity, id, std::move(text)});
  }
};

EglContext::EglContext(const EglContextOptions& options) {
  std::string problems;
  for (const Candidate& candidate : candidateDisplays(problems)) {
    std::string problem;
    EGLContext context = makeContext(candidate.display, options.debugOutput, problem);
    if (context == EGL_NO_CONTEXT) {
      problems += "; " + candidate.name + ": " + problem;
      continue;
    }
    display_ = candidate.display;
    context_ = context;
    platform_ = candidate.name;
    retainDisplay(display_);
    break;
  }
  if (context_ == nullptr) {
    throw EnvironmentError("cannot make a headless OpenGL 3.3 core context with EGL" + problems);
  }
  // KHR_debug is core from 4.3 only: where the driver lacks it, nothing is recorded.
  if (options.debugOutput && hasKhrDebug()) {
    debugLog_ = std::make_unique<DebugLog>();
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // messages arrive during the call that caused them
    glDebugMessageCallback(&DebugLog::record, debugLog_.get());
  }
}

EglContext::~EglContext() {
  release();
}

EglContext::EglContext(EglContext&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      context_(std::exchange(other.context_, nullptr)),
      platform_(std::move(other.platform_)),
      debugLog_(std::move(other.debugLog_)) {}

EglContext& EglContext::operator=(EglContext&& other) noexcept {
  if (this != &other) {
    release();
    display_ = std::exchange(other.display_, nullptr);
    context_ = std::exchange(other.context_, nullptr);
    platform_ = std::move(other.platform_);
    debugLog_ = std::move(other.debugLog_);
  }
  return *this;
}

void EglContext::release() noexcept {
  if (context_ == nullptr) return;
  if (eglGetCurrentContext() == context_) {
    if (debugLog_) glDebugMessageCallback(nullptr, nullptr);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
  releaseDisplay(display_);
  context_ = nullptr;
  display_ = nullptr;
}

void EglContext::makeCurrent() const {
  // The bound API is per thread: a thread other than the creator's starts with OpenGL ES.
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw EnvironmentError(failure("eglBindAPI"));
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    throw EnvironmentError(failure("eglMakeCurrent"));
  }
}

std::string EglContext::description() const {
  return glString(GL_RENDERER) + ", " + glString(GL_VERSION);
}

std::vector<GlDebugMessage> EglContext::takeDebugMessages() {
  if (!debugLog_) return {};
  std::lock_guard lock(debugLog_->mutex);
  return std::exchange(debugLog_->messages, {});
}

}  // namespace truelight::raster_gl
