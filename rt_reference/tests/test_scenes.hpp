// Small scenes built in code for the reference's tests, so that each test states its whole input.
#pragma once

#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "truelight/images/layered_image.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::rt::testing {

inline scenes::TransformStep translate(glm::dvec3 t) {
  return {scenes::TransformStep::Kind::Translate, t, 0.0};
}

inline scenes::TransformStep rotate(glm::dvec3 axis, double degrees) {
  return {scenes::TransformStep::Kind::Rotate, glm::normalize(axis), degrees};
}

// A square of half-side `half` in the plane z = 0, facing +Z, built by hand (not by the scenes
// module's primitives, so that a test of the tracing depends only on the reference's own code):
// split along its diagonal from (-half, -half) to (half, half), triangle 0 below it (y < x),
// triangle 1 above.
inline scenes::Mesh handBuiltSquare(float half) {
  scenes::Mesh mesh;
  mesh.name = "square";
  for (auto [x, y] : {std::pair{-half, -half}, {half, -half}, {half, half}, {-half, half}}) {
    scenes::Vertex v;
    v.position = {x, y, 0.0f};
    v.normal = {0.0f, 0.0f, 1.0f};
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

// A camera at the origin looking down -Z.
inline scenes::Camera originCamera(double fovY = 90.0) {
  scenes::Camera camera;
  camera.name = "origin";
  camera.fovYDegrees = fovY;
  camera.near = 0.1;
  camera.far = 100.0;
  return camera;
}

inline scenes::Material material(glm::vec3 ambient, glm::vec3 diffuse, glm::vec3 specular,
                                 float shininess = 10.0f) {
  scenes::Material m;
  m.name = "m";
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  return m;
}

// An empty scene (no light, no object) with the origin camera.
inline scenes::Scene emptyScene() {
  scenes::Scene scene;
  scene.name = "test";
  scene.cameras.push_back(originCamera());
  return scene;
}

inline int addMesh(scenes::Scene& scene, scenes::Mesh mesh) {
  scene.meshes.push_back(std::move(mesh));
  return static_cast<int>(scene.meshes.size()) - 1;
}

inline int addMaterial(scenes::Scene& scene, scenes::Material m) {
  scene.materials.push_back(std::move(m));
  return static_cast<int>(scene.materials.size()) - 1;
}

inline int addObject(scenes::Scene& scene, const std::string& name, int mesh, int material,
                     std::vector<scenes::TransformStep> transform) {
  scenes::Object o;
  o.name = name;
  o.mesh = mesh;
  o.material = material;
  o.transform = std::move(transform);
  scene.objects.push_back(o);
  return static_cast<int>(scene.objects.size()) - 1;
}

// A plane of side `size` facing +Z (the XZ plane rotated +90 degrees about X: v grows
// downwards on screen), centred at (0, 0, z).
inline std::vector<scenes::TransformStep> facingCamera(double z, double x = 0.0, double y = 0.0) {
  return {rotate({1.0, 0.0, 0.0}, 90.0), translate({x, y, z})};
}

inline scenes::Image image(int width, int height, glm::vec4 (*texel)(int, int)) {
  scenes::Image out;
  out.width = width;
  out.height = height;
  out.texels.resize(static_cast<std::size_t>(4) * width * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec4 t = texel(x, y);
      for (int c = 0; c < 4; ++c)
        out.texels[4 * (static_cast<std::size_t>(y) * width + x) + c] = t[c];
    }
  }
  return out;
}

inline glm::dvec4 pixel(const images::LayeredImage& image, const std::string& layer, int x, int y) {
  const std::size_t i = static_cast<std::size_t>(y) * image.width() + x;
  glm::dvec4 out(0.0);
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c) {
    const std::string name = layer + "." + names[c];
    if (image.hasChannel(name)) out[c] = image.channel(name)[i];
  }
  return out;
}

inline float value(const images::LayeredImage& image, const std::string& channel, int x, int y) {
  return image.channel(channel)[static_cast<std::size_t>(y) * image.width() + x];
}

}  // namespace truelight::rt::testing
