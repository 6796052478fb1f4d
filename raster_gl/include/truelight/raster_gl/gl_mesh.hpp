// A scene mesh on the GPU: a vertex array with its vertex and index buffers, attribute locations
// 0 position, 1 colour, 2 normal, 3 texture coordinates (scenes::Vertex's layout, interleaved).
#pragma once

#include <epoxy/gl.h>

#include <string>

#include "truelight/scenes/scene.hpp"

namespace truelight::raster_gl {

class Mesh {
 public:
  Mesh(const scenes::Mesh& mesh, const std::string& label);
  ~Mesh();
  Mesh(Mesh&& other) noexcept;
  Mesh& operator=(Mesh&& other) noexcept;
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;

  GLuint vertexArray() const { return vao_; }
  // glDrawElements of every triangle; the vertex array must be bound.
  void draw() const;

 private:
  void release() noexcept;

  GLuint vao_ = 0;
  GLuint vertexBuffer_ = 0;
  GLuint indexBuffer_ = 0;
  GLsizei indexCount_ = 0;
};

}  // namespace truelight::raster_gl
