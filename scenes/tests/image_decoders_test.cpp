// The project's decoders (PNG, JPEG, BMP, EXR) read every variant that users' tools write, and
// give the texels OpenImageIO gives, bit for bit (the values both renderers were built on).
#include <gtest/gtest.h>

#include <png.h>

#include <random>

#include "image_writers.hpp"
#include "test_files.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

using image_writers::PngRecipe;
using image_writers::readWithOiio;
using image_writers::writePng;
using image_writers::writeWithOiio;
using test_files::TempFolder;

template <typename T>
std::vector<T> noise(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<T> values(count);
  for (T& v : values) {
    if constexpr (std::is_floating_point_v<T>) {
      v = static_cast<T>(std::uniform_real_distribution<double>(-2.0, 5.0)(random));
    } else {
      v = static_cast<T>(random());
    }
  }
  return values;
}

void expectSameAsOiio(const std::filesystem::path& file) {
  int width = 0;
  int height = 0;
  const std::vector<float> expected = readWithOiio(file, width, height);
  const Image image = loadImage(file);
  ASSERT_EQ(image.width, width);
  ASSERT_EQ(image.height, height);
  ASSERT_EQ(image.texels.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    ASSERT_EQ(image.texels[i], expected[i])
        << "texel (" << (i / 4) % width << ", " << (i / 4) / width << ") channel " << i % 4;
  }
}

struct OiioCase {
  const char* name;
  const char* extension;
  int channels;
  OIIO::TypeDesc type;
  std::vector<std::pair<std::string, std::string>> attributes;
  int tile = 0;
  std::vector<std::string> channelNames = {};
};

class WrittenByOiio : public ::testing::TestWithParam<OiioCase> {};

TEST_P(WrittenByOiio, ReadsAsOiioReadsIt) {
  const OiioCase& c = GetParam();
  const TempFolder folder;
  const auto file = folder / (std::string(c.name) + c.extension);
  const int width = 13;
  const int height = 7;
  const std::size_t count = static_cast<std::size_t>(width) * height * c.channels;
  if (c.type == OIIO::TypeDesc::UINT8) {
    writeWithOiio(file, width, height, c.channels, c.type, noise<std::uint8_t>(count, 1),
                  c.attributes, c.tile);
  } else if (c.type == OIIO::TypeDesc::UINT16) {
    writeWithOiio(file, width, height, c.channels, c.type, noise<std::uint16_t>(count, 2),
                  c.attributes, c.tile);
  } else {
    writeWithOiio(file, width, height, c.channels, c.type, noise<float>(count, 3), c.attributes,
                  c.tile, c.channelNames);
  }
  expectSameAsOiio(file);
}

INSTANTIATE_TEST_SUITE_P(
    ImageDecoders, WrittenByOiio,
    ::testing::Values(
        OiioCase{"PngGrey", ".png", 1, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"PngGreyAlpha", ".png", 2, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"PngRgb", ".png", 3, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"PngRgba", ".png", 4, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"PngGrey16", ".png", 1, OIIO::TypeDesc::UINT16, {}},
        OiioCase{"PngRgb16", ".png", 3, OIIO::TypeDesc::UINT16, {}},
        OiioCase{"PngRgba16", ".png", 4, OIIO::TypeDesc::UINT16, {}},
        OiioCase{"JpegRgb", ".jpg", 3, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"JpegGrey", ".jpg", 1, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"JpegQuality100", ".jpg", 3, OIIO::TypeDesc::UINT8, {{"Compression", "jpeg:100"}}},
        OiioCase{"JpegProgressive", ".jpg", 3, OIIO::TypeDesc::UINT8, {{"jpeg:progressive", "1"}}},
        OiioCase{"BmpRgb", ".bmp", 3, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"BmpRgba", ".bmp", 4, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"BmpGrey", ".bmp", 1, OIIO::TypeDesc::UINT8, {}},
        OiioCase{"ExrFloatRgba", ".exr", 4, OIIO::TypeDesc::FLOAT, {}},
        OiioCase{"ExrFloatRgb", ".exr", 3, OIIO::TypeDesc::FLOAT, {}},
        OiioCase{"ExrFloatY", ".exr", 1, OIIO::TypeDesc::FLOAT, {}},
        OiioCase{"ExrFloatYa", ".exr", 2, OIIO::TypeDesc::FLOAT, {}, 0, {"Y", "A"}},
        OiioCase{"ExrOneChannelNamedR", ".exr", 1, OIIO::TypeDesc::HALF, {}, 0, {"R"}},
        OiioCase{"ExrHalfRgba", ".exr", 4, OIIO::TypeDesc::HALF, {}},
        OiioCase{"ExrPiz", ".exr", 3, OIIO::TypeDesc::FLOAT, {{"compression", "piz"}}},
        OiioCase{"ExrNone", ".exr", 4, OIIO::TypeDesc::FLOAT, {{"compression", "none"}}},
        OiioCase{"ExrTiled", ".exr", 4, OIIO::TypeDesc::FLOAT, {}, 4}),
    [](const ::testing::TestParamInfo<OiioCase>& entry) { return std::string(entry.param.name); });

