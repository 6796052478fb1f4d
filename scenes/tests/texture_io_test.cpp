// Image loading (exact texel values, channel expansion, row order, errors), the mip chain and
// cubemap faces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

std::filesystem::path tempDir() {
  const auto dir = std::filesystem::temp_directory_path() / "truelight_texture_test";
  std::filesystem::create_directories(dir);
  return dir;
}

template <typename T>
std::filesystem::path writeImage(const std::string& name, int width, int height, int channels,
                                 OIIO::TypeDesc type, const std::vector<T>& data) {
  const std::filesystem::path file = tempDir() / name;
  auto out = OIIO::ImageOutput::create(file.string());
  EXPECT_TRUE(out) << OIIO::geterror();
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // write the values as given
  EXPECT_TRUE(out->open(file.string(), spec)) << out->geterror();
  EXPECT_TRUE(out->write_image(type, data.data())) << out->geterror();
  out->close();
  return file;
}

std::string errorOf(const std::filesystem::path& file) {
  try {
    loadImage(file);
  } catch (const AssetError& error) {
    return error.what();
  }
  return "";
}

Image solidImage(int width, int height, const std::vector<float>& values) {
  Image image;
  image.width = width;
  image.height = height;
  image.texels = values;
  return image;
}

// OpenImageIO's uint8 -> float conversion, which the loader keeps.
float fromByte(int v) {
  return static_cast<float>(v) * (1.0f / 255.0f);
}

TEST(LoadImage, Rgba8PngIsLinearOver255) {
  // 3x2, row 0 on top; each texel's channels are distinct.
  std::vector<unsigned char> data;
  for (int i = 0; i < 3 * 2 * 4; ++i) data.push_back(static_cast<unsigned char>(i * 11));
  data[0] = 255;
  data[3] = 0;  // fully transparent: colour must still come back as stored
  const auto file = writeImage("rgba.png", 3, 2, 4, OIIO::TypeDesc::UINT8, data);
  const Image image = loadImage(file);
  ASSERT_EQ(image.width, 3);
  ASSERT_EQ(image.height, 2);
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(image.texels[i], fromByte(data[i])) << "channel " << i;
  }
  EXPECT_EQ(image.texel(0, 0), glm::vec4(1.0f, fromByte(11), fromByte(22), 0.0f));
  EXPECT_EQ(image.texel(2, 1).a, fromByte(23 * 11));  // last texel, bottom
}

TEST(LoadImage, GreyPngBecomesRgbWithOpaqueAlpha) {
  const std::vector<unsigned char> data = {0, 64, 128, 255};
  const Image image = loadImage(writeImage("grey.png", 2, 2, 1, OIIO::TypeDesc::UINT8, data));
  for (int i = 0; i < 4; ++i) {
    const glm::vec4 t = image.texel(i % 2, i / 2);
    const float grey = fromByte(data[i]);
    EXPECT_EQ(t, glm::vec4(grey, grey, grey, 1.0f));
  }
}

TEST(LoadImage, RgbPngGetsOpaqueAlpha) {
  const std::vector<unsigned char> data = {10, 20, 30, 40, 50, 60};
  const Image image = loadImage(writeImage("rgb.png", 2, 1, 3, OIIO::TypeDesc::UINT8, data));
  EXPECT_EQ(image.texel(1, 0), glm::vec4(fromByte(40), fromByte(50), fromByte(60), 1.0f));
}

// BMP stores its rows bottom-up; the image still comes back with row 0 on top.
TEST(LoadImage, BmpRowsComeBackTopToBottom) {
  const std::vector<unsigned char> data = {255, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 255};
  const Image image = loadImage(writeImage("rows.bmp", 2, 2, 3, OIIO::TypeDesc::UINT8, data));
  EXPECT_EQ(image.texel(0, 0), glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(image.texel(1, 1), glm::vec4(0, 0, 1, 1));
}

TEST(LoadImage, JpegLoadsAtItsSize) {
  const std::vector<unsigned char> data(5 * 3 * 3, 200);
  const Image image = loadImage(writeImage("photo.jpg", 5, 3, 3, OIIO::TypeDesc::UINT8, data));
  EXPECT_EQ(image.width, 5);
  EXPECT_EQ(image.height, 3);
  EXPECT_NEAR(image.texel(4, 2).g, 200.0f / 255.0f, 3.0f / 255.0f);  // lossy
  EXPECT_EQ(image.texel(4, 2).a, 1.0f);
}

TEST(LoadImage, FloatExrKeepsItsValues) {
  const std::vector<float> data = {0.1f, 2.5f, -1.0f, 0.5f, 1e-3f, 7.0f, 0.0f, 1.0f};
  const Image image = loadImage(writeImage("values.exr", 1, 2, 4, OIIO::TypeDesc::FLOAT, data));
  ASSERT_EQ(image.width, 1);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.texels, data);
}

