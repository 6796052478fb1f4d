// Procedural primitives (unit normals, outward winding, counts, uv ranges) and PLY import.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

struct PrimitiveCase {
  const char* name;
  Mesh mesh;
  MeshCounts counts;    // from the *Counts function
  MeshCounts expected;  // worked out by hand
};

std::vector<PrimitiveCase> primitiveCases() {
  const glm::vec4 teal(0.0f, 0.5f, 0.5f, 1.0f);
  return {
      {"plane3x2", makePlane({4, 2}, {3, 5}, {3, 2}, teal), planeCounts({3, 2}), {12, 12}},
      {"plane1x1", makePlane({1, 1}), planeCounts({1, 1}), {4, 2}},
      {"box1", makeBox({1, 2, 3}, 1, teal), boxCounts(1), {24, 12}},
      {"box3", makeBox({1, 1, 1}, 3, teal), boxCounts(3), {96, 108}},
      {"cylinder8", makeCylinder(0.5f, 2, 8, true, teal), cylinderCounts(8, true), {36, 32}},
      {"cylinder3open", makeCylinder(1, 1, 3, false, teal), cylinderCounts(3, false), {8, 6}},
      {"cone8", makeCone(0.5f, 2, 8, true, teal), coneCounts(8, true), {26, 16}},
      {"cone5open", makeCone(1, 0.5f, 5, false, teal), coneCounts(5, false), {11, 5}},
      {"sphere8x4", makeSphere(2, 8, 4, teal), sphereCounts(8, 4), {45, 48}},
      {"sphere3x2", makeSphere(1, 3, 2, teal), sphereCounts(3, 2), {12, 6}},
      {"sphere24x12", makeSphere(1), sphereCounts(24, 12), {325, 528}},
  };
}

TEST(Primitives, CountsMatchTheTessellation) {
  for (const PrimitiveCase& c : primitiveCases()) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(c.counts.vertices, c.expected.vertices);
    EXPECT_EQ(c.counts.triangles, c.expected.triangles);
    EXPECT_EQ(c.mesh.vertices.size(), c.counts.vertices);
    EXPECT_EQ(c.mesh.triangleCount(), c.counts.triangles);
    ASSERT_EQ(c.mesh.indices.size() % 3, 0u);
    for (const std::uint32_t index : c.mesh.indices) ASSERT_LT(index, c.mesh.vertices.size());
  }
}

