// Procedural primitives (docs/SCENE_FORMAT.md, "Meshes") and model files (PLY, read by the
// project's own reader).
//
// Every primitive has unit normals, the given RGBA colour on every vertex and texture
// coordinates; triangles wind counter-clockwise seen from outside (from the side the normals
// point to). Texture coordinates follow the images' row order: v = 0 is row 0, the top of the
// image, so a face seen from outside shows its texture upright with v growing downwards.
//
// Tessellation (n: segments, m: rings, s: subdivisions):
//  - plane, size [w, d], subdivisions [nx, nz]: a grid of (nx+1)(nz+1) vertices over
//    x in [-w/2, w/2], z in [-d/2, d/2], normal +Y; u = (x/w + 1/2) uvRepeat.u grows with +x,
//    v = (z/d + 1/2) uvRepeat.v grows with +z; 2 nx nz triangles.
//  - box, size [x, y, z]: six faces, each an (s+1)^2 grid with its own flat normal and u, v from
//    0 to 1 (u to the right and v downwards seen from outside with +Y up; the top face is seen
//    with -Z up, the bottom with +Z up); 6 (s+1)^2 vertices, 12 s^2 triangles.
//  - cylinder: a side of 2 (n+1) vertices (the seam is doubled for u = 0 and u = 1), smooth
//    radial normals, u = k/n around the axis, v = 0 at the top, 1 at the base, 2n triangles;
//    with caps, two fans of n triangles around a centre vertex (n + 1 vertices each), flat
//    normals, u = 1/2 + x/2r, v = 1/2 + z/2r on top and 1/2 - z/2r underneath.
//  - cone: a side of n+1 base vertices and n apex vertices (one per segment, at its middle
//    angle, so every side triangle has its own apex normal), smooth normals tilted by the slope,
//    n triangles; with the cap, a fan of n triangles as the cylinder's base.
//  - sphere: an (n+1)(m+1) latitude-longitude grid, u = k/n (longitude), v = j/m (latitude,
//    0 at the north pole +Y); the bands next to the poles are fans (the zero-area triangles at
//    the poles are left out): 2n(m-1) triangles.
// Angle k/n around +Y starts at +Z and turns towards +X (counter-clockwise seen from +Y), so u
// grows to the right seen from outside.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "truelight/scenes/limits.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::scenes {

struct MeshCounts {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
};

MeshCounts planeCounts(glm::ivec2 subdivisions);
MeshCounts boxCounts(int subdivisions);
MeshCounts cylinderCounts(int segments, bool caps);
MeshCounts coneCounts(int segments, bool cap);
MeshCounts sphereCounts(int segments, int rings);

Mesh makePlane(glm::vec2 size, glm::vec2 uvRepeat = glm::vec2(1.0f),
               glm::ivec2 subdivisions = glm::ivec2(1), glm::vec4 color = glm::vec4(1.0f));
Mesh makeBox(glm::vec3 size, int subdivisions = 1, glm::vec4 color = glm::vec4(1.0f));
Mesh makeCylinder(float radius, float height, int segments = 24, bool caps = true,
                  glm::vec4 color = glm::vec4(1.0f));
Mesh makeCone(float radius, float height, int segments = 24, bool cap = true,
              glm::vec4 color = glm::vec4(1.0f));
Mesh makeSphere(float radius, int segments = 24, int rings = 12, glm::vec4 color = glm::vec4(1.0f));

// What the meshes of one scene may still take: every primitive and model file takes its vertices
// and triangles before they are made (Limits::vertices, Limits::triangles).
class MeshBudget {
 public:
  MeshBudget(std::uint64_t vertices, std::uint64_t triangles)
      : verticesLeft_(vertices),
        trianglesLeft_(triangles),
        vertexLimit_(vertices),
        triangleLimit_(triangles) {}
  explicit MeshBudget(const Limits& limits) : MeshBudget(limits.vertices, limits.triangles) {}

  // Takes the counts of `what` ("this primitive", "the model"), or throws AssetError naming the
  // limit it would pass and the environment variable that raises it.
  void take(std::uint64_t vertices, std::uint64_t triangles, const std::string& what);
  std::uint64_t verticesLeft() const { return verticesLeft_; }
  std::uint64_t trianglesLeft() const { return trianglesLeft_; }

 private:
  std::uint64_t verticesLeft_;
  std::uint64_t trianglesLeft_;
  std::uint64_t vertexLimit_;
  std::uint64_t triangleLimit_;
};

// Reads a PLY model file (ASCII or binary, docs/SCENE_FORMAT.md "Model files") with the
// project's own reader; other formats (OBJ, glTF, ...) are refused by their content. Polygons
// are triangulated (triangulatePolygon), normals are the file's or, where it has none, flat:
// each triangle gets its own three vertices. Colours are red, green, blue and alpha (white and
// opaque where absent); texture coordinates are the first of the pairs (s, t), (u, v),
// (texture_u, texture_v), (texture_s, texture_t) as written (not flipped; (0, 0) where absent).
// Throws AssetError naming the file and where the problem is (header line, body line or byte
// offset, element and item); a file over maxFileBytes or a model past `budget` is refused before
// it is read or its vertices are allocated.
Mesh importMesh(const std::filesystem::path& file, MeshBudget& budget, std::uint64_t maxFileBytes);
// The same with the default Limits.
Mesh importMesh(const std::filesystem::path& file);

// The PLY reader on bytes in memory (as importMesh, but the message has no file name).
Mesh readPlyMesh(std::string_view bytes, MeshBudget& budget);

}  // namespace truelight::scenes
