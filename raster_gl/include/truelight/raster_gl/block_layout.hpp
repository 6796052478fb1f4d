// Filling a linked program's uniform blocks at the offsets the program itself reports
// (glGetActiveUniformsiv: GL_UNIFORM_OFFSET, GL_UNIFORM_TYPE; GL_UNIFORM_BLOCK_DATA_SIZE), so
// that any TP2-compatible shader set works, not only one that matches our std140 structs byte for
// byte: a spot array of any size is fine as long as the scene's spots fit. The slots past the
// scene's spots are zero (colours black, opening angle 0: off), as the course's program leaves
// them, so a shader that loops over the whole array sees no light from them.
//
// Checked when the layout is read: every member of the course's structs must be there with its
// type (vec3 or float); otherwise BlockLayoutError names the member. A whole block the driver
// dropped (the shader never reads it) is a note, not an error: nothing is uploaded for it.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "truelight/shading/uniforms.hpp"

namespace truelight::raster_gl {

class BlockLayoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The shaders' spot array is smaller than the spots a scene needs: that scene cannot be judged
// with these shaders, other scenes can (docs/GRADING.md, "Interfaces").
class SpotSlotsError : public BlockLayoutError {
 public:
  SpotSlotsError(int slots, int needed);
  int slots() const { return slots_; }
  int needed() const { return needed_; }

 private:
  int slots_, needed_;
};

enum class SpotAngleUnits { Degrees, Radians };

class BlockLayout {
 public:
  // Reads block `blockName` ("MaterialBlock" or "LightingBlock") of `program` and sets its
  // binding point to `binding`. `programName` is used in messages.
  BlockLayout(GLuint program, const std::string& programName, const std::string& blockName,
              GLuint binding);

  bool present() const { return present_; }  // false: dropped by the driver (see notes())
  std::size_t dataSize() const { return dataSize_; }
  int spotSlots() const { return spotSlots_; }
  const std::vector<std::string>& notes() const { return notes_; }

  // The block's bytes for a material (MaterialBlock).
  std::vector<std::byte> pack(const shading::Material& material) const;
  // The block's bytes for the lights (LightingBlock): the sun and spots[0 .. spotCount-1], the
  // opening angle in `units`, every other slot zero. Throws SpotSlotsError if the block has
  // fewer slots than spots.
  std::vector<std::byte> pack(const shading::LightingBlock& lights, int spotCount,
                              SpotAngleUnits units) const;

 private:
  struct Member {
    std::string name;  // as the program reports it, e.g. "spotLights[3].exponent"
    GLenum type = 0;
    GLint offset = -1;
  };
  // The member called `name` (after the block's instance prefix), checked to be of `type`.
  const Member& member(const std::string& name, GLenum type) const;
  void write(std::vector<std::byte>& bytes, const std::string& name, const float* values,
             int count) const;

  std::string where_;  // "program 'phong', block LightingBlock"
  bool present_ = false;
  std::size_t dataSize_ = 0;
  int spotSlots_ = 0;
  std::vector<Member> members_;
  std::vector<std::string> notes_;
};

// "vec3", "float", "int", "mat4"... for a GL type enum (messages).
std::string glslTypeName(GLenum type);

}  // namespace truelight::raster_gl
