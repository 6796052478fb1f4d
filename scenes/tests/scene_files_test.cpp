// loadScene with real files beside the scene: images (with their mip chain), a cubemap and a PLY
// model, and the errors when one of them is missing.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes {
namespace {

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / "truelight_scene_files_test";
    std::filesystem::create_directories(dir_ / "tex");
    writeGrey(dir_ / "tex/checker.png", 8, 4);
    for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"}) {
      writeGrey(dir_ / "tex" / (std::string(face) + ".png"), 2, 2);
    }
    writeTriangle(dir_ / "tri.ply");
  }

  static void writeGrey(const std::filesystem::path& file, int width, int height) {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    const std::vector<unsigned char> data(static_cast<std::size_t>(width) * height, 128);
    ASSERT_TRUE(out->open(file.string(), OIIO::ImageSpec(width, height, 1, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, data.data()));
    out->close();
  }

  static void writeTriangle(const std::filesystem::path& file) {
    std::ofstream out(file, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
           "property float y\nproperty float z\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n";
    const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    out.write(reinterpret_cast<const char*>(positions), sizeof(positions));
    const std::uint8_t count = 3;
    const std::int32_t indices[] = {0, 1, 2};
    out.write(reinterpret_cast<const char*>(&count), 1);
    out.write(reinterpret_cast<const char*>(indices), sizeof(indices));
  }

  std::filesystem::path writeScene(const std::string& textureFile) {
    const std::filesystem::path file = dir_ / "scene.json";
    std::ofstream(file) << R"({"format": "truelight-scene/1", "name": "files",
      "meshes": {"tri": {"file": "tri.ply"}},
      "textures": {"checker": {"file": ")"
                        << textureFile << R"(", "mipmaps": true}},
      "cubemaps": {"sky": {"faces": {"+x": "tex/px.png", "-x": "tex/nx.png", "+y": "tex/py.png",
                                     "-y": "tex/ny.png", "+z": "tex/pz.png", "-z": "tex/nz.png"}}},
      "materials": {"m": {}},
      "objects": {"tri": {"mesh": "tri", "material": "m", "texture": "checker"}},
      "lights": {}, "skybox": "sky", "cameras": {"c": {"position": [0, 0, 3]}}})";
    return file;
  }

  std::filesystem::path dir_;
};

TEST_F(SceneFiles, LoadsImagesCubemapAndModel) {
  const Scene scene = loadScene(writeScene("tex/checker.png"));
  ASSERT_EQ(scene.textures.size(), 1u);
  const auto& levels = scene.textures[0].levels;
  ASSERT_EQ(levels.size(), 4u);  // 8x4, 4x2, 2x1, 1x1
  EXPECT_EQ(levels[3].width, 1);
  EXPECT_EQ(levels[0].texel(7, 3), glm::vec4(128.0f * (1.0f / 255.0f), 128.0f * (1.0f / 255.0f),
                                             128.0f * (1.0f / 255.0f), 1.0f));
  EXPECT_EQ(scene.cubemaps[0].faces[5].width, 2);
  ASSERT_EQ(scene.meshes[0].triangleCount(), 1u);
  EXPECT_EQ(scene.meshes[0].vertices.size(), 3u);
  EXPECT_EQ(scene.meshes[0].vertices[0].normal, glm::vec3(0, 0, 1));  // flat: none in the file
}

TEST_F(SceneFiles, MissingImageIsReportedAtItsKey) {
  const std::filesystem::path file = writeScene("tex/nothere.png");
  try {
    loadScene(file);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()),
              file.string() + ": /textures/checker/file: " + (dir_ / "tex/nothere.png").string() +
                  ": no such image file");
  }
}

}  // namespace
}  // namespace truelight::scenes
