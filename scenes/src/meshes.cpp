#include "truelight/scenes/meshes.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <system_error>
#include <utility>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "ply_check.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

using Index = std::uint32_t;

Index nextIndex(const Mesh& mesh) {
  return static_cast<Index>(mesh.vertices.size());
}

void addVertex(Mesh& mesh, glm::dvec3 position, glm::dvec3 normal, glm::dvec2 uv, glm::vec4 color) {
  mesh.vertices.push_back(
      {glm::vec3(position), color, glm::vec3(glm::normalize(normal)), glm::vec2(uv)});
}

void addTriangle(Mesh& mesh, Index a, Index b, Index c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Direction k/n of the way around +Y, starting at +Z and turning towards +X; k = n is exactly
// k = 0 so that seams close.
glm::dvec3 around(double k, int n) {
  const double turns = k == n ? 0.0 : k / n;
  const double angle = 2.0 * std::numbers::pi * turns;
  return {std::sin(angle), 0.0, std::cos(angle)};
}

// A grid of (nu+1)(nv+1) vertices origin + (i/nu) edgeU + (j/nv) edgeV with the normal
// edgeU x edgeV, u = (i/nu) uvScale.x and v = (1 - j/nv) uvScale.y (edgeV points up the image).
void addGrid(Mesh& mesh, glm::dvec3 origin, glm::dvec3 edgeU, glm::dvec3 edgeV, int nu, int nv,
             glm::dvec2 uvScale, glm::vec4 color) {
  const glm::dvec3 normal = glm::cross(edgeU, edgeV);
  const Index base = nextIndex(mesh);
  for (int j = 0; j <= nv; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const double s = static_cast<double>(i) / nu;
      const double t = static_cast<double>(j) / nv;
      const double vFromTop = static_cast<double>(nv - j) / nv;
      addVertex(mesh, origin + s * edgeU + t * edgeV, normal, {s * uvScale.x, vFromTop * uvScale.y},
                color);
    }
  }
  const auto at = [&](int i, int j) { return base + static_cast<Index>(j * (nu + 1) + i); };
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      addTriangle(mesh, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      addTriangle(mesh, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

// A disc of radius r at height y facing +Y (up) or -Y, as a fan of n triangles around its centre.
void addDisc(Mesh& mesh, double radius, double y, bool up, int n, glm::vec4 color) {
  const glm::dvec3 normal(0.0, up ? 1.0 : -1.0, 0.0);
  const double vSign = up ? 1.0 : -1.0;
  const Index centre = nextIndex(mesh);
  addVertex(mesh, {0.0, y, 0.0}, normal, {0.5, 0.5}, color);
  for (int k = 0; k < n; ++k) {
    const glm::dvec3 d = around(k, n);
    addVertex(mesh, radius * d + glm::dvec3(0.0, y, 0.0), normal,
              {0.5 + 0.5 * d.x, 0.5 + vSign * 0.5 * d.z}, color);
  }
  for (int k = 0; k < n; ++k) {
    const Index a = centre + 1 + static_cast<Index>(k);
    const Index b = centre + 1 + static_cast<Index>((k + 1) % n);
    if (up) {
      addTriangle(mesh, centre, a, b);
    } else {
      addTriangle(mesh, centre, b, a);
    }
  }
}

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  glm::dmat4 result(1.0);
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) result[column][row] = m[row][column];
  }
  return result;
}

Vertex importedVertex(const aiMesh& source, unsigned i, const glm::dmat4& transform) {
  Vertex vertex;
  const aiVector3D& p = source.mVertices[i];
  vertex.position = glm::vec3(transform * glm::dvec4(p.x, p.y, p.z, 1.0));
  if (source.mColors[0] != nullptr) {
    const aiColor4D& c = source.mColors[0][i];
    vertex.color = {c.r, c.g, c.b, c.a};
  }
  if (source.mTextureCoords[0] != nullptr) {
    const aiVector3D& uv = source.mTextureCoords[0][i];
    vertex.uv = {uv.x, uv.y};
  }
  return vertex;
}

glm::vec3 unitOrZero(glm::dvec3 v) {
  const double length = glm::length(v);
  return length > 0.0 ? glm::vec3(v / length) : glm::vec3(0.0f);
}

