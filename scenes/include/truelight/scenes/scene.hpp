// The scene model: definitions shared by both renderers. It holds no matrix and no view-space
// value: each renderer derives those itself (docs/ARCHITECTURE.md). Loaded from JSON by
// scene_loader.hpp; the format is docs/SCENE_FORMAT.md.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace truelight::scenes {

// One vertex as both renderers consume it; the GL attribute locations are 0 position,
// 1 colour, 2 normal, 3 texture coordinates.
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec4 color{1.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
};

struct Mesh {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::size_t triangleCount() const { return indices.size() / 3; }
};

// A linear RGBA float image, rows from top (row 0) to bottom, texel (x, y) at
// texels[4 * (y * width + x)].
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> texels;
  glm::vec4 texel(int x, int y) const {
    const float* t = &texels[4 * (static_cast<std::size_t>(y) * width + x)];
    return {t[0], t[1], t[2], t[3]};
  }
};

enum class Wrap { Repeat, ClampToEdge };
enum class Filter { Nearest, Linear };

struct Sampler {
  Wrap wrap = Wrap::ClampToEdge;
  Filter filter = Filter::Linear;
  bool mipmaps = false;
  float lodBias = 0.0f;
};

struct Texture {
  std::string name;
  std::filesystem::path file;
  Sampler sampler;
  // levels[0] is the image as loaded; with sampler.mipmaps, the full chain down to 1x1, built
  // once by buildMipChain (texture_io.hpp) so that both renderers sample the same texels.
  std::vector<Image> levels;
};

// Face order is OpenGL's: +X, -X, +Y, -Y, +Z, -Z.
struct Cubemap {
  std::string name;
  std::array<Image, 6> faces;
};

// The course's TP2 Material.
struct Material {
  std::string name;
  glm::vec3 emission{0.0f};
  glm::vec3 ambient{1.0f};
  glm::vec3 diffuse{1.0f};
  glm::vec3 specular{0.7f};
  float shininess = 10.0f;
};

// One step of an object's transform, applied to points in the order the steps are listed.
struct TransformStep {
  enum class Kind { Scale, Rotate, Translate };
  Kind kind = Kind::Translate;
  glm::dvec3 value{0.0};  // scale factors, rotation axis (unit) or translation
  double degrees = 0.0;   // rotation angle (Rotate only)
};

inline constexpr int kNoIndex = -1;

struct Object {
  std::string name;
  int mesh = kNoIndex;      // kNoIndex: a group node
  int material = kNoIndex;  // set whenever mesh is
  int texture = kNoIndex;   // kNoIndex: white
  int parent = kNoIndex;    // always a lower index than this object's (parents come first)
  std::vector<TransformStep> transform;
  bool outlined = false;
  bool glass = false;
  bool visible = true;
};

// The course's TP2 DirectionalLight; direction is where the light travels, in world space.
struct DirectionalLight {
  glm::vec3 ambient{0.0f};
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};
};

// The course's TP2 SpotLight; position and direction are in the parent object's space.
struct SpotLight {
  std::string name;
  int parent = kNoIndex;  // kNoIndex: world space
  glm::vec3 ambient{0.0f};
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};
  float exponent = 0.0f;
  float openingAngleDegrees = 45.0f;
};

inline constexpr int kMaxSpotLights = 16;

struct Lights {
  glm::vec3 globalAmbient{0.0f};
  std::optional<DirectionalLight> sun;  // nullopt: off
  std::vector<SpotLight> spots;         // enabled spots only, at most kMaxSpotLights
};

// The course's camera: view = rotateX(-pitch) * rotateY(-yaw) * translate(-position).
struct Camera {
  std::string name;
  glm::dvec3 position{0.0};
  double yawDegrees = 0.0;
  double pitchDegrees = 0.0;
  double fovYDegrees = 70.0;
  double near = 0.1;
  double far = 100.0;
};

struct Scene {
  std::string name;
  std::string description;
  std::string variant = "default";
  std::filesystem::path file;
  std::vector<Mesh> meshes;
  std::vector<Texture> textures;
  std::vector<Cubemap> cubemaps;
  std::vector<Material> materials;
  std::vector<Object> objects;  // parents before children
  Lights lights;
  int skybox = kNoIndex;  // index into cubemaps
  std::vector<Camera> cameras;
  std::vector<std::string> variants;  // names available besides "default"

  int findCamera(const std::string& cameraName) const;
  int findObject(const std::string& objectName) const;
};

}  // namespace truelight::scenes
