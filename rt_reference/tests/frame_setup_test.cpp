// What the frame fixes before tracing, alone: the glass's draw order, and the errors that set-up
// raises (a scene the reference does not model, an Embree device that cannot be made) before
// anything is traced.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "frame_fixture.hpp"
#include "test_scenes.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/scenes/meshes.hpp"

namespace truelight::rt::detail {
namespace {

using testing::FrameFixture;

// Glass panes facing the camera at the given depths (their centres' distances), in scene order.
scenes::Scene panes(std::initializer_list<double> depths) {
  scenes::Scene scene = testing::emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  const int plane = testing::addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  const int m = testing::addMaterial(scene, testing::material(glm::vec3(0.5f), {}, {}));
  int i = 0;
  for (const double z : depths) {
    const int o = testing::addObject(scene, "pane" + std::to_string(i++), plane, m,
                                     testing::facingCamera(-z));
    scene.objects[o].glass = true;
  }
  return scene;
}

TEST(FrameSetUp, GlassIsRankedBackToFrontByItsCentresDistance) {
  const FrameFixture fixture(panes({3.0, 5.0, 4.0}), 8, 8);
  const Frame& f = fixture.frame();
  ASSERT_EQ(f.glassLooks.size(), 3u);
  EXPECT_EQ(f.glassLooks[0].drawRank, 2);  // the nearest, drawn last
  EXPECT_EQ(f.glassLooks[1].drawRank, 0);
  EXPECT_EQ(f.glassLooks[2].drawRank, 1);
}

TEST(FrameSetUp, GlassAtEqualDistancesKeepsSceneOrder) {
  const FrameFixture fixture(panes({4.0, 6.0, 4.0, 6.0}), 8, 8);
  const Frame& f = fixture.frame();
  EXPECT_EQ(f.glassLooks[1].drawRank, 0);
  EXPECT_EQ(f.glassLooks[3].drawRank, 1);
  EXPECT_EQ(f.glassLooks[0].drawRank, 2);
  EXPECT_EQ(f.glassLooks[2].drawRank, 3);
}

TEST(FrameSetUp, UnsupportedSceneIsRefusedWhenTheRendererIsMade) {
  scenes::Scene glassOutlined = panes({4.0});
  glassOutlined.objects[0].outlined = true;
  EXPECT_THROW(ReferenceRenderer(glassOutlined, {}), UnsupportedScene);
  scenes::Scene noImage = panes({4.0});
  scenes::Texture empty;
  empty.name = "empty";
  noImage.textures.push_back(empty);
  noImage.objects[0].texture = 0;
  try {
    ReferenceRenderer renderer(noImage, {});
    ADD_FAILURE() << "a texture without an image was accepted";
  } catch (const UnsupportedScene& e) {
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
}

TEST(FrameSetUp, EmbreeDeviceErrorIsAnEmbreeErrorWhenTheRendererIsMade) {
  // rtcNewDevice refuses a configuration whose value is not a number: a real device error.
  const scenes::Scene scene = panes({4.0});
  try {
    ReferenceRenderer renderer(scene, {}, "threads=abc");
    ADD_FAILURE() << "an invalid Embree configuration was accepted";
  } catch (const EmbreeError& e) {
    EXPECT_NE(std::string(e.what()).find("rtcNewDevice(\"threads=abc\")"), std::string::npos)
        << e.what();
  }
  // A valid one renders.
  const ReferenceRenderer renderer(scene, {}, "threads=1");
  EXPECT_EQ(renderer.render(0, 8, 8).width(), 8);
}

TEST(FrameSetUp, EmbreeConfigurationComesFromTheEnvironment) {
  ASSERT_EQ(setenv("TRUELIGHT_EMBREE_CONFIG", "threads=abc", 1), 0);
  EXPECT_EQ(embreeConfigFromEnvironment(), "threads=abc");
  EXPECT_THROW(renderReference(panes({4.0}), 0, 8, 8, {}), EmbreeError);
  ASSERT_EQ(unsetenv("TRUELIGHT_EMBREE_CONFIG"), 0);
  EXPECT_EQ(embreeConfigFromEnvironment(), "");
}

// 40 panes along the view axis: a ray through them meets 40 glass triangles, more than a hit
// list has room for at first; all of them are blended, in draw order.
TEST(FrameSetUp, EveryGlassLayerAlongARayIsBlended) {
  scenes::Scene scene = testing::emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  const int plane = testing::addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  scenes::Texture alpha;
  alpha.name = "alpha";
  alpha.levels = {testing::image(1, 1, [](int, int) { return glm::vec4(1.0f, 1.0f, 1.0f, 0.1f); })};
  scene.textures.push_back(alpha);
  constexpr int kPanes = 40;
  glm::dvec4 expected(0.0);  // the clear colour
  for (int i = 0; i < kPanes; ++i) {
    const float level = static_cast<float>(i % 5) / 4.0f;
    const int m = testing::addMaterial(
        scene, testing::material(glm::vec3(level, 1.0f - level, 0.5f), glm::vec3(0.0f), {}));
    // Farthest first in scene order, 2 + 0.05 i from the camera.
    const int o = testing::addObject(scene, "pane" + std::to_string(i), plane, m,
                                     testing::facingCamera(-(2.0 + 0.05 * (kPanes - 1 - i))));
    scene.objects[o].glass = true;
    scene.objects[o].texture = 0;
    const glm::dvec4 src(level, 1.0 - level, 0.5, 0.1);
    expected = src.a * src + (1.0 - src.a) * expected;
  }
  const images::LayeredImage image = renderReference(scene, 0, 9, 9, {});
  const glm::dvec4 c = testing::pixel(image, images::layers::kColor, 4, 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(c[k], expected[k], 1e-5) << "channel " << k;
}

}  // namespace
}  // namespace truelight::rt::detail

namespace truelight::rt::detail {
namespace {

TEST(FrameSetUp, RecipeOfEachHypothesisChangesItsOwnStepOnly) {
  const ShadingRecipe correct = recipeOf(Hypothesis::None);
  EXPECT_TRUE(correct.textured);
  EXPECT_FALSE(correct.perVertexLighting || correct.observerFromWorld ||
               correct.unitVertexNormals || correct.spotsMovedToUnitDistance);
  EXPECT_TRUE(correct.attenuationAtFragment);
  EXPECT_FALSE(recipeOf(Hypothesis::NoTexture).textured);
  EXPECT_TRUE(recipeOf(Hypothesis::Gouraud).perVertexLighting);
  EXPECT_FALSE(recipeOf(Hypothesis::Gouraud).attenuationAtFragment);
  EXPECT_TRUE(recipeOf(Hypothesis::ObserverWorldPosition).observerFromWorld);
  EXPECT_TRUE(recipeOf(Hypothesis::NormalizedPerVertex).unitVertexNormals);
  EXPECT_TRUE(recipeOf(Hypothesis::NoAttenuation).spotsMovedToUnitDistance);
  EXPECT_FALSE(recipeOf(Hypothesis::NoAttenuation).attenuationAtFragment);
  // The hypotheses applied before the trace leave the fragment path as it is.
  for (const Hypothesis h : {Hypothesis::NoNormalMatrix, Hypothesis::Blinn, Hypothesis::NoCel,
                             Hypothesis::StaleMaterial, Hypothesis::LightsIgnoreParent}) {
    const ShadingRecipe r = recipeOf(h);
    EXPECT_TRUE(r.textured && r.attenuationAtFragment && !r.perVertexLighting &&
                !r.observerFromWorld && !r.unitVertexNormals && !r.spotsMovedToUnitDistance)
        << static_cast<int>(h);
  }
}

}  // namespace
}  // namespace truelight::rt::detail