// Normals as in the file (transformed by the normal matrix under a node transform), or, for a
// mesh without them, flat ones: each triangle gets its own three vertices. (assimp's
// aiProcess_GenNormals writes face normals onto shared vertices, so the last face wins.)
void appendAssimpMesh(Mesh& mesh, const aiMesh& source, const glm::dmat4& transform) {
  const bool identity = transform == glm::dmat4(1.0);
  const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
  const Index base = nextIndex(mesh);
  const bool hasNormals = source.mNormals != nullptr;
  if (hasNormals) {
    for (unsigned i = 0; i < source.mNumVertices; ++i) {
      Vertex vertex = importedVertex(source, i, transform);
      const aiVector3D& n = source.mNormals[i];
      vertex.normal = identity ? glm::vec3(n.x, n.y, n.z)
                               : unitOrZero(normalMatrix * glm::dvec3(n.x, n.y, n.z));
      mesh.vertices.push_back(vertex);
    }
  }
  for (unsigned f = 0; f < source.mNumFaces; ++f) {
    const aiFace& face = source.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines left over by triangulation
    if (hasNormals) {
      addTriangle(mesh, base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]);
      continue;
    }
    Vertex corners[3];
    for (int c = 0; c < 3; ++c) corners[c] = importedVertex(source, face.mIndices[c], transform);
    const glm::vec3 normal =
        unitOrZero(glm::cross(glm::dvec3(corners[1].position - corners[0].position),
                              glm::dvec3(corners[2].position - corners[0].position)));
    const Index first = nextIndex(mesh);
    for (Vertex& corner : corners) {
      corner.normal = normal;
      mesh.vertices.push_back(corner);
    }
    addTriangle(mesh, first, first + 1, first + 2);
  }
}

}  // namespace

MeshCounts planeCounts(glm::ivec2 subdivisions) {
  const auto nx = static_cast<std::size_t>(subdivisions.x);
  const auto nz = static_cast<std::size_t>(subdivisions.y);
  return {(nx + 1) * (nz + 1), 2 * nx * nz};
}

MeshCounts boxCounts(int subdivisions) {
  const auto s = static_cast<std::size_t>(subdivisions);
  return {6 * (s + 1) * (s + 1), 12 * s * s};
}

MeshCounts cylinderCounts(int segments, bool caps) {
  const auto n = static_cast<std::size_t>(segments);
  return {2 * (n + 1) + (caps ? 2 * (n + 1) : 0), 2 * n + (caps ? 2 * n : 0)};
}

MeshCounts coneCounts(int segments, bool cap) {
  const auto n = static_cast<std::size_t>(segments);
  return {(n + 1) + n + (cap ? n + 1 : 0), n + (cap ? n : 0)};
}

MeshCounts sphereCounts(int segments, int rings) {
  const auto n = static_cast<std::size_t>(segments);
  const auto m = static_cast<std::size_t>(rings);
  return {(n + 1) * (m + 1), 2 * n * (m - 1)};
}

Mesh makePlane(glm::vec2 size, glm::vec2 uvRepeat, glm::ivec2 subdivisions, glm::vec4 color) {
  Mesh mesh;
  const glm::dvec2 half = glm::dvec2(size) / 2.0;
  // Seen from above with -Z up the image: u along +x, v down the image along +z.
  addGrid(mesh, {-half.x, 0.0, half.y}, {size.x, 0.0, 0.0}, {0.0, 0.0, -double{size.y}},
          subdivisions.x, subdivisions.y, glm::dvec2(uvRepeat), color);
  return mesh;
}

Mesh makeBox(glm::vec3 size, int subdivisions, glm::vec4 color) {
  Mesh mesh;
  const glm::dvec3 h = glm::dvec3(size) / 2.0;
  const glm::dvec3 x(size.x, 0.0, 0.0);
  const glm::dvec3 y(0.0, size.y, 0.0);
  const glm::dvec3 z(0.0, 0.0, size.z);
  const int s = subdivisions;
  const glm::dvec2 unit(1.0);
  addGrid(mesh, {h.x, -h.y, h.z}, -z, y, s, s, unit, color);   // +X
  addGrid(mesh, {-h.x, -h.y, -h.z}, z, y, s, s, unit, color);  // -X
  addGrid(mesh, {-h.x, h.y, h.z}, x, -z, s, s, unit, color);   // +Y
  addGrid(mesh, {-h.x, -h.y, -h.z}, x, z, s, s, unit, color);  // -Y
  addGrid(mesh, {-h.x, -h.y, h.z}, x, y, s, s, unit, color);   // +Z
  addGrid(mesh, {h.x, -h.y, -h.z}, -x, y, s, s, unit, color);  // -Z
  return mesh;
}

