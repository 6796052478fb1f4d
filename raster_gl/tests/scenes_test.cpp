// Every focused scene and the street, from every camera, through the whole frame: no GL error,
// ids within the scene, finite values; plus the normal matrix on a non-uniformly scaled plane,
// and the MSAA path.
#include <cmath>

#include <algorithm>

#include "gl_test_support.hpp"
#include "truelight/raster_gl/fault.hpp"
#include "truelight/raster_gl/gl_limits.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::raster_gl::testing {
namespace {

class ScenesTest : public GlTest {};

TEST_F(ScenesTest, EveryFocusedSceneRendersFromEveryCamera) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry :
       std::filesystem::directory_iterator(TRUELIGHT_SOURCE_DIR "/scenes/focused")) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  files.push_back(TRUELIGHT_SOURCE_DIR "/scenes/street/street.json");
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    scenes::Scene scene = scenes::loadScene(file);
    SceneRenderer renderer(scene, {});
    Framebuffer target(48, 32, false, file.stem().string());
    for (const scenes::Camera& camera : scene.cameras) {
      renderer.draw(target, CameraPose::from(camera));
      image_.emplace(readRenderLayers(target));
      int drawn = 0;
      for (float id : image_->channel("object.id")) {
        ASSERT_GE(id, -1.0f) << file << " camera " << camera.name;
        ASSERT_LT(id, static_cast<float>(scene.objects.size())) << file;
        drawn += id >= 0.0f;
      }
      EXPECT_GT(drawn, 0) << file << " camera " << camera.name << " shows nothing";
      for (const std::string& name : image_->channelNames()) {
        for (float v : image_->channel(name)) ASSERT_TRUE(std::isfinite(v)) << file << " " << name;
      }
    }
  }
}

// A plane turned 45 degrees about X, then stretched 3x along Z: its normal is M^-T n, here
// (0, 3, 1)/sqrt(10) (the tangents (1, 0, 0) and (0, -1, 3)/sqrt(2) stay on the surface); the
// mistake mat3(M) n would give (0, 1, 3)/sqrt(10). The camera's view has no rotation, so the
// view-space normal is the world one.
TEST_F(ScenesTest, NormalMatrixIsTheInverseTranspose) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({1.0f, 1.0f}));
  scene.materials.push_back(
      material("m", glm::vec3(0.5f), glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)));
  scenes::TransformStep stretch;
  stretch.kind = scenes::TransformStep::Kind::Scale;
  stretch.value = {1.0, 1.0, 3.0};
  scene.objects.push_back(object("plane", 0, 0, {rotate({1, 0, 0}, 45.0), stretch}));
  scene.cameras.push_back(frontCamera(6.0, 40.0));
  const glm::vec3 expected = glm::vec3(0.0f, 3.0f, 1.0f) / std::sqrt(10.0f);
  {
    const auto& image = render(scene, 32, 32);
    const glm::vec4 n = pixel(image, "normal", 16, 16, 3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(n[c], expected[c], 1e-5f) << "component " << c;
  }
  RendererOptions faulty;
  faulty.fault = "no-normal-matrix";
  const auto& image = render(scene, 32, 32, faulty);
  EXPECT_GT(std::abs(pixel(image, "normal", 16, 16, 3).y - expected.y), 0.1f)
      << "the no-normal-matrix fault does not show in the normal layer";
}

TEST_F(ScenesTest, MultisampledFrameResolves) {
  // softpipe has GL_MAX_SAMPLES 1 (below OpenGL 3.3's minimum of 4): no MSAA there.
  if (queryGlLimits().maxSamples < 4) {
    GTEST_SKIP() << "this driver cannot multisample 4x (GL_MAX_SAMPLES "
                 << queryGlLimits().maxSamples << ")";
  }
  const scenes::Scene scene =
      scenes::loadScene(TRUELIGHT_SOURCE_DIR "/scenes/focused/outlines.json");
  SceneRenderer renderer(scene, {});
  Framebuffer target(64, 48, true, "msaa");
  const FrameStats stats = renderer.draw(target, CameraPose::from(scene.cameras.at(0)));
  EXPECT_EQ(stats.clears, 1);
  image_.emplace(readRenderLayers(target));
  float sum = 0.0f;
  for (float v : image_->channel("color.G")) sum += v;
  EXPECT_GT(sum, 0.0f);
}

// A size over GL_MAX_RENDERBUFFER_SIZE is refused with the limit, before anything is allocated.
TEST_F(ScenesTest, RenderTargetBeyondTheLimitIsRefused) {
  const GlLimits limits = queryGlLimits();
  try {
    Framebuffer target(limits.maxRenderbufferSize + 1, 1, false, "too wide");
    FAIL() << "a target wider than GL_MAX_RENDERBUFFER_SIZE was made";
  } catch (const GlLimitError& e) {
    EXPECT_NE(std::string(e.what()).find("GL_MAX_RENDERBUFFER_SIZE " +
                                         std::to_string(limits.maxRenderbufferSize)),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Every fault changes the night street (the cel ones the day street: bands apply to the sun only,
// which is off at night): a mutant that changes nothing could not be caught. glass-unsorted is
// FrameTest.UnsortedGlassFaultIsVisible's: the focused glass_stack lists its panes back to front
// for both its cameras, so scene order is already right there.
TEST_F(ScenesTest, EveryFaultChangesTheImage) {
  const auto colours = [this](const scenes::Scene& scene, const std::string& fault) {
    RendererOptions options;
    options.fault = fault;
    return render(scene, 96, 54, options).channel("color.R");
  };
  const scenes::Scene street =
      scenes::loadScene(TRUELIGHT_SOURCE_DIR "/scenes/street/street.json", "night");
  const scenes::Scene day = scenes::loadScene(TRUELIGHT_SOURCE_DIR "/scenes/street/street.json");
  std::vector<std::string> names = faultNames();
  std::replace(names.begin(), names.end(), std::string("cel-levels-N"),
               std::string("cel-levels-2"));
  for (const std::string& name : names) {
    if (name == "none" || name == "glass-unsorted") continue;
    const bool cel = name.rfind("cel", 0) == 0 || name == "no-cel";
    const scenes::Scene& scene = cel ? day : street;
    const images::Plane good = colours(scene, "");
    const images::Plane bad = colours(scene, name);
    int changed = 0;
    for (std::size_t p = 0; p < good.size(); ++p) changed += good[p] != bad[p];
    EXPECT_GT(changed, 0) << "fault " << name << " changes nothing";
  }
}

}  // namespace
}  // namespace truelight::raster_gl::testing
