#include "truelight/scenes/meshes.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <system_error>
#include <utility>
#include <vector>

#include "message_text.hpp"
#include "truelight/scenes/input_file.hpp"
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

// Model files are read by content: only PLY. The formats a user is likely to try get a message
// that says what to do instead.
void refuseOtherFormats(const std::filesystem::path& file, std::string_view bytes) {
  if (bytes.starts_with("ply\n") || bytes.starts_with("ply\r\n")) return;
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string guess;
  if (extension == ".obj" || extension == ".gltf" || extension == ".glb" || extension == ".fbx" ||
      extension == ".stl" || extension == ".dae" || extension == ".3ds" || extension == ".blend") {
    guess = " (a " + extension.substr(1) + " file?)";
  } else if (bytes.starts_with("glTF")) {
    guess = " (a binary glTF file)";
  }
  throw AssetError(
      file.string() + ": not a PLY file" + guess + ": it starts with " +
      detail::quotedText(bytes.substr(0, 16)) +
      "; truelight reads models as PLY only (in Blender: File > Export > Stanford PLY)");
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

void MeshBudget::take(std::uint64_t vertices, std::uint64_t triangles, const std::string& what) {
  const auto refuse = [&](std::uint64_t count, const char* noun, std::uint64_t left,
                          std::uint64_t limit, const char* variable) {
    throw AssetError(what + " has " + std::to_string(count) + " " + noun + ", which takes the " +
                     "scene's meshes past their limit of " + std::to_string(limit) + " " + noun +
                     " in all (" + std::to_string(left) + " were left; " + variable +
                     " raises the limit)");
  };
  if (vertices > verticesLeft_) {
    refuse(vertices, "vertices", verticesLeft_, vertexLimit_, "TRUELIGHT_MAX_VERTICES");
  }
  if (triangles > trianglesLeft_) {
    refuse(triangles, "triangles", trianglesLeft_, triangleLimit_, "TRUELIGHT_MAX_TRIANGLES");
  }
  verticesLeft_ -= vertices;
  trianglesLeft_ -= triangles;
}

Mesh importMesh(const std::filesystem::path& file, MeshBudget& budget, std::uint64_t maxFileBytes) {
  const std::string bytes =
      readInputFile(file, {"model", maxFileBytes, "TRUELIGHT_MAX_FILE_BYTES"});
  refuseOtherFormats(file, bytes);
  Mesh mesh;
  try {
    mesh = readPlyMesh(bytes, budget);
  } catch (const AssetError& error) {
    throw AssetError(file.string() + ": " + error.what());
  }
  if (mesh.indices.empty()) throw AssetError(file.string() + ": the model has no triangles");
  return mesh;
}

Mesh importMesh(const std::filesystem::path& file) {
  const Limits limits;
  MeshBudget budget(limits);
  return importMesh(file, budget, limits.assetFileBytes);
}

}  // namespace truelight::scenes
