// The readings layers (readings.hpp) against the frame rendered under each reading itself: the
// deltas of the linear readings and the single local readings must give what a render under that
// reading draws, and the bounds must hold every combination of local readings.
#include "truelight/rt_reference/readings.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::rt {
namespace {

using namespace testing;
namespace layers = images::layers;
namespace sh = shading;

// Float colours of order 1, a few terms summed in another order.
constexpr double kClose = 2e-5;

scenes::Scene load(const char* file, const char* variant = "default") {
  return scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/" + file, variant);
}

glm::dvec3 rgb(const images::LayeredImage& image, const std::string& layer, std::size_t i) {
  return {image.channel(layer + ".R")[i], image.channel(layer + ".G")[i],
          image.channel(layer + ".B")[i]};
}

// The views: the street by night (spots with ambient light, textures, glass, back faces) and by
// day (cel bands, the sun's highlights), a focused scene of glass and one of a spot's falloff,
// and a plane lit above 1 behind a pane of glass (clamping).
struct View {
  std::string name;
  scenes::Scene scene;
  int camera;
};

scenes::Scene brightBehindGlass() {
  scenes::Scene scene = emptyScene();
  const int wall = addMesh(scene, scenes::makePlane({40.0f, 40.0f}));
  const int plane = addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  // Ambient 0.6 * 3 and diffuse 0.9 * 2 N.L on the far wall, which fills the view: both terms
  // above 1, and the same colour everywhere (no highlight).
  const int bright =
      addMaterial(scene, material(glm::vec3(0.6f), glm::vec3(0.9f), glm::vec3(0.0f)));
  addObject(scene, "bright", wall, bright, facingCamera(-6.0));
  const int pane = addMaterial(scene, material(glm::vec3(0.5f), glm::vec3(0.5f), glm::vec3(0.0f)));
  scenes::Texture half;
  half.name = "half";
  scenes::Image texel;
  texel.width = texel.height = 1;
  texel.texels = {0.8f, 0.6f, 0.4f, 0.5f};
  half.levels = {texel};
  scene.textures.push_back(half);
  const int glass = addObject(scene, "pane", plane, pane, facingCamera(-3.0, 0.5));
  scene.objects[glass].glass = true;
  scene.objects[glass].texture = 0;
  scene.lights.globalAmbient = glm::vec3(1.0f);
  scenes::DirectionalLight sun;
  sun.ambient = glm::vec3(2.0f);
  sun.diffuse = glm::vec3(2.0f);
  sun.specular = glm::vec3(1.0f);
  sun.direction = {0.1f, -0.2f, -1.0f};
  scene.lights.sun = sun;
  return scene;
}

// A square seen from behind (its normals away from the eye), lit from the eye's side by the sun
// and by a spot with specular light: one-sided it gets their ambient terms alone, two-sided all.
scenes::Scene backFace() {
  scenes::Scene scene = emptyScene();
  const int plane = addMesh(scene, scenes::makePlane({6.0f, 6.0f}));
  const int mat =
      addMaterial(scene, material(glm::vec3(0.3f), glm::vec3(0.8f), glm::vec3(0.9f), 4.0f));
  addObject(scene, "away", plane, mat,
            {rotate({1.0, 0.0, 0.0}, -90.0), translate({0.0, 0.0, -4.0})});
  scene.lights.globalAmbient = glm::vec3(0.05f);
  scenes::DirectionalLight sun;
  sun.ambient = glm::vec3(0.1f);
  sun.diffuse = glm::vec3(0.7f);
  sun.specular = glm::vec3(0.6f);
  sun.direction = {0.3f, -0.2f, -1.0f};
  scene.lights.sun = sun;
  scenes::SpotLight spot;
  spot.name = "spot";
  spot.ambient = glm::vec3(0.05f);
  spot.diffuse = glm::vec3(0.8f);
  spot.specular = glm::vec3(0.8f);
  spot.position = {1.0f, 1.0f, 0.0f};
  spot.direction = {-0.2f, -0.2f, -1.0f};
  spot.exponent = 2.0f;
  spot.openingAngleDegrees = 40.0f;
  scene.lights.spots.push_back(spot);
  return scene;
}

std::vector<View> views() {
  std::vector<View> out;
  const scenes::Scene night = load("street/street.json", "night");
  out.push_back({"street night close", night, night.findCamera("close")});
  out.push_back({"street night street", night, night.findCamera("street")});
  const scenes::Scene day = load("street/street.json");
  out.push_back({"street day street", day, day.findCamera("street")});
  const scenes::Scene glass = load("focused/glass_stack.json");
  out.push_back({"glass_stack oblique", glass, glass.findCamera("oblique")});
  const scenes::Scene spots = load("focused/spot_falloff.json");
  out.push_back({"spot_falloff low", spots, spots.findCamera("low")});
  out.push_back({"back face", backFace(), 0});
  out.push_back({"bright behind glass", brightBehindGlass(), 0});
  return out;
}

constexpr int kWidth = 96, kHeight = 54;

images::LayeredImage render(const View& v, const ReferenceSettings& settings) {
  return renderReference(v.scene, v.camera, kWidth, kHeight, settings);
}

// How many pixels of `image` (the frame with the readings layers) plus `layer` are not `under`'s
// colour (a render under that reading), within kClose; and on how many the layer is not 0.
struct Agreement {
  long long differ = 0, changed = 0;
};

Agreement agreement(const images::LayeredImage& image, const std::string& layer,
                    const images::LayeredImage& under) {
  Agreement a;
  for (std::size_t i = 0; i < static_cast<std::size_t>(kWidth) * kHeight; ++i) {
    const glm::dvec3 delta = rgb(image, layer, i);
    const glm::dvec3 expected = rgb(under, layers::kColor, i);
    const glm::dvec3 got = rgb(image, layers::kColor, i) + delta;
    a.differ += glm::any(glm::greaterThan(glm::abs(got - expected), glm::dvec3(kClose)));
    a.changed += glm::any(glm::greaterThan(glm::abs(delta), glm::dvec3(kClose)));
  }
  return a;
}

ReferenceSettings withLayers() {
  ReferenceSettings settings;
  settings.readingLayers = true;
  return settings;
}

TEST(ReadingLayers, TheDefaultFrameIsUnchangedByThem) {
  for (const View& v : views()) {
    const images::LayeredImage plain = render(v, {});
    const images::LayeredImage with = render(v, withLayers());
    for (const std::string& channel : plain.channelNames()) {
      ASSERT_TRUE(with.hasChannel(channel)) << channel;
      EXPECT_TRUE(plain.channel(channel) == with.channel(channel)) << v.name << " " << channel;
    }
    for (const std::string& layer : readingLayerNames()) {
      EXPECT_TRUE(with.hasChannel(layer + ".R")) << layer;
      EXPECT_FALSE(plain.hasChannel(layer + ".R")) << layer;
    }
  }
}

// Every linear reading's delta gives that reading's own render, on every view; the spot ambient
// and texture readings each change some of them.
TEST(ReadingLayers, LinearDeltasGiveEachReadingsRender) {
  for (const View& v : views()) {
    const images::LayeredImage frame = render(v, withLayers());
    for (int k = 0; k < kLinearReadingCount; ++k) {
      ReferenceSettings settings;
      settings.spotAmbient = linearReading(k).spotAmbient;
      settings.textureTint = linearReading(k).textureTint;
      const Agreement a = agreement(frame, linearReadingLayer(k), render(v, settings));
      EXPECT_EQ(a.differ, 0) << v.name << ": linear reading " << k;
      if (v.name == "street night close" && k != 0) {
        EXPECT_GT(a.changed, 100) << v.name << ": linear reading " << k << " changes nothing";
      }
    }
  }
}

ReferenceSettings localReading(LocalReading reading) {
  ReferenceSettings settings;
  settings.twoSided = reading == LocalReading::TwoSided;
  settings.specularGate = reading == LocalReading::SpecularGate ? sh::SPECULAR_GATE_OWN : 0;
  settings.clampTerms = reading == LocalReading::ClampedTerms ? sh::CLAMP_EACH_LIGHT : 0;
  return settings;
}

// Each local reading but the clamped blend (which no shading setting renders) alone: its layer
// gives its render, and each changes pixels on some view.
TEST(ReadingLayers, EachLocalReadingGivesItsRender) {
  long long changed[kLocalReadingCount] = {};
  for (const View& v : views()) {
    const images::LayeredImage frame = render(v, withLayers());
    for (LocalReading reading :
         {LocalReading::TwoSided, LocalReading::SpecularGate, LocalReading::ClampedTerms}) {
      const Agreement a =
          agreement(frame, localReadingLayer(reading), render(v, localReading(reading)));
      EXPECT_EQ(a.differ, 0) << v.name << ": " << localReadingName(reading, true);
      changed[static_cast<int>(reading)] += a.changed;
    }
  }
  for (LocalReading reading :
       {LocalReading::TwoSided, LocalReading::SpecularGate, LocalReading::ClampedTerms}) {
    EXPECT_GT(changed[static_cast<int>(reading)], 500) << localReadingName(reading, true);
  }
}

// The bounds hold the frame rendered under every combination of the local readings (the three
// gates, the three clamping levels), its colour and its 8-bit blend, at the nominal texel and, with
// the frame's own LOD range (what the comparison widens them to), at the ends of the LOD range: a
// clamped term scales the texel's range as it scales the colour.
TEST(ReadingLayers, BoundsHoldEveryCombinationOfLocalReadings) {
  for (const View& v : views()) {
    const images::LayeredImage frame = render(v, withLayers());
    for (int combination = 1; combination < 18; ++combination) {
      ReferenceSettings settings;
      settings.twoSided = (combination & 1) != 0;
      settings.specularGate = (combination / 2) % 3;
      settings.clampTerms = combination / 6;
      settings.readingLayers = true;
      const images::LayeredImage under = render(v, settings);
      const std::string clampedBlend = localReadingLayer(LocalReading::ClampedBlend);
      long long outside = 0, outsideLod = 0;
      for (std::size_t i = 0; i < static_cast<std::size_t>(kWidth) * kHeight; ++i) {
        const glm::dvec3 low = rgb(frame, kReadingMinLayer, i) - kClose;
        const glm::dvec3 high = rgb(frame, kReadingMaxLayer, i) + kClose;
        // The combination's colour, and what an 8-bit framebuffer holds of it (its glass blended
        // over clamped colours).
        for (const glm::dvec3& c : {rgb(under, layers::kColor, i),
                                    rgb(under, layers::kColor, i) + rgb(under, clampedBlend, i)}) {
          outside += glm::any(glm::lessThan(c, low)) || glm::any(glm::greaterThan(c, high));
        }
        const glm::dvec3 lodLow = rgb(frame, layers::kColorLodMin, i);
        const glm::dvec3 lodHigh = rgb(frame, layers::kColorLodMax, i);
        const glm::dvec3 accepted[2] = {glm::min(low, glm::min(lodLow, lodHigh) - kClose),
                                        glm::max(high, glm::max(lodLow, lodHigh) + kClose)};
        for (const char* end : {layers::kColorLodMin, layers::kColorLodMax}) {
          const glm::dvec3 e = rgb(under, end, i);
          outsideLod +=
              glm::any(glm::lessThan(e, accepted[0])) || glm::any(glm::greaterThan(e, accepted[1]));
        }
      }
      EXPECT_EQ(outside, 0) << v.name << ": combination " << combination;
      EXPECT_EQ(outsideLod, 0) << v.name << ": combination " << combination << " in its LOD range";
    }
  }
}

// Glass over a colour above 1: the clamped blend is what an 8-bit framebuffer holds, each
// fragment clamped on its way in.
TEST(ReadingLayers, ClampedBlendIsTheBlendOfClampedColours) {
  const View v{"bright behind glass", brightBehindGlass(), 0};
  const images::LayeredImage frame = render(v, withLayers());
  const std::size_t centre = static_cast<std::size_t>(kHeight / 2) * kWidth + kWidth / 2;
  const glm::dvec3 blended = rgb(frame, layers::kColor, centre);
  const glm::dvec3 clampedBlend =
      blended + rgb(frame, localReadingLayer(LocalReading::ClampedBlend), centre);
  // The far plane's colour, from a pixel beside the pane.
  const glm::dvec3 behind =
      rgb(frame, layers::kColor, static_cast<std::size_t>(kHeight / 2) * kWidth + 2);
  ASSERT_GT(std::min({behind.r, behind.g, behind.b}), 1.0) << "the far plane must be above 1";
  // blended = a pane + (1 - a) behind with a = 0.5: the pane's own colour follows.
  const glm::dvec3 pane = 2.0 * blended - behind;
  const glm::dvec3 expected = 0.5 * glm::clamp(pane, 0.0, 1.0) + 0.5 * glm::dvec3(1.0);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(clampedBlend[c], expected[c], kClose) << c;
  EXPECT_LE(rgb(frame, kReadingMinLayer, centre).r, clampedBlend.r + kClose);
  // Opaque pixels: the framebuffer's clamp is the comparison's, nothing to add.
  EXPECT_EQ(rgb(frame, localReadingLayer(LocalReading::ClampedBlend),
                static_cast<std::size_t>(kHeight / 2) * kWidth + 2),
            glm::dvec3(0.0));
}

TEST(ReadingLayers, RefusedWithAHypothesis) {
  ReferenceSettings settings = withLayers();
  settings.hypothesis = parseHypothesis("no-cel");
  EXPECT_THROW(render(views().back(), settings), std::invalid_argument);
  ReferenceSettings outOfRange;
  outOfRange.spotAmbient = 4;
  EXPECT_THROW(render(views().back(), outOfRange), std::invalid_argument);
}

}  // namespace
}  // namespace truelight::rt
