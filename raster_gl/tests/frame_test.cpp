// Image tests of the frame on small scenes built here, against values worked out by hand from
// docs/SHADING.md. Colours are compared with a tolerance of 2e-6: the values are sums of a few
// float products of order 1 (a few ulp each); the GPU may fuse or reorder them.
#include <cmath>

#include "gl_test_support.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::raster_gl::testing {
namespace {

constexpr float kTolerance = 2e-6f;
constexpr int kSize = 64;

void expectColor(glm::vec4 got, glm::vec3 expected, const std::string& where) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got[c], expected[c], kTolerance) << where << " channel " << c;
  }
}

class FrameTest : public GlTest {};

// The sun straight into a plane that faces the camera: N = L everywhere, so the diffuse factor
// is exactly 1 (a cel band edge: floor(4 * 1) / 4 = 1 too) and, with no specular material, the
// colour is globalAmbient*ka + sun.ambient*ka + sun.diffuse*kd on every pixel of the plane.
TEST_F(FrameTest, PlaneLitHeadOnBySunHasItsExactColour) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({2.0f, 2.0f}));
  const glm::vec3 ka(0.5f, 0.25f, 1.0f), kd(0.75f, 0.5f, 0.125f);
  scene.materials.push_back(material("plane", glm::vec3(0.0f), ka, kd, glm::vec3(0.0f)));
  scene.objects.push_back(facingPlane("plane", 0, 0, 0.0));
  scene.lights.globalAmbient = glm::vec3(0.125f);
  scenes::DirectionalLight sun;
  sun.ambient = glm::vec3(0.25f);
  sun.diffuse = glm::vec3(0.5f, 0.75f, 1.0f);
  sun.specular = glm::vec3(1.0f);
  sun.direction = {0.0f, 0.0f, -1.0f};
  scene.lights.sun = sun;
  scene.cameras.push_back(frontCamera());
  const auto& image = render(scene, kSize, kSize);

  const glm::vec3 expected = scene.lights.globalAmbient * ka + sun.ambient * ka + sun.diffuse * kd;
  for (int y = 16; y < 48; y += 3) {
    for (int x = 16; x < 48; x += 3) {
      expectColor(pixel(image, "color", x, y), expected,
                  "pixel " + std::to_string(x) + "," + std::to_string(y));
      EXPECT_EQ(objectId(image, x, y), 0.0f);
      EXPECT_NEAR(pixel(image, "normal", x, y, 3).z, 1.0f, 1e-6f);
    }
  }
  // The plane (2 wide at distance 5, 40-degree field) does not reach the corners: nothing there.
  EXPECT_EQ(objectId(image, 0, 0), -1.0f);
  EXPECT_EQ(pixel(image, "color", 0, 0), glm::vec4(0.0f));
}

// A narrow spot that follows its parent (moved 1.5 to the right): a pixel outside its cone gets
// the global ambient only (the spot factor scales the spot's ambient too); inside, more.
TEST_F(FrameTest, PixelOutsideEveryConeGetsAmbientOnly) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({8.0f, 8.0f}));
  const glm::vec3 ka(0.5f), kd(1.0f);
  scene.materials.push_back(material("plane", glm::vec3(0.0f), ka, kd, glm::vec3(0.0f)));
  scene.objects.push_back(facingPlane("plane", 0, 0, 0.0));
  scenes::Object holder;
  holder.name = "holder";
  holder.transform = {translate({1.5, 0.0, 0.0})};
  scene.objects.push_back(holder);
  scene.lights.globalAmbient = glm::vec3(0.25f, 0.125f, 0.0625f);
  scenes::SpotLight spot;
  spot.name = "spot";
  spot.parent = 1;
  spot.ambient = glm::vec3(0.5f);
  spot.diffuse = glm::vec3(1.0f);
  spot.position = {0.0f, 0.0f, 3.0f};
  spot.direction = {0.0f, 0.0f, -1.0f};
  spot.openingAngleDegrees = 10.0f;  // a disc of radius 3 tan(10) = 0.53 on the plane
  scene.lights.spots.push_back(spot);
  scene.cameras.push_back(frontCamera(5.0, 60.0));
  const auto& image = render(scene, kSize, kSize);

  const glm::vec3 ambientOnly = scene.lights.globalAmbient * ka;
  expectColor(pixel(image, "color", kSize / 2, kSize / 2), ambientOnly, "image centre (x = 0)");
  expectColor(pixel(image, "color", 8, 8), ambientOnly, "top left");
  // x = 1.5 at distance 5 with a 60-degree field: 1.5 / (5 tan 30) of the half width.
  const int spotX =
      kSize / 2 +
      static_cast<int>(std::lround(1.5 / (5.0 * std::tan(glm::radians(30.0))) * kSize / 2));
  const glm::vec4 lit = pixel(image, "color", spotX, kSize / 2);
  EXPECT_GT(lit.r, ambientOnly.r + 0.5f) << "the spot does not follow its parent to x = 1.5";
}