// Packed PNG rows: `bits` a sample, values from `samples` in order.
std::vector<std::uint8_t> packRows(int width, int height, int samplesPerPixel, int bits,
                                   unsigned seed, int maxValue) {
  std::mt19937 random(seed);
  const std::size_t rowBytes = (static_cast<std::size_t>(width) * samplesPerPixel * bits + 7) / 8;
  std::vector<std::uint8_t> rows(rowBytes * static_cast<std::size_t>(height), 0);
  for (int y = 0; y < height; ++y) {
    std::size_t bit = 0;
    for (int s = 0; s < width * samplesPerPixel; ++s, bit += static_cast<std::size_t>(bits)) {
      const auto value = static_cast<unsigned>(random() % static_cast<unsigned>(maxValue + 1));
      std::uint8_t* row = rows.data() + rowBytes * static_cast<std::size_t>(y);
      if (bits == 16) {
        row[bit / 8] = static_cast<std::uint8_t>(value >> 8);
        row[bit / 8 + 1] = static_cast<std::uint8_t>(value);
      } else {
        row[bit / 8] |= static_cast<std::uint8_t>(value << (8 - bits - bit % 8));
      }
    }
  }
  return rows;
}

struct LibpngCase {
  const char* name;
  int colorType;
  int bitDepth;
  bool interlaced;
  bool transparency;
};

class WrittenByLibpng : public ::testing::TestWithParam<LibpngCase> {};

TEST_P(WrittenByLibpng, ReadsAsOiioReadsIt) {
  const LibpngCase& c = GetParam();
  const TempFolder folder;
  PngRecipe recipe;
  recipe.width = 11;
  recipe.height = 9;
  recipe.colorType = c.colorType;
  recipe.bitDepth = c.bitDepth;
  recipe.interlaced = c.interlaced;
  const int samples = c.colorType == PNG_COLOR_TYPE_RGB          ? 3
                      : c.colorType == PNG_COLOR_TYPE_RGB_ALPHA  ? 4
                      : c.colorType == PNG_COLOR_TYPE_GRAY_ALPHA ? 2
                                                                 : 1;
  const int paletteSize = c.colorType == PNG_COLOR_TYPE_PALETTE ? (1 << c.bitDepth) : 0;
  const int maxValue = paletteSize > 0 ? paletteSize - 1 : (1 << c.bitDepth) - 1;
  recipe.rows = packRows(recipe.width, recipe.height, samples, c.bitDepth, 7, maxValue);
  for (int i = 0; i < paletteSize * 3; ++i)
    recipe.palette.push_back(static_cast<std::uint8_t>(37 * i));
  if (c.transparency) {
    if (paletteSize > 0) {
      for (int i = 0; i < paletteSize / 2 + 1; ++i) {
        recipe.transparency.push_back(static_cast<std::uint8_t>(90 * i));
      }
    } else {
      recipe.transparency.assign(c.colorType == PNG_COLOR_TYPE_GRAY ? 2 : 6, 0);
    }
  }
  const auto file = folder / (std::string(c.name) + ".png");
  writePng(file, recipe);
  expectSameAsOiio(file);
}

