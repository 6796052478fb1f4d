#include "truelight/raster_gl/gl_mesh.hpp"

#include <cstddef>
#include <utility>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

// Attribute `location` of the bound vertex array, from the bound GL_ARRAY_BUFFER.
void attribute(GLuint location, GLint components, std::size_t offset) {
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, sizeof(scenes::Vertex),
                        reinterpret_cast<const void*>(offset));
}

}  // namespace

Mesh::Mesh(const scenes::Mesh& mesh, const std::string& label)
    : indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
  // Bind-to-edit (OpenGL 3.3): the element buffer binding is the vertex array's own state.
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vertexBuffer_);
  glGenBuffers(1, &indexBuffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
  glBufferData(GL_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(scenes::Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  attribute(0, 3, offsetof(scenes::Vertex, position));
  attribute(1, 4, offsetof(scenes::Vertex, color));
  attribute(2, 3, offsetof(scenes::Vertex, normal));
  attribute(3, 2, offsetof(scenes::Vertex, uv));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  labelObject(GL_VERTEX_ARRAY, vao_, "mesh " + label);
  labelObject(GL_BUFFER, vertexBuffer_, "vertices " + label);
  labelObject(GL_BUFFER, indexBuffer_, "indices " + label);
  checkGlErrors("mesh '" + label + "'");
}

Mesh::~Mesh() {
  release();
}

Mesh::Mesh(Mesh&& other) noexcept
    : vao_(std::exchange(other.vao_, 0)),
      vertexBuffer_(std::exchange(other.vertexBuffer_, 0)),
      indexBuffer_(std::exchange(other.indexBuffer_, 0)),
      indexCount_(other.indexCount_) {}

Mesh& Mesh::operator=(Mesh&& other) noexcept {
  if (this != &other) {
    release();
    vao_ = std::exchange(other.vao_, 0);
    vertexBuffer_ = std::exchange(other.vertexBuffer_, 0);
    indexBuffer_ = std::exchange(other.indexBuffer_, 0);
    indexCount_ = other.indexCount_;
  }
  return *this;
}

void Mesh::release() noexcept {
  if (vao_ != 0) glDeleteVertexArrays(1, &vao_);
  if (vertexBuffer_ != 0) glDeleteBuffers(1, &vertexBuffer_);
  if (indexBuffer_ != 0) glDeleteBuffers(1, &indexBuffer_);
  vao_ = vertexBuffer_ = indexBuffer_ = 0;
}

void Mesh::draw() const {
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace truelight::raster_gl