// Glass: an opaque emissive backdrop and two half-transparent emissive panes listed near first.
// Drawn back to front, the colour is near*a + (far*a + back*(1-a))*(1-a) with a = 0.5.
scenes::Scene glassScene() {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makePlane({10.0f, 10.0f}));
  scene.textures.push_back(solidTexture("half", glm::vec4(1.0f, 1.0f, 1.0f, 0.5f)));
  scene.materials.push_back(
      material("back", {0.25f, 0.5f, 1.0f}, glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)));
  scene.materials.push_back(
      material("red", {1.0f, 0.0f, 0.0f}, glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)));
  scene.materials.push_back(
      material("green", {0.0f, 1.0f, 0.0f}, glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)));
  scene.objects.push_back(facingPlane("back", 0, 0, -2.0));
  scenes::Object nearPane = facingPlane("near", 0, 1, 1.0, 0);
  nearPane.glass = true;
  scenes::Object farPane = facingPlane("far", 0, 2, 0.0, 0);
  farPane.glass = true;
  scene.objects.push_back(nearPane);
  scene.objects.push_back(farPane);
  scene.cameras.push_back(frontCamera());
  return scene;
}

TEST_F(FrameTest, GlassPixelEqualsTheBlendOverWhatLiesBehind) {
  const scenes::Scene scene = glassScene();
  const auto& image = render(scene, kSize, kSize);
  const glm::vec3 back(0.25f, 0.5f, 1.0f), red(1, 0, 0), green(0, 1, 0);
  const glm::vec3 expected = red * 0.5f + (green * 0.5f + back * 0.5f) * 0.5f;
  expectColor(pixel(image, "color", kSize / 2, kSize / 2), expected, "centre");
  EXPECT_EQ(objectId(image, kSize / 2, kSize / 2), 1.0f) << "the nearest glass owns the pixel";
}

TEST_F(FrameTest, UnsortedGlassFaultIsVisible) {
  const scenes::Scene scene = glassScene();
  RendererOptions options;
  options.fault = "glass-unsorted";
  const auto& image = render(scene, kSize, kSize, options);
  // Near drawn first: the far pane fails the depth test and never shows.
  const glm::vec3 back(0.25f, 0.5f, 1.0f), red(1, 0, 0);
  expectColor(pixel(image, "color", kSize / 2, kSize / 2), red * 0.5f + back * 0.5f, "centre");
}

// Two emissive white boxes, the left one outlined: black opaque pixels appear, all next to the
// left box, none next to the right one, and none over the box itself.
TEST_F(FrameTest, OutlinesAreBlackAndOnlyAroundOutlinedObjects) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makeBox(glm::vec3(1.0f)));
  scene.materials.push_back(
      material("white", glm::vec3(1.0f), glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)));
  scenes::Object left = object("left", 0, 0, {translate({-1.5, 0, 0})});
  left.outlined = true;
  scene.objects.push_back(left);
  scene.objects.push_back(object("right", 0, 0, {translate({1.5, 0, 0})}));
  scene.cameras.push_back(frontCamera(6.0, 50.0));
  const auto& image = render(scene, 128, 64);

  int outlinePixels = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const glm::vec4 c = pixel(image, "color", x, y);
      if (c == glm::vec4(0, 0, 0, 1)) {
        ++outlinePixels;
        EXPECT_LT(x, image.width() / 2) << "outline pixel " << x << "," << y << " on the right";
        EXPECT_EQ(objectId(image, x, y), 0.0f) << "outline pixel " << x << "," << y;
      } else {
        EXPECT_TRUE(c == glm::vec4(1, 1, 1, 1) || c == glm::vec4(0.0f))
            << "pixel " << x << "," << y << " is neither box, outline nor empty";
      }
    }
  }
  EXPECT_GT(outlinePixels, 20);
  // Outline pixels border the box: the box's own pixels stay white.
  const double halfWidth = 2.0 * 6.0 * std::tan(glm::radians(25.0));  // aspect 2, distance 6
  const int leftCentre = static_cast<int>(std::lround(64.0 - 1.5 / halfWidth * 64.0));
  EXPECT_EQ(pixel(image, "color", leftCentre, 32), glm::vec4(1.0f));
}

