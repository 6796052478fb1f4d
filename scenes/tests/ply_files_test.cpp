// PLY files as users make them: Blender's layouts (binary little endian, uchar colours red green
// blue alpha, s t before or after the colours, with and without normals), ASCII and big-endian
// copies, quads, concave polygons and the extra elements other exporters write.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "test_files.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

using test_files::put;
using test_files::putBigEndian;
using test_files::TempFolder;

struct CubeVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  std::array<std::uint8_t, 4> color;
};

// Blender's default cube as its PLY exporter writes it: 24 vertices (4 a face, the face's
// normal), 6 quads wound counter-clockwise seen from outside.
struct Cube {
  std::vector<CubeVertex> vertices;
  std::vector<std::array<std::uint32_t, 4>> quads;
};

Cube blenderCube() {
  Cube cube;
  for (int axis = 0; axis < 3; ++axis) {
    for (const float sign : {1.0f, -1.0f}) {
      glm::vec3 normal(0.0f);
      normal[axis] = sign;
      glm::vec3 u(0.0f);
      glm::vec3 v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0.0f) std::swap(u, v);  // keeps u x v = normal
      const auto base = static_cast<std::uint32_t>(cube.vertices.size());
      const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int c = 0; c < 4; ++c) {
        const auto shade = static_cast<std::uint8_t>(40 * axis + (sign > 0 ? 10 : 20) + c);
        cube.vertices.push_back({normal + corners[c].x * u + corners[c].y * v,
                                 normal,
                                 (corners[c] + 1.0f) * 0.25f + glm::vec2(0.125f * axis, 0.5f),
                                 {shade, static_cast<std::uint8_t>(255 - shade), 7, 255}});
      }
      cube.quads.push_back({base, base + 1, base + 2, base + 3});
    }
  }
  return cube;
}

enum class Encoding { BinaryLittle, BinaryBig, Ascii };

struct Layout {
  Encoding encoding = Encoding::BinaryLittle;
  bool normals = true;
  bool uvBeforeColors = true;
};

std::string header(const Cube& cube, const Layout& layout) {
  const char* format = layout.encoding == Encoding::Ascii       ? "ascii"
                       : layout.encoding == Encoding::BinaryBig ? "binary_big_endian"
                                                                : "binary_little_endian";
  std::string text = std::string("ply\nformat ") + format +
                     " 1.0\ncomment Created in Blender version 4.1.1\nelement vertex " +
                     std::to_string(cube.vertices.size()) +
                     "\nproperty float x\nproperty float y\nproperty float z\n";
  if (layout.normals) text += "property float nx\nproperty float ny\nproperty float nz\n";
  const std::string uv = "property float s\nproperty float t\n";
  const std::string colors =
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  text += layout.uvBeforeColors ? uv + colors : colors + uv;
  return text + "element face " + std::to_string(cube.quads.size()) +
         "\nproperty list uchar uint vertex_indices\nend_header\n";
}

std::string plyFile(const Cube& cube, const Layout& layout) {
  std::string bytes = header(cube, layout);
  const auto number = [&](auto value) {
    if (layout.encoding == Encoding::Ascii) {
      char text[32];
      if constexpr (std::is_floating_point_v<decltype(value)>) {
        std::snprintf(text, sizeof(text), "%f ", static_cast<double>(value));
      } else {
        std::snprintf(text, sizeof(text), "%u ", static_cast<unsigned>(value));
      }
      bytes += text;
    } else if (layout.encoding == Encoding::BinaryBig) {
      putBigEndian(bytes, value);
    } else {
      put(bytes, value);
    }
  };
  const auto endLine = [&] {
    if (layout.encoding == Encoding::Ascii) bytes.back() = '\n';
  };
  for (const CubeVertex& v : cube.vertices) {
    for (int i = 0; i < 3; ++i) number(v.position[i]);
    if (layout.normals) {
      for (int i = 0; i < 3; ++i) number(v.normal[i]);
    }
    const auto uv = [&] { number(v.uv.x), number(v.uv.y); };
    const auto colors = [&] {
      for (const std::uint8_t c : v.color) number(c);
    };
    if (layout.uvBeforeColors) {
      uv(), colors();
    } else {
      colors(), uv();
    }
    endLine();
  }
  for (const auto& quad : cube.quads) {
    number(std::uint8_t{4});
    for (const std::uint32_t index : quad) number(index);
    endLine();
  }
  return bytes;
}

// Every triangle is one half of a cube face: its corners are that face's vertices (position,
// normal, colour, uv as written), it winds like the face, and the halves cover the face.
void expectCube(const Mesh& mesh, const Cube& cube, bool normals) {
  ASSERT_EQ(mesh.triangleCount(), 12u);
  double area = 0.0;
  for (std::size_t t = 0; t < 12; ++t) {
    const Vertex* corner[3];
    for (int c = 0; c < 3; ++c) corner[c] = &mesh.vertices.at(mesh.indices.at(3 * t + c));
    const glm::vec3 cross = glm::cross(corner[1]->position - corner[0]->position,
                                       corner[2]->position - corner[0]->position);
    area += 0.5 * glm::length(cross);
    for (int c = 0; c < 3; ++c) {
      SCOPED_TRACE("triangle " + std::to_string(t) + " corner " + std::to_string(c));
      const auto match =
          std::find_if(cube.vertices.begin(), cube.vertices.end(), [&](const CubeVertex& v) {
            return v.position == corner[c]->position && v.uv == corner[c]->uv;
          });
      ASSERT_NE(match, cube.vertices.end());
      EXPECT_EQ(
          corner[c]->color,
          glm::vec4(match->color[0], match->color[1], match->color[2], match->color[3]) / 255.0f);
      EXPECT_GT(glm::dot(cross, match->normal), 0.0f) << "wound against its face";
      if (normals) {
        EXPECT_EQ(corner[c]->normal, match->normal);
      } else {
        EXPECT_EQ(corner[c]->normal, glm::normalize(cross));
      }
    }
  }
  EXPECT_NEAR(area, 24.0, 1e-5);
}

class BlenderLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(BlenderLayouts, ReadAsWritten) {
  const TempFolder folder;
  const Cube cube = blenderCube();
  const auto file = folder.write("cube.ply", plyFile(cube, GetParam()));
  expectCube(importMesh(file), cube, GetParam().normals);
}

INSTANTIATE_TEST_SUITE_P(PlyFiles, BlenderLayouts,
                         ::testing::Values(Layout{Encoding::BinaryLittle, true, true},
                                           Layout{Encoding::BinaryLittle, true, false},
                                           Layout{Encoding::BinaryLittle, false, true},
                                           Layout{Encoding::BinaryLittle, false, false},
                                           Layout{Encoding::BinaryBig, true, true},
                                           Layout{Encoding::Ascii, true, true},
                                           Layout{Encoding::Ascii, false, false}),
                         [](const ::testing::TestParamInfo<Layout>& entry) {
                           const Layout& l = entry.param;
                           const char* encoding = l.encoding == Encoding::Ascii ? "Ascii"
                                                  : l.encoding == Encoding::BinaryBig
                                                      ? "BigEndian"
                                                      : "LittleEndian";
                           return std::string(encoding) + (l.normals ? "Normals" : "Flat") +
                                  (l.uvBeforeColors ? "UvFirst" : "ColorsFirst");
                         });

// Windows line ends, comments, obj_info, an edge element and a per-face property, as other
// exporters write them; values on a line may be separated by several spaces or tabs.
TEST(PlyFiles, ToleratesWhatOtherExportersWrite) {
  const TempFolder folder;
  const auto file = folder.write(
      "meshlab.ply",
      "ply\r\nformat ascii 1.0\r\ncomment VCGLIB generated\r\nobj_info hello\r\n"
      "element vertex 4\r\nproperty double x\r\nproperty double y\r\nproperty double z\r\n"
      "property float quality\r\nelement face 1\r\nproperty list int int vertex_index\r\n"
      "property uchar flags\r\nelement edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\n"
      "end_header\r\n0 0 0 1\r\n1 0 0  1\r\n1\t1 0 1\r\n0 1 0 1\r\n4 0 1 2 3 9\r\n0 1\r\n\r\n");
  const Mesh mesh = importMesh(file);
  EXPECT_EQ(mesh.triangleCount(), 2u);
  EXPECT_EQ(mesh.vertices.at(0).color, glm::vec4(1.0f));  // white where the file has none
  EXPECT_EQ(mesh.vertices.at(0).uv, glm::vec2(0.0f));
}

// A concave quad (a dart) and an L-shaped hexagon: every triangle winds like the polygon and
// together they cover exactly its area (a fan from corner 0 would fold a triangle over).
TEST(PlyFiles, ConcavePolygonsAreCoveredExactly) {
  const TempFolder folder;
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 10\nproperty float x\nproperty float y\n"
      "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n2 1 0\n4 0 0\n2 3 0\n"
      "12 1 0\n11 1 0\n11 2 0\n10 2 0\n10 0 0\n12 0 0\n"
      "4 0 1 2 3\n6 4 5 6 7 8 9\n";
  const Mesh mesh = importMesh(folder.write("concave.ply", text));
  ASSERT_EQ(mesh.triangleCount(), 2u + 4u);
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position;
    const glm::vec3 b = mesh.vertices[mesh.indices[3 * t + 1]].position;
    const glm::vec3 c = mesh.vertices[mesh.indices[3 * t + 2]].position;
    const float z = glm::cross(b - a, c - a).z;
    EXPECT_GT(z, 0.0f) << "triangle " << t << " is folded over";
    area += 0.5 * z;
  }
  EXPECT_NEAR(area, 4.0 + 3.0, 1e-6);  // the dart and the L
}

TEST(PlyFiles, LastLineNeedsNoNewline) {
  const TempFolder folder;
  const Mesh mesh =
      importMesh(folder.write("short.ply", test_files::asciiTrianglePly(1, "3 0 1 2", "uchar")));
  EXPECT_EQ(mesh.triangleCount(), 1u);
}

TEST(PlyFiles, PointsAndEdgesAmongFacesAreLeftOut) {
  const TempFolder folder;
  const Mesh mesh = importMesh(
      folder.write("mixed.ply", test_files::asciiTrianglePly(3, "1 0\n2 0 1\n3 0 1 2\n")));
  EXPECT_EQ(mesh.triangleCount(), 1u);
}

// 16-bit and float colours are scaled and taken as written.
TEST(PlyFiles, ColourTypes) {
  const TempFolder folder;
  const Mesh mesh = importMesh(folder.write(
      "colours.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty ushort red\nproperty ushort green\nproperty ushort blue\n"
      "property float alpha\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 65535 0 32768 0.25\n1 0 0 0 0 0 1\n0 1 0 0 0 0 1\n3 0 1 2\n"));
  EXPECT_EQ(mesh.vertices.at(0).color, glm::vec4(1.0f, 0.0f, 32768.0f / 65535.0f, 0.25f));
}

}  // namespace
}  // namespace truelight::scenes