INSTANTIATE_TEST_SUITE_P(
    ImageDecoders, WrittenByLibpng,
    ::testing::Values(LibpngCase{"Palette8", PNG_COLOR_TYPE_PALETTE, 8, false, false},
                      LibpngCase{"Palette4", PNG_COLOR_TYPE_PALETTE, 4, false, false},
                      LibpngCase{"Palette1", PNG_COLOR_TYPE_PALETTE, 1, false, false},
                      LibpngCase{"PaletteTransparency", PNG_COLOR_TYPE_PALETTE, 8, false, true},
                      LibpngCase{"Grey1", PNG_COLOR_TYPE_GRAY, 1, false, false},
                      LibpngCase{"Grey2", PNG_COLOR_TYPE_GRAY, 2, false, false},
                      LibpngCase{"Grey4", PNG_COLOR_TYPE_GRAY, 4, false, false},
                      LibpngCase{"GreyTransparency", PNG_COLOR_TYPE_GRAY, 8, false, true},
                      LibpngCase{"RgbTransparency", PNG_COLOR_TYPE_RGB, 8, false, true},
                      LibpngCase{"InterlacedRgba", PNG_COLOR_TYPE_RGB_ALPHA, 8, true, false},
                      LibpngCase{"InterlacedRgb16", PNG_COLOR_TYPE_RGB, 16, true, false},
                      LibpngCase{"InterlacedPalette", PNG_COLOR_TYPE_PALETTE, 2, true, false}),
    [](const ::testing::TestParamInfo<LibpngCase>& entry) {
      return std::string(entry.param.name);
    });

// One channel besides alpha is grey, whatever its name (OpenImageIO would list A first and
// make it the grey).
TEST(ImageDecoders, OneChannelAndAlphaAreGreyAndAlpha) {
  const TempFolder folder;
  const auto file = folder / "za.exr";
  writeWithOiio(file, 2, 1, 2, OIIO::TypeDesc::FLOAT, std::vector<float>{0.25f, 1.0f, 3.0f, 0.5f},
                {}, 0, {"Z", "A"});
  const Image image = loadImage(file);
  EXPECT_EQ(image.texel(0, 0), glm::vec4(0.25f, 0.25f, 0.25f, 1.0f));
  EXPECT_EQ(image.texel(1, 0), glm::vec4(3.0f, 3.0f, 3.0f, 0.5f));
}

// The project's own textures and sky faces.
TEST(ImageDecoders, ProjectTexturesReadAsOiioReadsThem) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "scenes/textures")) {
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().string());
    expectSameAsOiio(entry.path());
    ++count;
  }
  EXPECT_GE(count, 10);
}

// A 1x1 image with mipmaps is a chain of that one level.
TEST(ImageDecoders, OneTexelMipChainIsOneLevel) {
  const TempFolder folder;
  const auto file = folder / "dot.png";
  writeWithOiio(file, 1, 1, 3, OIIO::TypeDesc::UINT8, std::vector<std::uint8_t>{10, 20, 30});
  const auto chain = buildMipChain(loadImage(file));
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].width, 1);
  EXPECT_EQ(chain[0].height, 1);
  EXPECT_EQ(chain[0].texels.size(), 4u);
  EXPECT_EQ(heldBytes(1, 1, true), 16u);
}

TEST(ImageDecoders, HeldBytesCountTheWholeChain) {
  EXPECT_EQ(heldBytes(4, 2, false), 4u * 2 * 16);
  EXPECT_EQ(heldBytes(4, 2, true), (8u + 2 + 1) * 16);   // 4x2, 2x1, 1x1
  EXPECT_EQ(heldBytes(5, 3, true), (15u + 2 + 1) * 16);  // 5x3, 2x1, 1x1
  EXPECT_EQ(heldBytes(16384, 16384, false), std::uint64_t{16384} * 16384 * 16);
}

}  // namespace
}  // namespace truelight::scenes