Mesh makeCylinder(float radius, float height, int segments, bool caps, glm::vec4 color) {
  Mesh mesh;
  const double r = radius;
  const double h = height;
  const int n = segments;
  for (int k = 0; k <= n; ++k) {
    const glm::dvec3 d = around(k, n);
    const double u = static_cast<double>(k) / n;
    addVertex(mesh, r * d, d, {u, 1.0}, color);
    addVertex(mesh, r * d + glm::dvec3(0.0, h, 0.0), d, {u, 0.0}, color);
  }
  for (int k = 0; k < n; ++k) {
    const auto bottom = [](int i) { return static_cast<Index>(2 * i); };
    const auto top = [](int i) { return static_cast<Index>(2 * i + 1); };
    addTriangle(mesh, bottom(k), bottom(k + 1), top(k + 1));
    addTriangle(mesh, bottom(k), top(k + 1), top(k));
  }
  if (caps) {
    addDisc(mesh, r, h, true, n, color);
    addDisc(mesh, r, 0.0, false, n, color);
  }
  return mesh;
}

Mesh makeCone(float radius, float height, int segments, bool cap, glm::vec4 color) {
  Mesh mesh;
  const double r = radius;
  const double h = height;
  const int n = segments;
  // The side's outward normal leans up by the slope: (h * radial, r).
  const auto sideNormal = [&](glm::dvec3 d) { return h * d + glm::dvec3(0.0, r, 0.0); };
  for (int k = 0; k <= n; ++k) {
    const glm::dvec3 d = around(k, n);
    addVertex(mesh, r * d, sideNormal(d), {static_cast<double>(k) / n, 1.0}, color);
  }
  const Index apex = nextIndex(mesh);
  for (int k = 0; k < n; ++k) {
    const double middle = k + 0.5;
    addVertex(mesh, {0.0, h, 0.0}, sideNormal(around(middle, n)), {middle / n, 0.0}, color);
  }
  for (int k = 0; k < n; ++k) {
    addTriangle(mesh, static_cast<Index>(k), static_cast<Index>(k + 1),
                apex + static_cast<Index>(k));
  }
  if (cap) addDisc(mesh, r, 0.0, false, n, color);
  return mesh;
}

Mesh makeSphere(float radius, int segments, int rings, glm::vec4 color) {
  Mesh mesh;
  const double r = radius;
  const int n = segments;
  const int m = rings;
  for (int j = 0; j <= m; ++j) {
    const double polar = std::numbers::pi * j / m;
    const double sinPolar = j == m ? 0.0 : std::sin(polar);
    const double cosPolar = j == m ? -1.0 : std::cos(polar);
    for (int k = 0; k <= n; ++k) {
      const glm::dvec3 d = around(k, n);
      const glm::dvec3 normal(sinPolar * d.x, cosPolar, sinPolar * d.z);
      addVertex(mesh, r * normal, normal, {static_cast<double>(k) / n, static_cast<double>(j) / m},
                color);
    }
  }
  const auto at = [&](int j, int k) { return static_cast<Index>(j * (n + 1) + k); };
  for (int j = 0; j < m; ++j) {
    for (int k = 0; k < n; ++k) {
      // Row j is above row j + 1; the pole rows are points, so one triangle of each quad there
      // has zero area and is left out.
      if (j != m - 1) addTriangle(mesh, at(j + 1, k), at(j + 1, k + 1), at(j, k + 1));
      if (j != 0) addTriangle(mesh, at(j + 1, k), at(j, k + 1), at(j, k));
    }
  }
  return mesh;
}

Mesh importMesh(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw AssetError(file.string() + ": no such model file");
  }
  if (extension == ".ply") detail::checkPlyFile(file);
  Assimp::Importer importer;
  // No aiProcess_GenNormals: appendAssimpMesh makes flat normals itself (see there).
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr ||
      (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    throw AssetError(file.string() + ": cannot import the model: " + importer.GetErrorString());
  }
  Mesh mesh;
  std::vector<std::pair<const aiNode*, glm::dmat4>> pending{
      {scene->mRootNode, toGlm(scene->mRootNode->mTransformation)}};
  while (!pending.empty()) {
    const auto [node, transform] = pending.back();
    pending.pop_back();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      appendAssimpMesh(mesh, *scene->mMeshes[node->mMeshes[i]], transform);
    }
    // Children pushed last-first so that they are merged in file order.
    for (unsigned i = node->mNumChildren; i-- > 0;) {
      const aiNode* child = node->mChildren[i];
      pending.emplace_back(child, transform * toGlm(child->mTransformation));
    }
  }
  if (mesh.indices.empty()) throw AssetError(file.string() + ": the model has no triangles");
  return mesh;
}

}  // namespace truelight::scenes
