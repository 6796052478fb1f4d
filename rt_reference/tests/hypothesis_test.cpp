// Each hypothesis changes the image where its mistake matters and nowhere else.
#include "truelight/rt_reference/hypothesis.hpp"

#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/light_rig.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::rt {
namespace {

using testing::pixel;
using testing::value;
namespace layers = images::layers;

constexpr int kWidth = 160, kHeight = 90;

scenes::Scene load(const std::string& file, const std::string& variant) {
  return scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/" + file, variant);
}

images::LayeredImage render(const scenes::Scene& scene, const std::string& hypothesis,
                            int camera = 0) {
  ReferenceSettings settings;
  settings.hypothesis = parseHypothesis(hypothesis);
  return renderReference(scene, camera, kWidth, kHeight, settings);
}

// Counts the pixels whose colour changed; each changed pixel must satisfy `allowed`.
int changedPixels(const images::LayeredImage& nominal, const images::LayeredImage& changed,
                  const std::function<bool(int, int)>& allowed, const std::string& what) {
  int count = 0;
  for (int y = 0; y < nominal.height(); ++y) {
    for (int x = 0; x < nominal.width(); ++x) {
      const glm::dvec4 a = pixel(nominal, layers::kColor, x, y);
      const glm::dvec4 b = pixel(changed, layers::kColor, x, y);
      if (a == b) continue;
      ++count;
      EXPECT_TRUE(allowed(x, y)) << what << ": pixel " << x << "," << y << " changed";
    }
  }
  return count;
}

bool onObject(const images::LayeredImage& image, int x, int y) {
  return value(image, "object.id", x, y) >= 0.0f;
}

TEST(Hypothesis, NamesRoundTripAndUnknownOnesAreRefused) {
  for (const std::string& name : hypothesisNames()) {
    if (name == "cel-levels-N") continue;
    EXPECT_EQ(hypothesisName(parseHypothesis(name)), name);
  }
  EXPECT_EQ(parseHypothesis("cel-levels-3").celLevels, 3);
  EXPECT_THROW(parseHypothesis("cel-levels-0"), std::invalid_argument);
  try {
    parseHypothesis("phong-in-world-space");
    ADD_FAILURE() << "an unknown hypothesis was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("observer-world"), std::string::npos) << e.what();
  }
}

// Every hypothesis, on a scene where it matters: something changes, and never the sky.
struct Case {
  const char* hypothesis;
  const char* file;
  const char* variant;
};

class EveryHypothesis : public ::testing::TestWithParam<Case> {};

TEST_P(EveryHypothesis, ChangesObjectsOnly) {
  const Case c = GetParam();
  const scenes::Scene scene = load(c.file, c.variant);
  const images::LayeredImage nominal = render(scene, "none");
  const images::LayeredImage changed = render(scene, c.hypothesis);
  const int count = changedPixels(
      nominal, changed, [&](int x, int y) { return onObject(nominal, x, y); }, c.hypothesis);
  EXPECT_GT(count, 0) << c.hypothesis << " changed nothing";
}

INSTANTIATE_TEST_SUITE_P(
    Street, EveryHypothesis,
    ::testing::Values(Case{"observer-world", "focused/view_space.json", "default"},
                      Case{"no-normal-matrix", "focused/normal_matrix.json", "default"},
                      Case{"normalized-per-vertex", "focused/normal_matrix.json", "default"},
                      Case{"gouraud", "street/street.json", "night"},
                      Case{"no-spot-cutoff", "street/street.json", "night"},
                      Case{"opening-angle-radians", "street/street.json", "night"},
                      Case{"spot-direction-world", "street/street.json", "night"},
                      Case{"lights-ignore-parent", "street/street.json", "night"},
                      Case{"no-attenuation", "street/street.json", "night"},
                      Case{"no-cel", "street/street.json", "default"},
                      Case{"cel-levels-2", "street/street.json", "default"},
                      Case{"stale-material", "street/street.json", "default"},
                      Case{"stale-texture", "street/street.json", "default"},
                      Case{"no-texture", "street/street.json", "default"},
                      Case{"blinn", "street/street.json", "default"}),
    [](const ::testing::TestParamInfo<Case>& param) {
      std::string name = param.param.hypothesis;
      for (char& ch : name) {
        if (ch == '-') ch = '_';
      }
      return name;
    });

TEST(Hypothesis, NoAttenuationChangesOnlyPixelsFartherThanSevenFromASpot) {
  const scenes::Scene scene = load("street/street.json", "night");
  const images::LayeredImage nominal = render(scene, "none");
  const images::LayeredImage changed = render(scene, "no-attenuation");
  const CameraModel camera(scene.cameras[0], kWidth, kHeight);
  const LightRig rig = makeLightRig(scene, camera.viewFromWorld(), {});
  const auto far = [&](int x, int y) {
    const glm::dvec3 p(value(nominal, "position.X", x, y), value(nominal, "position.Y", x, y),
                       value(nominal, "position.Z", x, y));
    for (int i = 0; i < rig.spotCount; ++i) {
      if (glm::length(rig.spotPositionView[i] - p) > 7.0 - 1e-4) return true;
    }
    return false;
  };
  // Glass pixels blend a window over the surface behind it, whose distance is not in the layers.
  const auto allowed = [&](int x, int y) {
    return far(x, y) ||
           (static_cast<unsigned>(value(nominal, "mask.Y", x, y)) & layers::mask::kGlass);
  };
  EXPECT_GT(changedPixels(nominal, changed, allowed, "no-attenuation"), 0);
}

TEST(Hypothesis, NoTextureChangesOnlyTexturedObjects) {
  const scenes::Scene scene = load("street/street.json", "default");
  const images::LayeredImage nominal = render(scene, "none");
  const images::LayeredImage changed = render(scene, "no-texture");
  const auto textured = [&](int x, int y) {
    const int id = static_cast<int>(value(nominal, "object.id", x, y));
    return id >= 0 && scene.objects[id].texture != scenes::kNoIndex;
  };
  EXPECT_GT(changedPixels(nominal, changed, textured, "no-texture"), 0);
}

TEST(Hypothesis, StaleMaterialChangesOnlyObjectsWhosePredecessorDiffers) {
  const scenes::Scene scene = load("street/street.json", "default");
  const images::LayeredImage nominal = render(scene, "none");
  const images::LayeredImage changed = render(scene, "stale-material");
  // The previous drawable object in scene order, as the hypothesis defines it.
  std::vector<int> previous(scene.objects.size(), scenes::kNoIndex);
  int last = scenes::kNoIndex;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    previous[i] = last;
    if (scene.objects[i].mesh != scenes::kNoIndex && scene.objects[i].visible) last = i;
  }
  const auto differs = [&](int id) {
    return id >= 0 && previous[id] != scenes::kNoIndex &&
           scene.objects[previous[id]].material != scene.objects[id].material;
  };
  const auto allowed = [&](int x, int y) {
    const unsigned bits = static_cast<unsigned>(value(nominal, "mask.Y", x, y));
    return differs(static_cast<int>(value(nominal, "object.id", x, y))) ||
           (bits & layers::mask::kGlass) != 0 || (bits & layers::mask::kOutline) != 0;
  };
  EXPECT_GT(changedPixels(nominal, changed, allowed, "stale-material"), 0);
}

}  // namespace
}  // namespace truelight::rt