TEST(LoadImage, ErrorsNameTheFile) {
  const auto missing = tempDir() / "missing.png";
  EXPECT_EQ(errorOf(missing), missing.string() + ": no such image file");
  const auto garbage = tempDir() / "garbage.png";
  std::ofstream(garbage) << "not a png";
  const std::string message = errorOf(garbage);
  EXPECT_TRUE(message.starts_with(garbage.string() + ": not a PNG, JPEG, BMP or EXR image"))
      << message;
}

TEST(MipChain, SizesHalveWithFloorDownToOne) {
  const auto sizes = [](int w, int h) {
    std::vector<std::pair<int, int>> result;
    for (const Image& level : buildMipChain(solidImage(w, h, std::vector<float>(w * h * 4, 1))))
      result.emplace_back(level.width, level.height);
    return result;
  };
  using Sizes = std::vector<std::pair<int, int>>;
  EXPECT_EQ(sizes(5, 3), (Sizes{{5, 3}, {2, 1}, {1, 1}}));
  EXPECT_EQ(sizes(4, 4), (Sizes{{4, 4}, {2, 2}, {1, 1}}));
  EXPECT_EQ(sizes(1, 4), (Sizes{{1, 4}, {1, 2}, {1, 1}}));
  EXPECT_EQ(sizes(8, 1), (Sizes{{8, 1}, {4, 1}, {2, 1}, {1, 1}}));
  EXPECT_EQ(sizes(1, 1), (Sizes{{1, 1}}));
}

TEST(MipChain, AveragesTheBlockUnderEachTexelAndDropsOddEdges) {
  // 5x3 grey image with texel (x, y) = 10 y + x in every channel.
  std::vector<float> values;
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 5; ++x) values.insert(values.end(), 4, static_cast<float>(10 * y + x));
  }
  const auto chain = buildMipChain(solidImage(5, 3, values));
  ASSERT_EQ(chain.size(), 3u);
  // Level 1 (2x1): the 2x2 blocks at x = 0..1 and 2..3, rows 0..1; column 4 and row 2 dropped.
  EXPECT_EQ(chain[1].texel(0, 0), glm::vec4((0 + 1 + 10 + 11) / 4.0f));
  EXPECT_EQ(chain[1].texel(1, 0), glm::vec4((2 + 3 + 12 + 13) / 4.0f));
  // Level 2 (1x1) from 2x1: a 2x1 block.
  EXPECT_EQ(chain[2].texel(0, 0), glm::vec4((5.5f + 7.5f) / 2.0f));
}

TEST(MipChain, OneWideLevelsAverageOneByTwo) {
  const auto chain = buildMipChain(solidImage(1, 2, {0, 0, 0, 0, 1, 2, 3, 4}));
  ASSERT_EQ(chain.size(), 2u);
  EXPECT_EQ(chain[1].texel(0, 0), glm::vec4(0.5f, 1.0f, 1.5f, 2.0f));
}

TEST(Cubemap, SixSquareFacesInGlOrder) {
  std::array<std::filesystem::path, 6> files;
  for (int i = 0; i < 6; ++i) {
    files[i] = writeImage("face" + std::to_string(i) + ".png", 2, 2, 1, OIIO::TypeDesc::UINT8,
                          std::vector<unsigned char>(4, static_cast<unsigned char>(i * 40)));
  }
  const auto faces = loadCubemapFaces(files);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(faces[i].texel(1, 1).r, fromByte(i * 40));
}

TEST(Cubemap, RefusesNonSquareAndMismatchedFaces) {
  std::array<std::filesystem::path, 6> files;
  for (int i = 0; i < 6; ++i) {
    files[i] = writeImage("cube" + std::to_string(i) + ".png", 2, 2, 1, OIIO::TypeDesc::UINT8,
                          std::vector<unsigned char>(4, 0));
  }
  files[3] =
      writeImage("wide.png", 4, 2, 1, OIIO::TypeDesc::UINT8, std::vector<unsigned char>(8, 0));
  try {
    loadCubemapFaces(files);
    FAIL() << "expected an AssetError";
  } catch (const AssetError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("wide.png: cubemap face -y is 4x2; cubemap faces "
                        "must be square"),
              std::string::npos)
        << error.what();
  }
  files[3] =
      writeImage("big.png", 4, 4, 1, OIIO::TypeDesc::UINT8, std::vector<unsigned char>(16, 0));
  try {
    loadCubemapFaces(files);
    FAIL() << "expected an AssetError";
  } catch (const AssetError& error) {
    EXPECT_NE(std::string(error.what()).find("all six faces must be one size"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace truelight::scenes
