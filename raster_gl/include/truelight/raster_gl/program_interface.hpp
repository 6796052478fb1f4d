// What a linked program reads, as the driver reports it (OpenGL 3.1 queries: glGetActiveUniform,
// glGetActiveUniformsiv, glGetActiveUniformBlockiv): the active uniforms of its default block
// and the uniform blocks a stage references. A declared uniform the shaders never use is not
// active (the driver drops it); a std140 block always is, so a block counts where a stage
// references it (GL_UNIFORM_BLOCK_REFERENCED_BY_*_SHADER). This says what a shader set computes
// with, whatever it declares. grade
// reads it to find the criteria a set cannot meet whatever its images (docs/GRADING.md,
// "Interfaces").
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace truelight::raster_gl {

struct ProgramInterface {
  struct Uniform {
    std::string name;  // "mvp"; an array's first element as the driver names it: "weights[0]"
    std::string type;  // GLSL: "mat4", "sampler2D"; one word ("GL_type_N" for others)
  };
  std::vector<Uniform> uniforms;    // the default block's, in the driver's order
  std::vector<std::string> blocks;  // read by a stage, by block name, whatever the instance
};

ProgramInterface readProgramInterface(GLuint program);

// Every active uniform of a linked program, in the driver's order (glGetActiveUniform): its name
// (an array's first element as the driver names it), its type, and the index of the uniform
// block that holds it (-1: the default block). What readProgramInterface and the renderer's
// uniform binding both read.
struct ActiveUniform {
  std::string name;
  GLenum type = 0;
  GLint block = -1;
};
std::vector<ActiveUniform> activeUniformsOf(GLuint program);

// One line each, "uniform NAME TYPE" then "block NAME": the text grading reads
// (grading/set_interface.hpp), which crosses the render process as an image attribute.
std::string interfaceText(const ProgramInterface& interface);

}  // namespace truelight::raster_gl