TEST(Primitives, NormalsAreUnitLength) {
  for (const PrimitiveCase& c : primitiveCases()) {
    SCOPED_TRACE(c.name);
    for (const Vertex& v : c.mesh.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
  }
}

// Counter-clockwise seen from outside: each triangle's geometric normal (b - a) x (c - a) has a
// non-zero area and points the way of its three vertex normals.
TEST(Primitives, WindingAgreesWithTheNormals) {
  for (const PrimitiveCase& c : primitiveCases()) {
    SCOPED_TRACE(c.name);
    const auto& v = c.mesh.vertices;
    for (std::size_t t = 0; t < c.mesh.triangleCount(); ++t) {
      const Vertex& a = v[c.mesh.indices[3 * t]];
      const Vertex& b = v[c.mesh.indices[3 * t + 1]];
      const Vertex& d = v[c.mesh.indices[3 * t + 2]];
      const glm::vec3 geometric = glm::cross(b.position - a.position, d.position - a.position);
      ASSERT_GT(glm::length(geometric), 0.0f) << "triangle " << t << " has no area";
      const glm::vec3 unit = glm::normalize(geometric);
      for (const Vertex* corner : {&a, &b, &d}) {
        ASSERT_GT(glm::dot(unit, corner->normal), 0.0f) << "triangle " << t << " winds inwards";
      }
    }
  }
}

TEST(Primitives, EveryVertexHasTheGivenColour) {
  for (const PrimitiveCase& c : primitiveCases()) {
    SCOPED_TRACE(c.name);
    const glm::vec4 expected = c.mesh.vertices[0].color;
    for (const Vertex& v : c.mesh.vertices) EXPECT_EQ(v.color, expected);
  }
  EXPECT_EQ(makeBox({1, 1, 1}).vertices[0].color, glm::vec4(1.0f));
}

TEST(Primitives, PlaneSpansItsSizeAndUvRepeat) {
  const Mesh plane = makePlane({4, 2}, {3, 5}, {3, 2});
  glm::vec3 low(std::numeric_limits<float>::max());
  glm::vec3 high(-std::numeric_limits<float>::max());
  glm::vec2 uvLow(std::numeric_limits<float>::max());
  glm::vec2 uvHigh(-std::numeric_limits<float>::max());
  for (const Vertex& v : plane.vertices) {
    low = glm::min(low, v.position);
    high = glm::max(high, v.position);
    uvLow = glm::min(uvLow, v.uv);
    uvHigh = glm::max(uvHigh, v.uv);
    EXPECT_EQ(v.normal, glm::vec3(0, 1, 0));
    // u grows with +x and v with +z.
    EXPECT_FLOAT_EQ(v.uv.x, (v.position.x / 4.0f + 0.5f) * 3.0f);
    EXPECT_FLOAT_EQ(v.uv.y, (v.position.z / 2.0f + 0.5f) * 5.0f);
  }
  EXPECT_EQ(low, glm::vec3(-2, 0, -1));
  EXPECT_EQ(high, glm::vec3(2, 0, 1));
  EXPECT_EQ(uvLow, glm::vec2(0, 0));
  EXPECT_EQ(uvHigh, glm::vec2(3, 5));
}

TEST(Primitives, BoxHasSixFlatFacesWithUnitUvs) {
  const int s = 2;
  const Mesh box = makeBox({2, 4, 6}, s);
  const glm::vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::vec3 half(1, 2, 3);
  for (const glm::vec3& axis : axes) {
    int count = 0;
    for (const Vertex& v : box.vertices) {
      if (v.normal != axis) continue;
      ++count;
      // Every vertex of a face lies on that face's plane.
      EXPECT_FLOAT_EQ(glm::dot(v.position, axis), glm::dot(half, glm::abs(axis)));
      EXPECT_GE(v.uv.x, 0.0f);
      EXPECT_LE(v.uv.x, 1.0f);
      EXPECT_GE(v.uv.y, 0.0f);
      EXPECT_LE(v.uv.y, 1.0f);
    }
    EXPECT_EQ(count, (s + 1) * (s + 1));
  }
}

TEST(Primitives, CylinderAndConeStandOnTheOrigin) {
  const Mesh cylinder = makeCylinder(0.5f, 2.0f, 12);
  const Mesh cone = makeCone(0.5f, 2.0f, 12);
  for (const Mesh* mesh : {&cylinder, &cone}) {
    float low = std::numeric_limits<float>::max();
    float high = -low;
    for (const Vertex& v : mesh->vertices) {
      low = std::min(low, v.position.y);
      high = std::max(high, v.position.y);
      EXPECT_LE(glm::length(glm::vec2(v.position.x, v.position.z)), 0.5f + 1e-6f);
    }
    EXPECT_EQ(low, 0.0f);
    EXPECT_EQ(high, 2.0f);
  }
  // The seam closes: the first and last side vertices coincide, u = 0 and u = 1.
  EXPECT_EQ(cylinder.vertices[0].position, cylinder.vertices[24].position);
  EXPECT_EQ(cylinder.vertices[0].uv, glm::vec2(0, 1));
  EXPECT_EQ(cylinder.vertices[24].uv, glm::vec2(1, 1));
}

TEST(Primitives, SphereVerticesLieOnItAndUvIsLongitudeLatitude) {
  const Mesh sphere = makeSphere(2.0f, 8, 4);
  for (const Vertex& v : sphere.vertices) {
    EXPECT_NEAR(glm::length(v.position), 2.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(v.position / 2.0f, v.normal), 0.0f, 1e-6f);
    EXPECT_GE(v.uv.x, 0.0f);
    EXPECT_LE(v.uv.x, 1.0f);
    // v = 0 at the north pole, 1 at the south pole.
    EXPECT_NEAR(v.uv.y, std::acos(v.normal.y) / 3.14159265f, 1e-5f);
  }
  EXPECT_EQ(sphere.vertices.front().position, glm::vec3(0, 2, 0));
  EXPECT_EQ(sphere.vertices.back().position, glm::vec3(0, -2, 0));
}

// A binary little-endian PLY as the course's models are written: position, normal, RGBA uchar
// colour and float texture coordinates named s/t or texture_u/texture_v.
struct PlyVertex {
  float x, y, z, nx, ny, nz;
  std::uint8_t r, g, b, a;
  float u, v;
};

std::filesystem::path writePly(const std::string& name, const std::vector<PlyVertex>& vertices,
                               const std::vector<std::array<int, 3>>& faces, bool withNormals,
                               const char* uName, const char* vName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "truelight_ply_test";
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << vertices.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (withNormals) out << "property float nx\nproperty float ny\nproperty float nz\n";
  out << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      << "property float " << uName << "\nproperty float " << vName << "\nelement face "
      << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  const auto put = [&](const auto& value) {
    out.write(reinterpret_cast<const char*>(&value), sizeof(value));
  };
  for (const PlyVertex& v : vertices) {
    put(v.x), put(v.y), put(v.z);
    if (withNormals) put(v.nx), put(v.ny), put(v.nz);
    put(v.r), put(v.g), put(v.b), put(v.a), put(v.u), put(v.v);
  }
  for (const auto& face : faces) {
    put(std::uint8_t{3});
    for (const int index : face) put(std::int32_t{index});
  }
  return file;
}

const std::vector<PlyVertex> kPlyVertices = {
    {0, 0, 0, 0, 0, 1, 255, 0, 0, 255, 0.0f, 0.0f},
    {1, 0, 0, 0, 0, 1, 0, 255, 0, 128, 1.0f, 0.0f},
    {1, 1, 0, 0, 0.6f, 0.8f, 0, 0, 255, 255, 1.0f, 1.0f},
    {0, 1, 0.5f, 0, 0.6f, 0.8f, 10, 20, 30, 0, 0.25f, 0.75f},
};
const std::vector<std::array<int, 3>> kPlyFaces = {{0, 1, 2}, {0, 2, 3}};

void expectPlyContents(const Mesh& mesh, bool withNormals) {
  ASSERT_EQ(mesh.triangleCount(), kPlyFaces.size());
  for (std::size_t f = 0; f < kPlyFaces.size(); ++f) {
    for (int corner = 0; corner < 3; ++corner) {
      SCOPED_TRACE("face " + std::to_string(f) + " corner " + std::to_string(corner));
      const PlyVertex& w = kPlyVertices[kPlyFaces[f][corner]];
      const Vertex& r = mesh.vertices.at(mesh.indices[3 * f + corner]);
      EXPECT_EQ(r.position, glm::vec3(w.x, w.y, w.z));
      if (withNormals) {
        EXPECT_EQ(r.normal, glm::vec3(w.nx, w.ny, w.nz));
      }
      EXPECT_EQ(r.color, glm::vec4(w.r, w.g, w.b, w.a) / 255.0f);
      EXPECT_EQ(r.uv, glm::vec2(w.u, w.v));  // as written: not flipped
    }
  }
}

TEST(MeshImport, BinaryPlyWithSt) {
  const auto file = writePly("st.ply", kPlyVertices, kPlyFaces, true, "s", "t");
  const Mesh mesh = importMesh(file);
  expectPlyContents(mesh, true);
  EXPECT_EQ(mesh.vertices.at(mesh.indices[0]).color, glm::vec4(1, 0, 0, 1));  // 255 -> 1.0
}

TEST(MeshImport, BinaryPlyWithTextureUv) {
  const auto file = writePly("uv.ply", kPlyVertices, kPlyFaces, true, "texture_u", "texture_v");
  expectPlyContents(importMesh(file), true);
}

TEST(MeshImport, MissingNormalsBecomeFlat) {
  const auto file = writePly("flat.ply", kPlyVertices, kPlyFaces, false, "s", "t");
  const Mesh mesh = importMesh(file);
  expectPlyContents(mesh, false);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
    const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
    const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int corner = 0; corner < 3; ++corner) {
      const glm::vec3 n = mesh.vertices[mesh.indices[3 * t + corner]].normal;
      EXPECT_NEAR(glm::distance(n, face), 0.0f, 1e-6f) << "triangle " << t;
    }
  }
}

