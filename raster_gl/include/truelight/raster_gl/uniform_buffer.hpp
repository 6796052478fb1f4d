// A uniform buffer object as the course's UniformBuffer: allocate, bind to a binding index,
// update its bytes.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <string>

namespace truelight::raster_gl {

class UniformBuffer {
 public:
  // `size` bytes, GL_DYNAMIC_DRAW, zero-filled.
  UniformBuffer(std::size_t size, const std::string& label);
  ~UniformBuffer();
  UniformBuffer(UniformBuffer&& other) noexcept;
  UniformBuffer& operator=(UniformBuffer&& other) noexcept;
  UniformBuffer(const UniformBuffer&) = delete;
  UniformBuffer& operator=(const UniformBuffer&) = delete;

  void setBindingIndex(GLuint binding) const;
  // Writes `size` bytes at `offset` (glNamedBufferSubData); the range must fit.
  void updateData(const void* data, std::size_t offset, std::size_t size) const;

  GLuint id() const { return id_; }
  std::size_t size() const { return size_; }

 private:
  GLuint id_ = 0;
  std::size_t size_ = 0;
};

}  // namespace truelight::raster_gl
