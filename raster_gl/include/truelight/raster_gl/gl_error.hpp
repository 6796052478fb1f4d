// GL errors as exceptions: every glGetError() code is a failure (tests and the command alike), and
// a GL object that cannot be made is an error naming the object.
#pragma once

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace truelight::raster_gl {

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GlError "WHAT: GL_INVALID_ENUM[, ...]" if glGetError() reports anything (all pending
// codes are drained and named).
void checkGlErrors(const std::string& what);

// Gives `object` (of KHR_debug's namespace `identifier`: GL_TEXTURE, GL_PROGRAM...) a name that
// debuggers (apitrace, RenderDoc) and driver messages show.
void labelObject(GLenum identifier, GLuint object, const std::string& label);

}  // namespace truelight::raster_gl
