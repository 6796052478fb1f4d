#include "truelight/raster_gl/shader_program.hpp"

#include <array>
#include <utility>
#include <vector>

#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/shading/glsl_source.hpp"

namespace truelight::raster_gl {

namespace {

shading::GlslSource loadStage(const std::filesystem::path& file,
                              const std::filesystem::path& folder) {
  if (!std::filesystem::is_regular_file(file)) {
    throw ShaderError(file.string() + ": no such shader file");
  }
  const std::array<std::filesystem::path, 2> includeDirs{folder, shading::shadingGlslDir()};
  try {
    return shading::loadGlslFile(file, includeDirs);
  } catch (const shading::GlslSourceError& e) {
    throw ShaderError(e.what());
  }
}

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.c_str();
}

GLuint compile(GLenum stage, const std::filesystem::path& file, const shading::GlslSource& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = source.mapDriverLog(shaderLog(shader));
    glDeleteShader(shader);
    throw ShaderError(file.string() + ": does not compile:\n" + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& folder, const std::string& name)
    : name_(name) {
  const std::filesystem::path vsFile = folder / (name + ".vs.glsl");
  const std::filesystem::path fsFile = folder / (name + ".fs.glsl");
  const shading::GlslSource vsSource = loadStage(vsFile, folder);
  const shading::GlslSource fsSource = loadStage(fsFile, folder);
  const GLuint vs = compile(GL_VERTEX_SHADER, vsFile, vsSource);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fsFile, fsSource);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDetachShader(id_, vs);
  glDetachShader(id_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    // A link log names no source string; map it with the fragment stage's files, which hold
    // the blocks and most of the interface.
    const std::string log = fsSource.mapDriverLog(programLog(id_));
    glDeleteProgram(id_);
    id_ = 0;
    throw ShaderError(vsFile.string() + " + " + fsFile.string() + ": do not link:\n" + log);
  }
  fragmentOutputs_ = declaredFragmentOutputs(fsSource.text);
  labelObject(GL_PROGRAM, id_, "program " + name);
  checkGlErrors("shader program '" + name + "'");
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)),
      name_(std::move(other.name_)),
      fragmentOutputs_(std::move(other.fragmentOutputs_)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
    name_ = std::move(other.name_);
    fragmentOutputs_ = std::move(other.fragmentOutputs_);
  }
  return *this;
}

}  // namespace truelight::raster_gl
