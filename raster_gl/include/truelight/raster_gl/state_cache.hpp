// The GL state a frame changes, behind a cache that skips the calls that would change nothing,
// and counts the changes that reach GL (E18). forget() makes the cache assume nothing is bound,
// so every frame counts what it needs itself, whatever the previous frame left.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <map>
#include <string>

namespace truelight::raster_gl {

struct StateCounters {
  int programs = 0;      // glUseProgram
  int textures = 0;      // glActiveTexture + glBindTexture
  int vertexArrays = 0;  // glBindVertexArray
  int buffers = 0;       // glBindBufferBase (uniform buffers)
  int enables = 0;       // glEnable/glDisable/glEnablei/glDisablei
  int total() const { return programs + textures + vertexArrays + buffers + enables; }
};

// "programs 3, textures 5, vertex arrays 4, buffers 7, enables 6"
std::string describe(const StateCounters& counters);

class GlStateCache {
 public:
  static constexpr int kTextureUnits = 4;
  static constexpr int kUniformBindings = 4;

  void useProgram(GLuint program);
  // `texture` (of `target`: GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP) on texture unit `unit`.
  void bindTexture(int unit, GLenum target, GLuint texture);
  void bindVertexArray(GLuint vao);
  void bindUniformBuffer(GLuint binding, GLuint buffer);
  // glEnable/glDisable of `capability`; blending of draw buffer 0 alone goes through setIndexed.
  void set(GLenum capability, bool enabled);
  void setIndexed(GLenum capability, GLuint index, bool enabled);

  // Assume nothing known: the next call of each kind reaches GL.
  void forget();
  const StateCounters& counters() const { return counters_; }
  void resetCounters() { counters_ = {}; }

 private:
  static constexpr GLuint kUnknown = 0xFFFFFFFFu;
  GLuint program_ = kUnknown;
  GLuint vao_ = kUnknown;
  std::array<GLuint, kTextureUnits> textures_{kUnknown, kUnknown, kUnknown, kUnknown};
  std::array<GLuint, kUniformBindings> buffers_{kUnknown, kUnknown, kUnknown, kUnknown};
  std::map<std::pair<GLenum, GLuint>, bool> enabled_;  // (capability, index or ~0): state
  StateCounters counters_;
};

}  // namespace truelight::raster_gl
