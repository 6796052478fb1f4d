#include "truelight/raster_gl/gl_error.hpp"

#include <algorithm>
#include <cstdio>

namespace truelight::raster_gl {

void checkGlErrors(const std::string& what) {
  std::string codes;
  // A lost context reports its error forever: stop after a few.
  for (int i = 0; i < 8; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    codes += (codes.empty() ? "" : ", ") + glErrorText(error);
  }
  if (!codes.empty()) throw GlError(what + ": " + codes);
}

const char* glErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default:
      return "unknown GL error";
  }
}

std::string glErrorText(GLenum error) {
  return std::string(glErrorName(error)) + " (" + hexCode(error) + ")";
}

std::string hexCode(GLenum code) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(code));
  return text;
}

bool hasKhrDebug() {
  return epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug");
}

std::string framebufferStatusText(GLenum status) {
  const char* name = "unknown framebuffer status";
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
      name = "GL_FRAMEBUFFER_COMPLETE";
      break;
    case GL_FRAMEBUFFER_UNDEFINED:
      name = "GL_FRAMEBUFFER_UNDEFINED";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
      name = "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      name = "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
      name = "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
      name = "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
      break;
    case GL_FRAMEBUFFER_UNSUPPORTED:
      name = "GL_FRAMEBUFFER_UNSUPPORTED";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
      name = "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
      break;
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
      name = "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
      break;
    case 0:
      name = "an error, no status";  // glCheckFramebufferStatus itself failed
      break;
    default:
      break;
  }
  return std::string(name) + " (" + hexCode(status) + ")";
}

void labelObject(GLenum identifier, GLuint object, const std::string& label) {
  if (!hasKhrDebug()) return;
  // Labels longer than the limit would be an error.
  GLint maxLength = 0;
  glGetIntegerv(GL_MAX_LABEL_LENGTH, &maxLength);
  const std::string text = label.substr(0, static_cast<std::size_t>(std::max(maxLength - 1, 0)));
  glObjectLabel(identifier, object, static_cast<GLsizei>(text.size()), text.c_str());
}

}  // namespace truelight::raster_gl