// A skybox of six solid faces: looking along -Z, -X and +Y shows faces 5, 1 and 2 exactly.
TEST_F(FrameTest, SkyPixelsEqualTheCubemapTexel) {
  scenes::Scene scene;
  scenes::Cubemap cube;
  cube.name = "sky";
  for (int face = 0; face < 6; ++face) {
    scenes::Image& image = cube.faces[static_cast<std::size_t>(face)];
    image.width = image.height = 4;
    const glm::vec4 c(0.1f * (face + 1), 0.05f * face, 1.0f - 0.1f * face, 1.0f);
    for (int i = 0; i < 16; ++i) image.texels.insert(image.texels.end(), {c.r, c.g, c.b, c.a});
  }
  scene.cubemaps.push_back(cube);
  scene.skybox = 0;
  scene.cameras.push_back(frontCamera());
  const struct {
    double yaw, pitch;
    int face;
  } views[] = {{0, 0, 5}, {90, 0, 1}, {0, 89, 2}};
  for (const auto& v : views) {
    scene.cameras[0].yawDegrees = v.yaw;
    scene.cameras[0].pitchDegrees = v.pitch;
    const auto& image = render(scene, 16, 16);
    expectColor(pixel(image, "color", 8, 8),
                glm::vec3(cube.faces[static_cast<std::size_t>(v.face)].texel(0, 0)),
                "yaw " + std::to_string(v.yaw) + " pitch " + std::to_string(v.pitch));
    EXPECT_EQ(objectId(image, 8, 8), -1.0f);
  }
}

// Four opaque objects, two textures and two meshes interleaved in scene order, two materials
// (one per texture): grouped by texture, each group starting with the mesh the last one ended
// with, a frame needs 1 program, 2 textures, 3 vertex arrays (A1 A2 B2 B1), 3 buffers (lights, 2
// materials), 4 enables (the frame's fixed state: depth on; stencil, blend, culling off), 4 draws
// and 1 clear.
TEST_F(FrameTest, StateChangesOfAFrameAreTheMinimum) {
  scenes::Scene scene;
  scene.meshes.push_back(scenes::makeBox(glm::vec3(0.5f)));
  scene.meshes.push_back(scenes::makeSphere(0.3f));
  scene.textures.push_back(solidTexture("a", glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)));
  scene.textures.push_back(solidTexture("b", glm::vec4(0.0f, 1.0f, 0.0f, 1.0f)));
  scene.materials.push_back(
      material("a", glm::vec3(0.1f), glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(0.0f)));
  scene.materials.push_back(
      material("b", glm::vec3(0.2f), glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(0.0f)));
  for (int i = 0; i < 4; ++i) {
    const int t = i % 2, m = (i / 2) % 2;
    scene.objects.push_back(object("o" + std::to_string(i), m, t, {translate({i - 1.5, 0, 0})}, t));
  }
  scene.cameras.push_back(frontCamera());
  FrameStats stats;
  render(scene, 32, 32, {}, &stats);
  EXPECT_EQ(stats.counters.programs, 1);
  EXPECT_EQ(stats.counters.textures, 2);
  EXPECT_EQ(stats.counters.vertexArrays, 3);
  EXPECT_EQ(stats.counters.buffers, 3);
  EXPECT_EQ(stats.counters.enables, 4);
  EXPECT_EQ(stats.drawCalls, 4);
  EXPECT_EQ(stats.clears, 1);
}

// The street frame: phong, edge, sky, phong again for the glass is the fewest programs the
// E1-E18 order allows; stencil and blending each go on and off once.
TEST_F(FrameTest, StreetFrameNeedsFourProgramsAndOneClear) {
  const scenes::Scene scene =
      scenes::loadScene(TRUELIGHT_SOURCE_DIR "/scenes/street/street.json", "night");
  FrameStats stats;
  render(scene, 160, 90, {}, &stats);
  EXPECT_EQ(stats.counters.programs, 4);
  EXPECT_EQ(stats.counters.enables, 4 + 2 + 2);
  EXPECT_EQ(stats.clears, 1);
  EXPECT_LE(stats.counters.textures, static_cast<int>(scene.textures.size()) + 2);
}

}  // namespace
}  // namespace truelight::raster_gl::testing
