#include "truelight/reports/layered_image.hpp"

#include <cmath>

#include <filesystem>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "truelight/reports/render_layers.hpp"

namespace truelight::reports {
namespace {

class LayeredImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("truelight_layered_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

LayeredImage sampleImage() {
  LayeredImage image(7, 3);
  image.addLayer("raster", {"R", "G", "B", "A"});
  image.addLayer("mask", {"Y"});
  for (std::size_t p = 0; p < 21; ++p) {
    image.channel("raster.R")[p] = 1e-7f * static_cast<float>(p);  // tiny: must survive
    image.channel("raster.G")[p] = -3.25f;
    image.channel("raster.B")[p] = 65504.0f * 4.0f;  // beyond half's range
    image.channel("raster.A")[p] = 0.5f;
    image.channel("mask.Y")[p] = static_cast<float>(p % 5);
  }
  return image;
}

TEST_F(LayeredImageTest, RoundTripsEveryChannelExactly) {
  const LayeredImage image = sampleImage();
  const auto file = dir_ / "views.exr";
  writeExr(file, image);
  const LayeredImage back = readImage(file);
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 3);
  for (const std::string& name : image.channelNames()) {
    ASSERT_TRUE(back.hasChannel(name)) << name;
    EXPECT_EQ(back.channel(name), image.channel(name)) << name;
  }
}

TEST_F(LayeredImageTest, WritesFloatPizWithLayerDotChannelNames) {
  const auto file = dir_ / "views.exr";
  writeExr(file, sampleImage());
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(in->spec().get_string_attribute("compression"), "piz");
  const auto& names = in->spec().channelnames;
  EXPECT_NE(std::find(names.begin(), names.end(), "raster.G"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mask.Y"), names.end());
}

TEST_F(LayeredImageTest, FailureNamesTheFileAndLeavesNothingBehind) {
  const auto file = dir_ / "missing_folder" / "views.exr";
  try {
    writeExr(file, sampleImage());
    FAIL() << "writing into a missing folder should fail";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

TEST_F(LayeredImageTest, RefusesDuplicateChannelsAndUnknownNames) {
  LayeredImage image(2, 2);
  image.addLayer("diff", {"R"});
  EXPECT_THROW(image.addLayer("diff", {"R"}), std::invalid_argument);
  EXPECT_THROW(image.channel("diff.G"), std::out_of_range);
  EXPECT_THROW(LayeredImage(0, 4), std::invalid_argument);
  EXPECT_THROW(readImage(dir_ / "nope.exr"), ImageIoError);
}

TEST_F(LayeredImageTest, PngPreviewClampsTheColourLayer) {
  LayeredImage image(2, 1);
  image.addLayer("color", {"R", "G", "B"});
  image.channel("color.R") = {-1.0f, 0.5f};
  image.channel("color.G") = {2.0f, 0.25f};
  image.channel("color.B") = {std::nanf(""), 1.0f};
  const auto file = dir_ / "preview.png";
  writePngPreview(file, image, "color");
  const LayeredImage back = readImage(file);
  EXPECT_EQ(back.channel("image.R"), (std::vector<float>{0.0f, 128.0f / 255.0f}));
  EXPECT_EQ(back.channel("image.G"), (std::vector<float>{1.0f, 64.0f / 255.0f}));
  EXPECT_EQ(back.channel("image.B"), (std::vector<float>{0.0f, 1.0f}));
  EXPECT_THROW(writePngPreview(dir_ / "x.png", image, "normal"), ImageIoError);
}

TEST(RenderLayers, HoldTheLayersBothRenderersWrite) {
  const LayeredImage image = layers::makeRenderImage(3, 2);
  for (const char* name :
       {"color.A", "position.Z", "normal.X", "uv.V", "object.id", "lighting.B"}) {
    EXPECT_TRUE(image.hasChannel(name)) << name;
  }
  EXPECT_EQ(image.channel("object.id"), std::vector<float>(6, -1.0f));
}

}  // namespace
}  // namespace truelight::reports
