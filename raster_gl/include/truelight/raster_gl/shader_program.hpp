// A linked program made of NAME.vs.glsl and NAME.fs.glsl from a shader folder. The sources go
// through shared_shading's loader (include dirs: the folder, then shadingGlslDir()), so
// #include works and the driver's log is reported as FILE:LINE.
#pragma once

#include <epoxy/gl.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "truelight/raster_gl/fragment_outputs.hpp"

namespace truelight::raster_gl {

// A shader that is missing, does not compile or does not link: the message says which file and,
// for driver errors, carries the driver's log mapped to FILE:LINE.
class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ShaderProgram {
 public:
  // Loads folder/NAME.vs.glsl and folder/NAME.fs.glsl; throws ShaderError.
  ShaderProgram(const std::filesystem::path& folder, const std::string& name);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept;
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  const std::string& name() const { return name_; }
  // glGetUniformLocation; -1 for a uniform the program does not have (or the driver dropped).
  GLint uniformLocation(const char* uniform) const { return glGetUniformLocation(id_, uniform); }
  // The outputs the fragment stage declares (its flattened source), for glGetFragDataLocation.
  const std::vector<FragmentOutput>& fragmentOutputs() const { return fragmentOutputs_; }

 private:
  GLuint id_ = 0;
  std::string name_;
  std::vector<FragmentOutput> fragmentOutputs_;
};

}  // namespace truelight::raster_gl
