#include <gtest/gtest.h>

#include <cmath>

#include "truelight/images/render_layers.hpp"
#include "truelight/sweeps/image_error.hpp"

namespace truelight::sweeps {
namespace {

images::LayeredImage flat(int w, int h, float value) {
  images::LayeredImage image(w, h);
  image.addLayer("color", {"R", "G", "B", "A"});
  for (const char* c : {"color.R", "color.G", "color.B"}) {
    for (float& v : image.channel(c)) v = value;
  }
  return image;
}

TEST(ImageError, IdenticalImagesHaveNoError) {
  const ImageError e = imageError(flat(4, 3, 0.5f), "color", flat(4, 3, 0.5f), "color");
  EXPECT_EQ(e.pixels, 12);
  EXPECT_EQ(e.rms, 0.0);
  EXPECT_EQ(e.p99, 0.0);
  EXPECT_EQ(e.max, 0.0);
}

TEST(ImageError, RmsOverChannelsAndPercentileOverPixels) {
  // 100 pixels; one pixel off by 1 in its red channel only.
  images::LayeredImage a = flat(10, 10, 0.0f);
  a.channel("color.R")[7] = 1.0f;
  const ImageError e = imageError(a, "color", flat(10, 10, 0.0f), "color");
  EXPECT_NEAR(e.rms, std::sqrt(1.0 / 300.0), 1e-12);
  EXPECT_EQ(e.max, 1.0);
  EXPECT_EQ(e.p99, 0.0);  // 99 of 100 pixels are exact
  a.channel("color.G")[8] = 0.25f;
  EXPECT_EQ(imageError(a, "color", flat(10, 10, 0.0f), "color").p99, 0.25);
}

TEST(ImageError, PrefersTheSupersampledLayerAndRefusesOtherSizes) {
  images::LayeredImage a = flat(2, 2, 0.0f);
  EXPECT_EQ(bestColorLayer(a), "color");
  a.addLayer(images::layers::kColorSupersampled, {"R", "G", "B", "A"});
  EXPECT_EQ(bestColorLayer(a), "colorSupersampled");
  EXPECT_THROW(imageError(a, "color", flat(3, 2, 0.0f), "color"), std::invalid_argument);
  EXPECT_THROW(imageError(a, "normal", flat(2, 2, 0.0f), "color"), std::invalid_argument);
}

}  // namespace
}  // namespace truelight::sweeps
