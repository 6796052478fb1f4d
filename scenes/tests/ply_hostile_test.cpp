// Hostile PLY files, as a stranger's upload can be: truncated, with indices out of range,
// lying counts, unknown types, garbage, another format under a .ply name. Each is refused with
// an AssetError naming the file and where the problem is; none may crash or be drawn.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "test_files.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

using test_files::put;
using test_files::TempFolder;

const std::string kAsciiHeader = test_files::asciiTriangleHeader();
const std::string kAsciiVertices = test_files::kAsciiTriangleVertices;

std::string asciiTriangle(const std::string& face) {
  return test_files::asciiTrianglePly(1, face);
}

std::string asciiWithHeader(const std::string& headerLines, const std::string& body) {
  return "ply\nformat ascii 1.0\n" + headerLines + "end_header\n" + body;
}

const std::string kBinaryHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\n"
    "property list uchar int vertex_indices\nend_header\n";

std::string binaryTriangle(std::int32_t a, std::int32_t b, std::int32_t c) {
  std::string bytes = kBinaryHeader;
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(bytes, v);
  put(bytes, std::uint8_t{3});
  for (const std::int32_t index : {a, b, c}) put(bytes, index);
  return bytes;
}

struct HostileCase {
  const char* name;
  const char* fileName;
  std::string bytes;
  const char* expected;  // a part of the message after "FILE: "
};

