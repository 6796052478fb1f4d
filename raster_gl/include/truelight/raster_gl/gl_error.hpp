// GL errors as exceptions: every glGetError() code is a failure (tests and the command alike), and
// a GL object that cannot be made is an error naming the object. GL codes are always printed by
// name and in hex ("GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT (0x8CD6)").
#pragma once

#include <epoxy/gl.h>

#include <stdexcept>
#include <string>

namespace truelight::raster_gl {

class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws GlError "WHAT: GL_INVALID_ENUM (0x0500)[, ...]" if glGetError() reports anything (all
// pending codes are drained and named).
void checkGlErrors(const std::string& what);

// "GL_INVALID_ENUM"... for a glGetError() code.
const char* glErrorName(GLenum error);
// "GL_INVALID_ENUM (0x0500)".
std::string glErrorText(GLenum error);
// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT (0x8CD6)" for a glCheckFramebufferStatus() code.
std::string framebufferStatusText(GLenum status);
// "0x8CD6": a GL enum as the specification and the headers write it.
std::string hexCode(GLenum code);

// Whether the current context has KHR_debug (object labels, debug output): core from 4.3 only, an
// extension before; everything it serves is optional.
bool hasKhrDebug();

// Gives `object` (of KHR_debug's namespace `identifier`: GL_TEXTURE, GL_PROGRAM...) a name that
// debuggers (apitrace, RenderDoc) and driver messages show; nothing without KHR_debug.
void labelObject(GLenum identifier, GLuint object, const std::string& label);

}  // namespace truelight::raster_gl
