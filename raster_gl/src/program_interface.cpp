#include "truelight/raster_gl/program_interface.hpp"

#include <algorithm>
#include <utility>

#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

std::vector<ActiveUniform> activeUniformsOf(GLuint program) {
  std::vector<ActiveUniform> out;
  GLint count = 0, maxLength = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string name(static_cast<std::size_t>(std::max(maxLength, 1)), '\0');
  for (GLint i = 0; i < count; ++i) {
    const auto index = static_cast<GLuint>(i);
    ActiveUniform u;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &u.block);
    GLsizei length = 0;
    GLint size = 0;
    glGetActiveUniform(program, index, maxLength, &length, &size, &u.type, name.data());
    u.name.assign(name.data(), static_cast<std::size_t>(std::max(length, 0)));
    out.push_back(std::move(u));
  }
  return out;
}

ProgramInterface readProgramInterface(GLuint program) {
  ProgramInterface out;
  for (const ActiveUniform& u : activeUniformsOf(program)) {
    if (u.block != -1) continue;  // a block's member: the block is listed instead
    // One word: a type glslTypeName does not know reads "GL type N".
    std::string typeName = glslTypeName(u.type);
    std::replace(typeName.begin(), typeName.end(), ' ', '_');
    out.uniforms.push_back({u.name, typeName});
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
