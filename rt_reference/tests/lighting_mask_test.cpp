// The lighting's conditioning mask alone, on constructed inputs: the cel-band threshold test,
// and the sun's bits (terminator, cel band, ill-conditioned highlight) at chosen normals.
#include <cmath>

#include <gtest/gtest.h>

#include "frame_fixture.hpp"
#include "lighting_mask.hpp"
#include "test_scenes.hpp"

namespace truelight::rt::detail {
namespace {

using testing::FrameFixture;
namespace maskBits = images::layers::mask;

TEST(LightingMask, NearBandIsWithinToleranceOfAnInnerThreshold) {
  // Four levels: thresholds at 0.25, 0.5, 0.75 and 1 (the top one too: celQuantize rounds).
  EXPECT_TRUE(nearBand(0.5, 4, 1e-4));
  EXPECT_TRUE(nearBand(0.25 + 0.9e-4, 4, 1e-4));
  EXPECT_FALSE(nearBand(0.25 + 1.1e-4, 4, 1e-4));
  EXPECT_TRUE(nearBand(1.0, 4, 1e-4));
  EXPECT_FALSE(nearBand(0.6, 4, 1e-4));
  EXPECT_FALSE(nearBand(0.0, 4, 1e-4));  // 0 is no threshold: below the first band
  EXPECT_FALSE(nearBand(0.5, 0, 1e-4));  // no bands
  EXPECT_TRUE(nearBand(1.0 / 3.0, 3, 1e-4));
}

TEST(LightingMask, PowerBoundGrowsWithShininessAndColour) {
  sh::Material mat{};
  mat.specular = glm::vec3(1.0f, 0.5f, 0.25f);
  mat.shininess = 10000.0f;
  EXPECT_DOUBLE_EQ(powerBound(mat, glm::vec3(1.0f)), 10000.0 * 0x1p-22);
  EXPECT_DOUBLE_EQ(powerBound(mat, glm::vec3(0.5f)), 0.5 * 10000.0 * 0x1p-22);
}

// A sun shining straight down (-Y; the origin camera's view space is world space).
scenes::Scene sunScene(glm::vec3 diffuse, glm::vec3 specular) {
  scenes::Scene scene = testing::emptyScene();
  scenes::DirectionalLight sun;
  sun.diffuse = diffuse;
  sun.specular = specular;
  sun.direction = {0.0f, -1.0f, 0.0f};
  scene.lights.sun = sun;
  return scene;
}

sh::Material shiny(float shininess) {
  sh::Material mat{};
  mat.diffuse = glm::vec3(1.0f);
  mat.specular = glm::vec3(1.0f);
  mat.shininess = shininess;
  return mat;
}

glm::vec3 normalAt(double cosine) {  // a unit normal with N.L = cosine for L = +Y
  return glm::vec3(static_cast<float>(std::sqrt(1.0 - cosine * cosine)), static_cast<float>(cosine),
                   0.0f);
}

TEST(LightingMask, SunTerminatorIsFlaggedWhereTheSunHasSpecularLight) {
  const glm::vec3 O(0.0f, 0.0f, 1.0f);
  {
    const FrameFixture fixture(sunScene(glm::vec3(1.0f), glm::vec3(1.0f)), 8, 8);
    const Frame& f = fixture.frame();
    EXPECT_TRUE(sunMask(f, shiny(10.0f), normalAt(0.0), O) & maskBits::kTerminator);
    EXPECT_TRUE(sunMask(f, shiny(10.0f), normalAt(0.5e-4), O) & maskBits::kTerminator);
    EXPECT_FALSE(sunMask(f, shiny(10.0f), normalAt(2e-4), O) & maskBits::kTerminator);
  }
  // Without specular light the terminator changes nothing: no bit.
  const FrameFixture diffuseOnly(sunScene(glm::vec3(1.0f), glm::vec3(0.0f)), 8, 8);
  EXPECT_FALSE(sunMask(diffuseOnly.frame(), shiny(10.0f), normalAt(0.0), O) &
               maskBits::kTerminator);
  // A sun without diffuse or specular light sets no bit at all.
  const FrameFixture dark(sunScene(glm::vec3(0.0f), glm::vec3(0.0f)), 8, 8);
  EXPECT_EQ(sunMask(dark.frame(), shiny(10000.0f), normalAt(0.5), O), 0u);
}

TEST(LightingMask, CelBandIsFlaggedAtAThresholdOfTheLambertFactor) {
  ReferenceSettings settings;
  settings.celTerms = sh::CEL_SUN_DIFFUSE;  // the bands on N.L only
  settings.celLevels = 4;
  const FrameFixture fixture(sunScene(glm::vec3(1.0f), glm::vec3(0.0f)), 8, 8, settings);
  const Frame& f = fixture.frame();
  const glm::vec3 O(0.0f, 0.0f, 1.0f);
  EXPECT_TRUE(sunMask(f, shiny(10.0f), normalAt(0.5), O) & maskBits::kCelBand);
  EXPECT_TRUE(sunMask(f, shiny(10.0f), normalAt(0.75 - 0.5e-4), O) & maskBits::kCelBand);
  EXPECT_FALSE(sunMask(f, shiny(10.0f), normalAt(0.6), O) & maskBits::kCelBand);
  ReferenceSettings noBands = settings;
  noBands.celLevels = 0;
  const FrameFixture flat(sunScene(glm::vec3(1.0f), glm::vec3(0.0f)), 8, 8, noBands);
  EXPECT_FALSE(sunMask(flat.frame(), shiny(10.0f), normalAt(0.5), O) & maskBits::kCelBand);
}

TEST(LightingMask, BrightHighlightOfAVeryShinyMaterialIsIllConditioned) {
  const FrameFixture fixture(sunScene(glm::vec3(1.0f), glm::vec3(1.0f)), 8, 8);
  const Frame& f = fixture.frame();
  const glm::vec3 up(0.0f, 1.0f, 0.0f);  // N = L = O: the reflection along O, factor 1
  EXPECT_TRUE(sunMask(f, shiny(10000.0f), up, up) & maskBits::kSpecularPower);
  // Shininess 10: x^s moves by s x^s 2^-22 = 2.4e-6, far below the tolerance.
  EXPECT_FALSE(sunMask(f, shiny(10.0f), up, up) & maskBits::kSpecularPower);
  // Away from the highlight (O far from the reflection) x^10000 is 0: nothing to move.
  EXPECT_FALSE(sunMask(f, shiny(10000.0f), up, glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f))) &
               maskBits::kSpecularPower);
}

}  // namespace
}  // namespace truelight::rt::detail
