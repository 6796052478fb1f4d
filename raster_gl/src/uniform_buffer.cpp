#include "truelight/raster_gl/uniform_buffer.hpp"

#include <utility>
#include <vector>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

UniformBuffer::UniformBuffer(std::size_t size, const std::string& label) : size_(size) {
  // Bind-to-edit on the generic binding point, which no draw reads (draws read the indexed ones).
  glGenBuffers(1, &id_);
  const std::vector<unsigned char> zeros(size, 0);
  glBindBuffer(GL_UNIFORM_BUFFER, id_);
  glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(size), zeros.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  labelObject(GL_BUFFER, id_, "uniform buffer " + label);
  checkGlErrors("uniform buffer '" + label + "'");
}

UniformBuffer::~UniformBuffer() {
  if (id_ != 0) glDeleteBuffers(1, &id_);
}

UniformBuffer::UniformBuffer(UniformBuffer&& other) noexcept
    : id_(std::exchange(other.id_, 0)), size_(other.size_) {}

UniformBuffer& UniformBuffer::operator=(UniformBuffer&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteBuffers(1, &id_);
    id_ = std::exchange(other.id_, 0);
    size_ = other.size_;
  }
  return *this;
}

void UniformBuffer::setBindingIndex(GLuint binding) const {
  glBindBufferBase(GL_UNIFORM_BUFFER, binding, id_);
}

void UniformBuffer::updateData(const void* data, std::size_t offset, std::size_t size) const {
  if (offset + size > size_) throw GlError("UniformBuffer::updateData: range past the end");
  glBindBuffer(GL_UNIFORM_BUFFER, id_);
  glBufferSubData(GL_UNIFORM_BUFFER, static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(size),
                  data);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
}

}  // namespace truelight::raster_gl
