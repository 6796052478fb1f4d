#include "truelight/raster_gl/state_cache.hpp"

namespace truelight::raster_gl {

std::string describe(const StateCounters& c) {
  return "programs " + std::to_string(c.programs) + ", textures " + std::to_string(c.textures) +
         ", vertex arrays " + std::to_string(c.vertexArrays) + ", buffers " +
         std::to_string(c.buffers) + ", enables " + std::to_string(c.enables);
}

void GlStateCache::useProgram(GLuint program) {
  if (program_ == program) return;
  glUseProgram(program);
  program_ = program;
  ++counters_.programs;
}

void GlStateCache::bindTexture(int unit, GLenum target, GLuint texture) {
  GLuint& bound = textures_.at(static_cast<std::size_t>(unit));
  if (bound == texture) return;
  // A unit serves one target in a frame (2D on the diffuse unit, the cube on the sky's).
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(target, texture);
  bound = texture;
  ++counters_.textures;
}

void GlStateCache::bindVertexArray(GLuint vao) {
  if (vao_ == vao) return;
  glBindVertexArray(vao);
  vao_ = vao;
  ++counters_.vertexArrays;
}

void GlStateCache::bindUniformBuffer(GLuint binding, GLuint buffer) {
  GLuint& bound = buffers_.at(binding);
  if (bound == buffer) return;
  glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer);
  bound = buffer;
  ++counters_.buffers;
}

void GlStateCache::set(GLenum capability, bool enabled) {
  const auto key = std::make_pair(capability, ~GLuint{0});
  const auto known = enabled_.find(key);
  if (known != enabled_.end() && known->second == enabled) return;
  if (enabled) {
    glEnable(capability);
  } else {
    glDisable(capability);
  }
  enabled_[key] = enabled;
  ++counters_.enables;
}

void GlStateCache::setIndexed(GLenum capability, GLuint index, bool enabled) {
  const auto key = std::make_pair(capability, index);
  const auto known = enabled_.find(key);
  if (known != enabled_.end() && known->second == enabled) return;
  if (enabled) {
    glEnablei(capability, index);
  } else {
    glDisablei(capability, index);
  }
  enabled_[key] = enabled;
  ++counters_.enables;
}

void GlStateCache::forget() {
  program_ = kUnknown;
  vao_ = kUnknown;
  textures_.fill(kUnknown);
  buffers_.fill(kUnknown);
  enabled_.clear();
}

}  // namespace truelight::raster_gl
