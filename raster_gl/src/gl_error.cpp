#include "truelight/raster_gl/gl_error.hpp"

#include "truelight/raster_gl/egl_context.hpp"

namespace truelight::raster_gl {

void checkGlErrors(const std::string& what) {
  std::string codes;
  // A lost context reports its error forever: stop after a few.
  for (int i = 0; i < 8; ++i) {
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    codes += (codes.empty() ? "" : ", ") + std::string(glErrorName(error));
  }
  if (!codes.empty()) throw GlError(what + ": " + codes);
}

void labelObject(GLenum identifier, GLuint object, const std::string& label) {
  // KHR_debug is core in 4.3; labels longer than the limit would be an error.
  GLint maxLength = 0;
  glGetIntegerv(GL_MAX_LABEL_LENGTH, &maxLength);
  const std::string text = label.substr(0, static_cast<std::size_t>(std::max(maxLength - 1, 0)));
  glObjectLabel(identifier, object, static_cast<GLsizei>(text.size()), text.c_str());
}

}  // namespace truelight::raster_gl
