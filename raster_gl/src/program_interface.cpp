#include "truelight/raster_gl/program_interface.hpp"

#include <algorithm>

#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

ProgramInterface readProgramInterface(GLuint program) {
  ProgramInterface out;
  GLint count = 0, maxLength = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string name(static_cast<std::size_t>(std::max(maxLength, 1)), '\0');
  for (GLint i = 0; i < count; ++i) {
    const auto index = static_cast<GLuint>(i);
    GLint block = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
    if (block != -1) continue;  // a block's member: the block is listed instead
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(program, index, maxLength, &length, &size, &type, name.data());
    // One word: a type glslTypeName does not know reads "GL type N".
    std::string typeName = glslTypeName(type);
    std::replace(typeName.begin(), typeName.end(), ' ', '_');
    out.uniforms.push_back(
        {std::string(name.data(), static_cast<std::size_t>(std::max(length, 0))), typeName});
  }
  GLint blocks = 0, maxBlockLength = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &blocks);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCK_MAX_NAME_LENGTH, &maxBlockLength);
  std::string blockName(static_cast<std::size_t>(std::max(maxBlockLength, 1)), '\0');
  for (GLint i = 0; i < blocks; ++i) {
    GLsizei length = 0;
    glGetActiveUniformBlockName(program, static_cast<GLuint>(i), maxBlockLength, &length,
                                blockName.data());
    // A std140 block is active whether or not it is read (every member of a shared or std140
    // block is); whether a stage references it is what says the shaders read it.
    GLint byVertex = 0, byFragment = 0;
    glGetActiveUniformBlockiv(program, static_cast<GLuint>(i),
                              GL_UNIFORM_BLOCK_REFERENCED_BY_VERTEX_SHADER, &byVertex);
    glGetActiveUniformBlockiv(program, static_cast<GLuint>(i),
                              GL_UNIFORM_BLOCK_REFERENCED_BY_FRAGMENT_SHADER, &byFragment);
    if (byVertex == 0 && byFragment == 0) continue;
    out.blocks.emplace_back(blockName.data(), static_cast<std::size_t>(std::max(length, 0)));
  }
  checkGlErrors("the interface of program " + std::to_string(program));
  return out;
}

std::string interfaceText(const ProgramInterface& interface) {
  std::string text;
  for (const ProgramInterface::Uniform& u : interface.uniforms) {
    text += "uniform " + u.name + " " + u.type + "\n";
  }
  for (const std::string& block : interface.blocks) text += "block " + block + "\n";
  return text;
}

}  // namespace truelight::raster_gl