std::vector<HostileCase> hostileCases() {
  std::string nanVertex = kBinaryHeader;
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(nanVertex, v);
  std::memcpy(nanVertex.data() + kBinaryHeader.size() + 4, "\x00\x00\xc0\x7f", 4);
  put(nanVertex, std::uint8_t{3});
  for (const std::int32_t index : {0, 1, 2}) put(nanVertex, index);
  std::string hugeList = kBinaryHeader.substr(0, kBinaryHeader.find("property list")) +
                         "property list uint int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) put(hugeList, 0.0f);
  put(hugeList, std::uint32_t{0xffffffffu});
  std::string bigEndianLie = binaryTriangle(0, 1, 2);
  bigEndianLie.replace(bigEndianLie.find("binary_little_endian"), 20, "binary_big_endian");
  return {
      {"AsciiIndexMinusOne", "a.ply", asciiTriangle("3 0 1 -1\n"),
       "line 13 (face 0 of 1, counting from 0): vertex index -1 is outside [0, 3)"},
      {"AsciiIndexHuge", "a.ply", asciiTriangle("3 0 1 100000000\n"),
       "vertex index 100000000 is outside [0, 3)"},
      {"AsciiIndexSeven", "a.ply", asciiTriangle("3 0 1 7\n"), "vertex index 7 is outside [0, 3)"},
      {"AsciiIndexEqualsCount", "a.ply", asciiTriangle("3 0 1 3\n"),
       "vertex index 3 is outside [0, 3)"},
      {"AsciiIndexBeyondInt", "a.ply", asciiTriangle("3 0 1 99999999999\n"),
       "\"99999999999\" is not a valid int"},
      {"AsciiIndexFraction", "a.ply", asciiTriangle("3 0 1 1.5\n"), "\"1.5\" is not a valid int"},
      {"AsciiIndexGarbage", "a.ply", asciiTriangle("3 0 1 two\n"), "\"two\" is not a valid int"},
      {"AsciiListCountOverUchar", "a.ply", asciiTriangle("300 0 1 2\n"),
       "\"300\" is not a valid uchar"},
      {"AsciiListCountNegative", "a.ply", asciiTriangle("-3 0 1 2\n"),
       "\"-3\" is not a valid uchar"},
      {"AsciiShortList", "a.ply", asciiTriangle("3 0 1\n"), "the line ends before"},
      {"AsciiLongList", "a.ply", asciiTriangle("3 0 1 2 0\n"), "holds more values"},
      {"AsciiNanPosition", "a.ply", kAsciiHeader + "nan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "line 10 (vertex 0 of 3, counting from 0): x is nan"},
      {"AsciiInfinitePosition", "a.ply", kAsciiHeader + "0 -inf 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "y is -inf"},
      {"AsciiPositionBeyondFloat", "a.ply", kAsciiHeader + "0 0 1e300\n1 0 0\n0 1 0\n3 0 1 2\n",
       "z is 1e+300; values must be finite floats"},
      {"AsciiPositionOutOfDouble", "a.ply", kAsciiHeader + "0 0 1e999\n1 0 0\n0 1 0\n3 0 1 2\n",
       "\"1e999\" is not a number"},
      {"AsciiPositionGarbage", "a.ply", kAsciiHeader + "0 0 0x1p3\n1 0 0\n0 1 0\n3 0 1 2\n",
       "\"0x1p3\" is not a number"},
      {"AsciiTruncatedVertices", "a.ply", kAsciiHeader + "0 0 0\n1 0 0\n", "(a truncated file?)"},
      {"AsciiTruncatedInsideLine", "a.ply", kAsciiHeader + "0.5 0.5 0.5\n1 0 0\n0 1",
       "line 12 (vertex 2 of 3, counting from 0): the line ends before"},
      {"AsciiNoFaceLine", "a.ply", kAsciiHeader + kAsciiVertices, "face 0 of 1"},
      {"AsciiDataAfterLastElement", "a.ply", asciiTriangle("3 0 1 2\n3 0 1 2\n"),
       "line 14: \"3 0 1 2\" follows the last element"},
      {"AsciiHugeVertexCount", "a.ply",
       asciiWithHeader("element vertex 1000000000000\nproperty float x\nproperty float y\n"
                       "property float z\n",
                       kAsciiVertices),
       "1000000000000 \"vertex\" items need at least 6 bytes each"},
      {"AsciiHugeFaceCount", "a.ply",
       kAsciiHeader.substr(0, kAsciiHeader.find("element face")) +
           "element face 18446744073709551615\nproperty list uchar int vertex_indices\n"
           "end_header\n" +
           kAsciiVertices + "3 0 1 2\n",
       "18446744073709551615 \"face\" items need at least 2 bytes each"},
      {"CountBeyond64Bits", "a.ply",
       asciiWithHeader("element vertex 99999999999999999999999\nproperty float x\n", "0\n"),
       "header line 3: element \"vertex\": the count \"99999999999999999999999\" is not"},
      {"NegativeCount", "a.ply", asciiWithHeader("element vertex -3\nproperty float x\n", ""),
       "the count \"-3\" is not a non-negative integer"},
      {"FaceOfThousandCorners", "a.ply",
       kAsciiHeader.substr(0, kAsciiHeader.find("property list")) +
           "property list int int vertex_indices\nend_header\n" + kAsciiVertices + "1000" +
           [] {
             std::string corners;
             for (int i = 0; i < 1000; ++i) corners += " " + std::to_string(i % 3);
             return corners;
           }() +
           "\n",
       "a face of 1000 corners; at most 256"},
      {"OnlyEdges", "a.ply", asciiTriangle("2 0 1\n"), "the model has no triangles"},
      {"NoEndHeader", "a.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 9\n",
       "no end_header line"},
      {"HeaderOfComments", "a.ply",
       "ply\nformat ascii 1.0\n" +
           [] {
             std::string comments;
             while (comments.size() < 70000) comments += "comment padding padding padding\n";
             return comments;
           }() +
           "end_header\n",
       "no end_header line in the first 64 KiB"},
      {"UnknownFormat", "a.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "header line 2: unknown format \"binary_middle_endian\""},
      {"UnknownVersion", "a.ply", "ply\nformat ascii 2.0\nend_header\n",
       "unsupported PLY version \"2.0\""},
      {"NoFormat", "a.ply", "ply\nelement vertex 1\nproperty float x\nend_header\n0\n",
       "an element before the format line"},
      {"TwoFormats", "a.ply", "ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n",
       "a second format line"},
      {"UnknownType", "a.ply", asciiWithHeader("element vertex 1\nproperty flaot x\n", "0\n"),
       "header line 4: unknown type \"flaot\""},
      {"PropertyBeforeElement", "a.ply", asciiWithHeader("property float x\n", ""),
       "a property before any element"},
      {"FloatListCount", "a.ply",
       asciiWithHeader("element face 1\nproperty list float int vertex_indices\n", "3 0 1 2\n"),
       "a list's count type must be an integer type"},
      {"FloatIndices", "a.ply",
       kAsciiHeader.substr(0, kAsciiHeader.find("property list")) +
           "property list uchar float vertex_indices\nend_header\n" + kAsciiVertices + "3 0 1 2\n",
       "must be a list of integers"},
      {"FaceWithoutIndices", "a.ply",
       kAsciiHeader.substr(0, kAsciiHeader.find("property list")) +
           "property list uchar int corners\nend_header\n" + kAsciiVertices + "3 0 1 2\n",
       "the face element has no vertex_indices list"},
      {"NoVertexElement", "a.ply",
       asciiWithHeader("element face 1\nproperty list uchar int vertex_indices\n", "3 0 1 2\n"),
       "the header declares no vertex element"},
      {"NoZ", "a.ply",
       asciiWithHeader("element vertex 1\nproperty float x\nproperty float y\n", "0 0\n"),
       "the vertex element has no property z"},
      {"HalfANormal", "a.ply",
       asciiWithHeader("element vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float nx\n",
                       "0 0 0 1\n"),
       "has some of nx, ny, nz but not all"},
      {"RedOnly", "a.ply",
       asciiWithHeader("element vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nproperty uchar red\n",
                       "0 0 0 1\n"),
       "has some of red, green, blue but not all"},
      {"SWithoutT", "a.ply",
       asciiWithHeader("element vertex 1\nproperty float x\nproperty float y\n"
                       "property float z\nproperty float s\n",
                       "0 0 0 1\n"),
       "has s but no t"},
      {"SignedColour", "a.ply",
       asciiWithHeader("element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                       "property char red\nproperty char green\nproperty char blue\n",
                       "0 0 0 1 1 1\n"),
       "colours must be uchar, ushort, uint, float or double"},
      {"NegativeColour", "a.ply",
       asciiWithHeader("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                       "property float red\nproperty float green\nproperty float blue\n"
                       "element face 1\nproperty list uchar int vertex_indices\n",
                       "0 0 0 1 1 1\n1 0 0 -1 1 1\n0 1 0 1 1 1\n3 0 1 2\n"),
       "red is negative"},
      {"PositionAsList", "a.ply",
       asciiWithHeader("element vertex 1\nproperty list uchar float x\nproperty float y\n"
                       "property float z\n",
                       "1 0 0 0\n"),
       "vertex property \"x\" is a list, not a number"},
      {"TwoVertexElements", "a.ply",
       asciiWithHeader("element vertex 0\nproperty float x\nelement vertex 0\n", ""),
       "a second element named \"vertex\""},
      {"TwoXProperties", "a.ply",
       asciiWithHeader("element vertex 0\nproperty float x\nproperty double x\n", ""),
       "a second property named \"x\""},
      {"ElementWithoutProperties", "a.ply", asciiWithHeader("element vertex 5\n", ""),
       "element \"vertex\" has no properties"},
      {"UnknownKeyword", "a.ply", asciiWithHeader("elemnt vertex 1\n", ""),
       "unknown header keyword \"elemnt\""},
      {"EscapeSequenceInHeader", "a.ply", asciiWithHeader("\x1b[2J\x1b[31mred\n", ""),
       "unknown header keyword \"\\x1b[2J\\x1b[31mred\""},
      {"NulInHeader", "a.ply", std::string("ply\nformat ascii 1.0\n\0\0\0\nend_header\n", 31),
       "unknown header keyword \"\\x00\\x00\\x00\""},
      {"EmptyFile", "a.ply", "", "not a PLY file"},
      {"JustPly", "a.ply", "ply", "not a PLY file"},
      {"PlyWithoutNewline", "a.ply", "plyformat ascii 1.0\n", "not a PLY file"},
      {"PngNamedPly", "a.ply", "\x89PNG\r\n\x1a\n\0\0\0\rIHDR",
       "not a PLY file: it starts with \"\\x89PNG\\x0d\\x0a\\x1a\\x0a"},
      {"ObjFile", "model.obj", "# Blender 4.1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
       "not a PLY file (a obj file?)"},
      {"GltfBinary", "model.bin", std::string("glTF\x02\0\0\0", 8), "(a binary glTF file)"},
      {"GltfText", "scene.gltf", "{\"asset\": {\"version\": \"2.0\"}}", "(a gltf file?)"},
      {"BinaryIndexMinusOne", "b.ply", binaryTriangle(0, 1, -1),
       "byte 214 (face 0 of 1, counting from 0): vertex index -1 is outside [0, 3)"},
      {"BinaryIndexSeven", "b.ply", binaryTriangle(7, 1, 2), "vertex index 7 is outside"},
      {"BinaryIndexIntMax", "b.ply", binaryTriangle(0, 2147483647, 2),
       "vertex index 2147483647 is outside"},
      {"BinaryNanPosition", "b.ply", nanVertex,
       "byte 173 (vertex 0 of 3, counting from 0): y is nan"},
      {"BinaryHugeList", "b.ply", hugeList, "a face of 4294967295 corners"},
      {"BinaryTrailingBytes", "b.ply", binaryTriangle(0, 1, 2) + "junk",
       "4 bytes follow the last element"},
      {"BinaryWrongEndianness", "b.ply", bigEndianLie, "is outside [0, 3)"},
      {"BinaryHugeVertexCount", "b.ply",
       "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
       "property float y\nproperty float z\nend_header\n" +
           std::string(64, '\0'),
       "4000000000 \"vertex\" items need at least 12 bytes each, but 64 bytes follow"},
  };
}

class HostilePly : public ::testing::TestWithParam<HostileCase> {};

TEST_P(HostilePly, IsRefusedSayingWhereAndWhy) {
  const TempFolder folder;
  const HostileCase& c = GetParam();
  const auto file = folder.write(c.fileName, c.bytes);
  try {
    const Mesh mesh = importMesh(file);
    FAIL() << "accepted, with " << mesh.triangleCount() << " triangles";
  } catch (const AssetError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.starts_with(file.string() + ": ")) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(PlyFiles, HostilePly, ::testing::ValuesIn(hostileCases()),
                         [](const ::testing::TestParamInfo<HostileCase>& entry) {
                           return std::string(entry.param.name);
                         });

// A truncated download: every prefix of a valid file is refused (or, cut inside the trailing
// newline of an ASCII file, still the whole model), never read past its end.
TEST(PlyFiles, EveryTruncationIsRefused) {
  const TempFolder folder;
  for (const std::string& whole : {binaryTriangle(0, 1, 2), asciiTriangle("3 0 1 2\n")}) {
    for (std::size_t length = 0; length < whole.size(); ++length) {
      const auto file = folder.write("cut.ply", whole.substr(0, length));
      try {
        const Mesh mesh = importMesh(file);
        EXPECT_EQ(length, whole.size() - 1) << "a prefix of " << length << " bytes was accepted";
        EXPECT_EQ(mesh.triangleCount(), 1u);
      } catch (const AssetError&) {
      }
    }
  }
}

// Seeded byte flips of valid files: each result loads or is refused with an AssetError.
TEST(PlyFiles, ByteFlipsOnlyThrowAssetErrors) {
  const TempFolder folder;
  std::mt19937 random(20240611u);
  for (const std::string& whole : {binaryTriangle(0, 1, 2), asciiTriangle("3 0 1 2\n")}) {
    for (int round = 0; round < 400; ++round) {
      std::string mutated = whole;
      for (int flip = 0; flip < 1 + static_cast<int>(random() % 3); ++flip) {
        mutated[random() % mutated.size()] = static_cast<char>(random() % 256);
      }
      const auto file = folder.write("flip.ply", mutated);
      try {
        importMesh(file);
      } catch (const AssetError&) {
      } catch (const std::exception& error) {
        ADD_FAILURE() << "round " << round << ": " << error.what();
      }
    }
  }
}

}  // namespace
}  // namespace truelight::scenes