TEST(MeshImport, ErrorsNameTheFile) {
  try {
    importMesh("no/such/model.ply");
    FAIL() << "expected an AssetError";
  } catch (const AssetError& error) {
    EXPECT_EQ(std::string(error.what()), "no/such/model.ply: no such model file");
  }
}

std::string importError(const std::string& name, const std::string& contents) {
  const auto file = std::filesystem::temp_directory_path() / "truelight_ply_test" / name;
  std::ofstream(file, std::ios::binary) << contents;
  try {
    importMesh(file);
  } catch (const AssetError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.starts_with(file.string() + ": ")) << message;
    return message;
  }
  return "";
}

// Files that make assimp 5.2 loop forever (the first) and crash (the second) are refused
// (ply_hostile_test.cpp has the rest).
TEST(MeshImport, MalformedPlyFilesAreRefused) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(importError("noend.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 9\n")
                .find("no end_header line"),
            std::string::npos);
  EXPECT_NE(importError("truncated.ply", header + std::string(20, '\0')).find("truncated"),
            std::string::npos);
  std::string badIndex = header + std::string(36, '\0') + '\3';
  for (const std::int32_t index : {0, 1, 7}) {
    badIndex.append(reinterpret_cast<const char*>(&index), sizeof(index));
  }
  EXPECT_NE(importError("badindex.ply", badIndex).find("vertex index 7 is outside [0, 3)"),
            std::string::npos);
  EXPECT_FALSE(importError("garbage.obj", "this is not a model").empty());
}

}  // namespace
}  // namespace truelight::scenes
