#include "truelight/raster_gl/gl_mesh.hpp"

#include <cstddef>
#include <utility>

#include "truelight/raster_gl/gl_error.hpp"

namespace truelight::raster_gl {

namespace {

void attribute(GLuint vao, GLuint location, GLint components, std::size_t offset) {
  glEnableVertexArrayAttrib(vao, location);
  glVertexArrayAttribFormat(vao, location, components, GL_FLOAT, GL_FALSE,
                            static_cast<GLuint>(offset));
  glVertexArrayAttribBinding(vao, location, 0);
}

}  // namespace

Mesh::Mesh(const scenes::Mesh& mesh, const std::string& label)
    : indexCount_(static_cast<GLsizei>(mesh.indices.size())) {
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &vertexBuffer_);
  glCreateBuffers(1, &indexBuffer_);
  glNamedBufferStorage(vertexBuffer_,
                       static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(scenes::Vertex)),
                       mesh.vertices.data(), 0);
  glNamedBufferStorage(indexBuffer_,
                       static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                       mesh.indices.data(), 0);
  glVertexArrayVertexBuffer(vao_, 0, vertexBuffer_, 0, sizeof(scenes::Vertex));
  glVertexArrayElementBuffer(vao_, indexBuffer_);
  attribute(vao_, 0, 3, offsetof(scenes::Vertex, position));
  attribute(vao_, 1, 4, offsetof(scenes::Vertex, color));
  attribute(vao_, 2, 3, offsetof(scenes::Vertex, normal));
  attribute(vao_, 3, 2, offsetof(scenes::Vertex, uv));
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
