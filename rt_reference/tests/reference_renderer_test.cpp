#include "truelight/rt_reference/reference_renderer.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <glm/gtc/matrix_transform.hpp>

#include "test_scenes.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::rt {
namespace {

using namespace testing;
namespace layers = images::layers;

constexpr double kExact = 2e-6;  // float outputs of order 1

// A square of side 4 at z = -5 facing the camera, lit by a sun travelling along -Z (head on).
scenes::Scene headOnSquare(glm::vec3 ambient, glm::vec3 diffuse) {
  scenes::Scene scene = emptyScene();
  const int mesh = addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  const int mat = addMaterial(scene, material(ambient, diffuse, glm::vec3(0.0f)));
  addObject(scene, "square", mesh, mat, facingCamera(-5.0));
  scene.lights.globalAmbient = {0.05f, 0.1f, 0.15f};
  scenes::DirectionalLight sun;
  sun.ambient = glm::vec3(0.2f);
  sun.diffuse = glm::vec3(0.7f);
  sun.specular = glm::vec3(0.0f);
  sun.direction = {0.0f, 0.0f, -1.0f};
  scene.lights.sun = sun;
  return scene;
}

// A spot at `position` (world space) shining along `direction`; `colours`: its ambient, diffuse
// and specular colours, grey.
scenes::SpotLight spotLight(const char* name, glm::vec3 position, glm::vec3 direction,
                            float openingAngleDegrees, glm::vec3 colours) {
  scenes::SpotLight spot;
  spot.name = name;
  spot.ambient = glm::vec3(colours[0]);
  spot.diffuse = glm::vec3(colours[1]);
  spot.specular = glm::vec3(colours[2]);
  spot.position = position;
  spot.direction = direction;
  spot.openingAngleDegrees = openingAngleDegrees;
  return spot;
}

TEST(ReferenceRenderer, PlaneLitHeadOnBySunHasItsExactColour) {
  const glm::vec3 ka(0.3f, 0.5f, 0.7f), kd(0.9f, 0.6f, 0.2f);
  const scenes::Scene scene = headOnSquare(ka, kd);
  const images::LayeredImage image = renderReference(scene, 0, 33, 33, {});
  // N.L = 1 lands on the top cel band (floor(4) / 4 = 1): ga ka + sun.ambient ka + sun.diffuse kd.
  const glm::dvec3 expected = glm::dvec3(scene.lights.globalAmbient) * glm::dvec3(ka) +
                              0.2 * glm::dvec3(ka) + 0.7 * glm::dvec3(kd);
  int covered = 0;
  for (int y = 0; y < 33; ++y) {
    for (int x = 0; x < 33; ++x) {
      if (value(image, "object.id", x, y) < 0) continue;
      ++covered;
      const glm::dvec4 c = pixel(image, layers::kColor, x, y);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], expected[k], kExact) << x << "," << y;
      EXPECT_EQ(c.a, 1.0);
      EXPECT_NEAR(value(image, "normal.Z", x, y), 1.0, 1e-7);
      EXPECT_NEAR(value(image, "position.Z", x, y), -5.0, 1e-6);
    }
  }
  // fovY 90 at depth 5: the square spans |ndc| < 0.4 of 33 pixels, 13 columns and rows.
  EXPECT_EQ(covered, 13 * 13);
}

// x^s magnifies the rounding of x by s: the highlight of a very shiny surface is flagged
// ill-conditioned (mask bit kSpecularPower), its dark surroundings and an ordinary shininess are
// not.
TEST(ReferenceRenderer, VeryShinyHighlightIsMaskedAsIllConditioned) {
  const auto powerBits = [](float shininess, int x, int y) {
    scenes::Scene scene = headOnSquare(glm::vec3(0.1f), glm::vec3(0.1f));
    scene.materials[0].specular = glm::vec3(1.0f);
    scene.materials[0].shininess = shininess;
    scene.lights.sun->specular = glm::vec3(1.0f);
    const images::LayeredImage image = renderReference(scene, 0, 33, 33, {});
    return static_cast<unsigned>(value(image, "mask.Y", x, y)) & layers::mask::kSpecularPower;
  };
  EXPECT_NE(powerBits(10000.0f, 16, 16), 0u);  // the highlight's centre: x^s near 1
  EXPECT_EQ(powerBits(10000.0f, 11, 11), 0u);  // 5 pixels off the axis: x^s below 1e-30
  EXPECT_EQ(powerBits(300.0f, 16, 16), 0u);    // below s = 419 nothing is flagged
}

// At the terminator (N.L within 1e-4 of 0) rounding decides whether a light's specular term is
// on: the colour range layers hold both sides. The square lit by a sun travelling along it (N.L =
// 0 everywhere): its range, and the ranges of the sun tilted just above and just below the
// surface (N.L = +-5e-5, nominally on and off), must contain the colours of both tilted suns,
// and the highlight must widen the first visibly.
TEST(ReferenceRenderer, TerminatorRangeHoldsBothSidesOfIt) {
  const auto render = [](float tilt) {
    scenes::Scene scene = headOnSquare(glm::vec3(0.2f), glm::vec3(0.6f));
    scene.materials[0].specular = glm::vec3(1.0f);
    scene.materials[0].shininess = 2.0f;
    scene.lights.sun->specular = glm::vec3(1.0f);
    scene.lights.sun->direction = {1.0f, 0.0f, -tilt};  // tilt > 0: the lit side
    ReferenceSettings settings;
    settings.celLevels = 0;  // the plain highlight (4 cel bands would round it to 0 here)
    return renderReference(scene, 0, 33, 33, settings);
  };
  const images::LayeredImage grazing = render(0.0f), lit = render(5e-5f), dark = render(-5e-5f);
  int flagged = 0;
  double widest = 0.0;
  for (int y = 0; y < 33; ++y) {
    for (int x = 0; x < 33; ++x) {
      if (value(grazing, "object.id", x, y) < 0) continue;
      const unsigned bits = static_cast<unsigned>(value(grazing, "mask.Y", x, y));
      ASSERT_NE(bits & layers::mask::kTerminator, 0u) << x << "," << y;
      ++flagged;
      // Each render's range holds both sides' colours (N.L = +-5e-5 is flagged too).
      for (const images::LayeredImage* range : {&grazing, &lit, &dark}) {
        const glm::dvec4 low = pixel(*range, layers::kColorLodMin, x, y);
        const glm::dvec4 high = pixel(*range, layers::kColorLodMax, x, y);
        for (const images::LayeredImage* side : {&lit, &dark}) {
          const glm::dvec4 c = pixel(*side, layers::kColor, x, y);
          for (int k = 0; k < 3; ++k) {
            EXPECT_LE(low[k], c[k] + 1e-6) << x << "," << y;
            EXPECT_GE(high[k], c[k] - 1e-6) << x << "," << y;
          }
        }
        if (range == &grazing) widest = std::max(widest, high.r - low.r);
      }
    }
  }
  EXPECT_EQ(flagged, 13 * 13);
  EXPECT_GT(widest, 0.05);  // the highlight on the square's left half (R.O up to 0.37, s = 2)
}

// A spot in the square's plane, shining along it, meets every point at the terminator (N.L = 0).
// Within its reach every point is flagged; a spot beyond the attenuation's end (10 units) adds its
// ambient term only, on either side of the terminator, so nothing is flagged there and the range
// is the colour itself.
TEST(ReferenceRenderer, SpotBeyondItsAttenuationSetsNoTerminatorBit) {
  const auto render = [](float spotX) {
    scenes::Scene scene = headOnSquare(glm::vec3(0.2f), glm::vec3(0.6f));
    scene.lights.sun.reset();
    scene.materials[0].specular = glm::vec3(1.0f);
    scene.materials[0].shininess = 2.0f;
    scene.lights.spots.push_back(
        spotLight("grazing", {spotX, 0.0f, -5.0f}, {1.0f, 0.0f, 0.0f}, 80.0f, {0.1f, 0.5f, 1.0f}));
    ReferenceSettings settings;
    settings.celLevels = 0;
    return renderReference(scene, 0, 33, 33, settings);
  };
  // The square spans x and y in [-2, 2]: the spot 3 to 7.3 units from it, then 11 to 15.1.
  const images::LayeredImage nearSpot = render(-5.0f), farSpot = render(-13.0f);
  int covered = 0, nearFlagged = 0;
  for (int y = 0; y < 33; ++y) {
    for (int x = 0; x < 33; ++x) {
      if (value(farSpot, "object.id", x, y) < 0) continue;
      ++covered;
      const unsigned nearBits = static_cast<unsigned>(value(nearSpot, "mask.Y", x, y));
      if (nearBits & layers::mask::kTerminator) ++nearFlagged;
      const unsigned farBits = static_cast<unsigned>(value(farSpot, "mask.Y", x, y));
      EXPECT_EQ(farBits & layers::mask::kTerminator, 0u) << x << "," << y;
      EXPECT_EQ(pixel(farSpot, layers::kColorLodMin, x, y), pixel(farSpot, layers::kColor, x, y));
      EXPECT_EQ(pixel(farSpot, layers::kColorLodMax, x, y), pixel(farSpot, layers::kColor, x, y));
    }
  }
  EXPECT_EQ(covered, 13 * 13);
  EXPECT_EQ(nearFlagged, covered);
}

// A thin slab far away (60 x 60 m at 50 m): its front and back faces are 0.02 apart, a fraction of
// a depth-buffer step at 50 m with a near plane of 1e-4 (0.9 m), so the back face may win the depth
// test (no face culling) and its pixels are ill-conditioned, although both faces are of one object.
// With a near plane of 0.1 the step is under a millimetre: nothing is flagged.
TEST(ReferenceRenderer, ThinObjectFightsWithItselfAtATinyNearPlane) {
  const auto depthBits = [](double near) {
    scenes::Scene scene = headOnSquare(glm::vec3(0.3f), glm::vec3(0.6f));
    scene.objects.clear();
    const int box = addMesh(scene, scenes::makeBox({60.0f, 60.0f, 0.02f}));
    addObject(scene, "slab", box, 0, {translate({0.0, 0.0, -50.0})});
    scene.cameras[0].near = near;
    const images::LayeredImage image = renderReference(scene, 0, 17, 17, {});
    int flagged = 0;
    for (int y = 6; y <= 10; ++y) {
      for (int x = 6; x <= 10; ++x) {
        EXPECT_GE(value(image, "object.id", x, y), 0.0f);
        flagged +=
            (static_cast<unsigned>(value(image, "mask.Y", x, y)) & layers::mask::kDepth) != 0;
      }
    }
    return flagged;
  };
  EXPECT_EQ(depthBits(1e-4), 25);
  EXPECT_EQ(depthBits(0.1), 0);
}

// A square 1e-5 behind a larger one (a decal on the wrong side of a wall): at 10 m a depth step
// is 6e-5 (near 0.1, far 100), so the depth test may let the decal through wherever it lies
// behind the wall, and exactly those pixels are flagged. Every pixel shows the wall's lower
// triangle (its diagonal is off the image): the packets left of the decal are clear and
// remembered (fightWindowsClear's ClearBox), and a clear box reused beyond what it covers would
// miss the decal's first columns.
TEST(ReferenceRenderer, HiddenDecalFightsExactlyWhereItLies) {
  scenes::Scene scene = emptyScene();  // fovY 90 at the origin
  const int m = addMaterial(scene, material(glm::vec3(0.5f), glm::vec3(0.0f), glm::vec3(0.0f)));
  addObject(scene, "wall", addMesh(scene, handBuiltSquare(60.0f)), m,
            {translate({-40.0, 0.0, -10.0})});
  addObject(scene, "decal", addMesh(scene, handBuiltSquare(2.0f)), m,
            {translate({5.0, 0.0, -10.00001})});
  const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
  // The decal spans x in [3, 7], y in [-2, 2] at depth 10: pixels [41.6, 54.4] x [25.6, 38.4].
  int flagged = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool behindDecal = x + 0.5 > 41.6 && x + 0.5 < 54.4 && y + 0.5 > 25.6 && y + 0.5 < 38.4;
      const unsigned bits = static_cast<unsigned>(value(image, "mask.Y", x, y));
      EXPECT_EQ((bits & layers::mask::kDepth) != 0, behindDecal) << x << "," << y;
      flagged += behindDecal;
    }
  }
  EXPECT_EQ(flagged, 12 * 12);
}

// A triangle that covers no pixel centre, one edge 0.005 px beside the centre of pixel (32, 32):
// no ray through a centre meets it, but a rasterizer's vertex snapping may cover that centre, so
// the pixel is flagged; 0.05 px away, or hidden behind a wall, nothing is. The background is a
// wall whose diagonal passes far from there (its two triangles differ in id, which the neighbour
// passes would see).
int sliverEdgePixels(double gap, bool hidden) {
  scenes::Scene scene = emptyScene();  // fovY 90 at the origin, 64x64
  const int m = addMaterial(scene, material(glm::vec3(0.5f), glm::vec3(0.0f), glm::vec3(0.0f)));
  // Screen point (x, y) at depth 5: X = 5 (2x / 64 - 1), Y = 5 (1 - 2y / 64).
  const auto at = [](double x, double y) {
    scenes::Vertex v;
    v.position = {static_cast<float>(5.0 * (2.0 * x / 64.0 - 1.0)),
                  static_cast<float>(5.0 * (1.0 - 2.0 * y / 64.0)), -5.0f};
    return v;
  };
  scenes::Mesh sliver;
  sliver.vertices = {at(32.5 + gap, 32.2), at(32.5 + gap, 32.8), at(32.9, 32.5)};
  sliver.indices = {0, 1, 2};
  addObject(scene, "sliver", addMesh(scene, sliver), m, {});
  scenes::Mesh wall;
  for (auto [x, y] :
       {std::pair{-100.0f, -100.0f}, {300.0f, -100.0f}, {300.0f, 100.0f}, {-100.0f, 100.0f}}) {
    scenes::Vertex v;
    v.position = {x, y, hidden ? -2.0f : -10.0f};
    v.normal = {0.0f, 0.0f, 1.0f};
    wall.vertices.push_back(v);
  }
  wall.indices = {0, 1, 2, 0, 2, 3};
  addObject(scene, "wall", addMesh(scene, wall), m, {});
  const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
  int sliverPixels = 0, flagged = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      sliverPixels += value(image, "object.id", x, y) == 0.0f;
      const unsigned bits = static_cast<unsigned>(value(image, "mask.Y", x, y));
      if (bits & layers::mask::kEdge) {
        ++flagged;
        EXPECT_TRUE(x == 32 && y == 32) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(sliverPixels, 0);  // no centre sees it
  return flagged;
}

TEST(ReferenceRenderer, SubPixelTriangleNearACentreIsFlagged) {
  EXPECT_EQ(sliverEdgePixels(0.005, false), 1);
  EXPECT_EQ(sliverEdgePixels(0.05, false), 0);
  EXPECT_EQ(sliverEdgePixels(0.005, true), 0);  // hidden: the probe ray meets the wall
}

// A thin wedge along row 32 that covers no centre: its apex and its top edge 0.005 px below the
// centres of row 32 from column 20 on, widening to 0.3 px far off the image's right side. Built
// whole in front of the eye, or as the part of a triangle that reaches behind the eye which GL
// keeps after clipping at the near plane: the same 44 centres are flagged either way.
int wedgeFlags(bool throughNearPlane) {
  scenes::Scene scene = emptyScene();  // fovY 90, near 0.1, 64x64
  const int m = addMaterial(scene, material(glm::vec3(0.5f), glm::vec3(0.0f), glm::vec3(0.0f)));
  const auto viewPoint = [](double x, double y, double depth) {
    return glm::dvec3(depth * (2.0 * x / 64.0 - 1.0), depth * (1.0 - 2.0 * y / 64.0), -depth);
  };
  const glm::dvec3 apex = viewPoint(20.0, 32.505, 5.0);
  const glm::dvec3 top = viewPoint(3000.0, 32.505, 0.2), bottom = viewPoint(3000.0, 32.805, 0.2);
  // Through the near plane: the same edges carried on to depth -4.8 (behind the eye).
  const double k = throughNearPlane ? 2.0 : 1.0;
  scenes::Mesh wedge;
  for (const glm::dvec3& p : {apex, apex + k * (top - apex), apex + k * (bottom - apex)}) {
    scenes::Vertex v;
    v.position = glm::vec3(p);
    wedge.vertices.push_back(v);
  }
  wedge.indices = {0, 1, 2};
  addObject(scene, "wedge", addMesh(scene, wedge), m, {});
  const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
  int flagged = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      EXPECT_LT(value(image, "object.id", x, y), 0.0f) << x << "," << y;  // no centre sees it
      if (static_cast<unsigned>(value(image, "mask.Y", x, y)) & layers::mask::kEdge) {
        ++flagged;
        EXPECT_EQ(y, 32) << x;
      }
    }
  }
  return flagged;
}

TEST(ReferenceRenderer, ThinWedgeIsFlaggedAlsoWhereClippedAtTheNearPlane) {
  EXPECT_EQ(wedgeFlags(false), 44);
  EXPECT_EQ(wedgeFlags(true), 44);
}

TEST(ReferenceRenderer, PixelOutsideEveryConeIsAmbientOnly) {
  scenes::Scene scene = headOnSquare(glm::vec3(0.4f), glm::vec3(1.0f));
  scene.lights.sun.reset();
  scenes::SpotLight spot = spotLight("away", {0.0f, 0.0f, -1.0f}, {0.0f, 1.0f, 0.0f}, 30.0f,
                                     {0.5f, 1.0f, 1.0f});  // up, away from the square
  spot.exponent = 2.0f;
  scene.lights.spots.push_back(spot);
  const images::LayeredImage image = renderReference(scene, 0, 17, 17, {});
  const glm::dvec4 c = pixel(image, layers::kColor, 8, 8);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], 0.4 * scene.lights.globalAmbient[k], kExact);
}

// A narrow spot (2 degrees) from the eye onto the square: its cone-edge bit is set exactly where
// cos gamma is within kConeTolerance (1e-4) of cos delta, a ring about 4 px wide through 128 x 128
// pixels of a 10-degree view; inside the ring and outside it, where the packets lie wholly inside
// or outside the cone, nothing is set.
TEST(ReferenceRenderer, SpotConeEdgeBitIsTheRingWhereItsCosineIsNear) {
  scenes::Scene scene = headOnSquare(glm::vec3(0.4f), glm::vec3(1.0f));
  scene.lights.sun.reset();
  scene.cameras[0].fovYDegrees = 10.0;
  scenes::SpotLight spot =
      spotLight("narrow", glm::vec3(0.0f), {0.0f, 0.0f, -1.0f}, 2.0f, {0.1f, 1.0f, 0.0f});
  spot.exponent = 2.0f;
  scene.lights.spots.push_back(spot);
  const images::LayeredImage image = renderReference(scene, 0, 128, 128, {});
  const double cosDelta = std::cos(glm::radians(2.0f));  // as the shared spotCone rounds it
  int flagged = 0, inside = 0;
  for (int y = 0; y < 128; ++y) {
    for (int x = 0; x < 128; ++x) {
      ASSERT_GE(value(image, "object.id", x, y), 0.0f);
      const glm::dvec3 p(value(image, "position.X", x, y), value(image, "position.Y", x, y),
                         value(image, "position.Z", x, y));
      const double off = std::abs(-p.z / glm::length(p) - cosDelta);  // axis (0, 0, 1)
      if (std::abs(off - 1e-4) < 2e-6) continue;  // at the band's edge: the position is a float
      const unsigned bits = static_cast<unsigned>(value(image, "mask.Y", x, y));
      EXPECT_EQ((bits & layers::mask::kSpotCone) != 0, off < 1e-4) << x << "," << y;
      flagged += off < 1e-4;
      inside += -p.z / glm::length(p) > cosDelta + 1e-4;
    }
  }
  EXPECT_GT(flagged, 300);
  EXPECT_GT(inside, 1000);
}

scenes::Texture constantTexture(glm::vec4 value) {
  scenes::Texture texture;
  texture.name = "constant";
  scenes::Image img;
  img.width = img.height = 1;
  img.texels = {value.r, value.g, value.b, value.a};
  texture.levels = {img};
  return texture;
}

// Ambient light only (global ambient 1): a surface's colour is its ambient times its texture.
scenes::Scene glassScene() {
  scenes::Scene scene = emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  const int plane = addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  const int behind = addMaterial(scene, material({0.2f, 0.4f, 0.6f}, glm::vec3(0.0f), {}));
  addObject(scene, "behind", plane, behind, facingCamera(-6.0));
  scene.textures.push_back(constantTexture({1.0f, 1.0f, 1.0f, 0.25f}));
  scene.textures.push_back(constantTexture({1.0f, 1.0f, 1.0f, 0.5f}));
  const int red = addMaterial(scene, material({0.9f, 0.1f, 0.1f}, glm::vec3(0.0f), {}));
  const int blue = addMaterial(scene, material({0.1f, 0.1f, 0.9f}, glm::vec3(0.0f), {}));
  // Added nearest first: the frame must still draw the far one first.
  const int nearGlass = addObject(scene, "near", plane, red, facingCamera(-3.0));
  const int farGlass = addObject(scene, "far", plane, blue, facingCamera(-4.0));
  scene.objects[nearGlass].glass = scene.objects[farGlass].glass = true;
  scene.objects[nearGlass].texture = 0;
  scene.objects[farGlass].texture = 1;
  return scene;
}

glm::dvec4 blendOver(glm::dvec4 src, glm::dvec4 dst) {
  return src.a * src + (1.0 - src.a) * dst;
}

TEST(ReferenceRenderer, GlassPixelIsTheBlendFormulaOverWhatLiesBehind) {
  const scenes::Scene scene = glassScene();
  const images::LayeredImage image = renderReference(scene, 0, 17, 17, {});
  const glm::dvec4 behind(0.2, 0.4, 0.6, 1.0);
  const glm::dvec4 far(0.1, 0.1, 0.9, 0.5), near(0.9, 0.1, 0.1, 0.25);
  const glm::dvec4 expected = blendOver(near, blendOver(far, behind));
  // (8, 8) looks along the squares' diagonals, shared by their two triangles: still one
  // fragment per square.
  for (auto [x, y] : {std::pair{8, 8}, {6, 9}}) {
    const glm::dvec4 c = pixel(image, layers::kColor, x, y);
    const glm::dvec4 sorted = pixel(image, layers::kGlassSorted, x, y);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(c[k], expected[k], kExact) << x << "," << y << " channel " << k;
      EXPECT_NEAR(sorted[k], expected[k], kExact) << x << "," << y << " channel " << k;
    }
  }
  EXPECT_TRUE(static_cast<unsigned>(value(image, "mask.Y", 8, 8)) & layers::mask::kGlass);
  // The auxiliary layers take the last glass drawn, the near one (blending is colour only).
  EXPECT_EQ(value(image, "object.id", 8, 8), 1.0f);
}

TEST(ReferenceRenderer, GlassSortedByObjectCentreCanDifferFromPerPixelSorting) {
  scenes::Scene scene = glassScene();
  // Tilt the far pane by 60 degrees: its centre stays farther, so it is drawn first, but its top
  // comes in front of the near pane, which then fails the depth test there (depth writes on);
  // sorted per pixel, the near pane would have been blended under it.
  scene.objects[2].transform = {rotate({1.0, 0.0, 0.0}, 90.0), rotate({1.0, 0.0, 0.0}, 60.0),
                                translate({0.0, 0.0, -4.0})};
  const images::LayeredImage image = renderReference(scene, 0, 33, 33, {});
  int differing = 0;
  for (int y = 0; y < 33; ++y) {
    for (int x = 0; x < 33; ++x) {
      const glm::dvec4 c = pixel(image, layers::kColor, x, y);
      const glm::dvec4 s = pixel(image, layers::kGlassSorted, x, y);
      if (glm::length(c - s) > 1e-6) ++differing;
    }
  }
  EXPECT_GT(differing, 0);
}

// A sphere of radius 1 at depth 4, outlined, in front of a wall; and a second, not outlined.
scenes::Scene outlineScene() {
  scenes::Scene scene = emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  const int sphere = addMesh(scene, scenes::makeSphere(1.0f, 48, 24));
  const int wall = addMesh(scene, scenes::makePlane({40.0f, 40.0f}));
  const int white = addMaterial(scene, material(glm::vec3(1.0f), glm::vec3(0.0f), {}));
  addObject(scene, "wall", wall, white, facingCamera(-12.0));
  const int outlined = addObject(scene, "outlined", sphere, white, {translate({-1.5, 0.0, -4.0})});
  scene.objects[outlined].outlined = true;
  addObject(scene, "plain", sphere, white, {translate({1.5, 0.0, -4.0})});
  return scene;
}

// The distance from `centre` to the ray through pixel (x, y).
double rayDistance(const CameraModel& camera, int x, int y, glm::dvec3 centre) {
  const glm::dvec3 d = glm::normalize(camera.rayThrough(x + 0.5, y + 0.5).direction);
  return glm::length(centre - glm::dot(centre, d) * d);
}

TEST(ReferenceRenderer, OutlinePixelsAreBlackAndOnlyAroundOutlinedObjects) {
  const scenes::Scene scene = outlineScene();
  const int size = 256;
  const images::LayeredImage image = renderReference(scene, 0, size, size, {});
  const CameraModel camera(scene.cameras[0], size, size);
  int ring = 0;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const glm::dvec4 c = pixel(image, layers::kColor, x, y);
      const bool black = c.r == 0.0 && c.g == 0.0 && c.b == 0.0 && c.a == 1.0;
      const double outlinedDistance = rayDistance(camera, x, y, {-1.5, 0.0, -4.0});
      // The 48-segment shell (radius 1.05) lies between 1.05 cos(7.5 deg) and 1.05.
      if (outlinedDistance > 1.002 && outlinedDistance < 1.04) {
        EXPECT_TRUE(black) << x << "," << y;
        EXPECT_EQ(value(image, "object.id", x, y), 1.0f);
        ++ring;
      } else if (outlinedDistance < 0.98 || outlinedDistance > 1.06) {
        EXPECT_FALSE(black) << x << "," << y;
      }
    }
  }
  EXPECT_GT(ring, 200);
}

TEST(ReferenceRenderer, SkyPixelsAreTheCubemapTexel) {
  scenes::Scene scene = emptyScene();
  scenes::Cubemap cube;
  cube.name = "sky";
  for (int face = 0; face < 6; ++face) {
    cube.faces[face] = image(2, 2, [](int, int) { return glm::vec4(0.0f); });
    for (int i = 0; i < 4; ++i) {
      const float texel = static_cast<float>(face) + 0.1f * static_cast<float>(i);
      for (int c = 0; c < 3; ++c) cube.faces[face].texels[4 * i + c] = texel;
      cube.faces[face].texels[4 * i + 3] = 1.0f;
    }
  }
  scene.cubemaps.push_back(cube);
  scene.skybox = 0;
  // Looking down -Z the image centre is the -Z face's centre, where its four texels meet; a
  // ray through the centre of the -Z face's texel (0, 0), i.e. s = t = 0.25, reads it alone.
  const images::LayeredImage image = renderReference(scene, 0, 2, 2, {});
  // fovY 90, 2x2: pixel (0, 0) looks along (-0.5, 0.5, -1): -Z face, sc = -rx -> s = 0.75,
  // tc = -ry -> t = 0.25: texel (1, 0), read alone.
  const glm::dvec4 c = pixel(image, layers::kColor, 0, 0);
  EXPECT_NEAR(c.r, 5.1, 1e-6);
  EXPECT_EQ(value(image, "object.id", 0, 0), -1.0f);
}

TEST(ReferenceRenderer, MipmappedPlaneReadsTheLevelItsScaleFactorNames) {
  // A 64x64 one-texel checker on a square of side 2 facing the camera (fovY 90, 64x64): at
  // depth d every pixel covers d texels, so lambda = log2(d) exactly (affine uv).
  scenes::Scene scene = emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  scenes::Texture checker;
  checker.name = "checker";
  checker.sampler = {scenes::Wrap::Repeat, scenes::Filter::Linear, true, 0.0f};
  checker.levels = scenes::buildMipChain(
      image(64, 64, [](int x, int y) { return glm::vec4(static_cast<float>((x + y) % 2)); }));
  scene.textures.push_back(checker);
  const int mesh = addMesh(scene, scenes::makePlane({2.0f, 2.0f}));
  const int flat = addMaterial(scene, material(glm::vec3(1.0f), glm::vec3(0.0f), {}));
  const int o = addObject(scene, "square", mesh, flat, facingCamera(-1.0));
  scene.objects[o].texture = 0;
  // Depth 1: lambda 0, pixel centres on texel centres: the checker itself.
  {
    const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
    for (int y = 0; y < 64; y += 7) {
      for (int x = 0; x < 64; x += 5) {
        EXPECT_NEAR(pixel(image, layers::kColor, x, y).r, (x + y) % 2, 1e-6) << x << "," << y;
      }
    }
  }
  // Depth 1 with bias 1, and depth 2: lambda 1, level 1 is uniform grey.
  scene.textures[0].sampler.lodBias = 1.0f;
  for (double depth : {1.0, 2.0}) {
    scene.objects[o].transform = facingCamera(-depth);
    if (depth == 2.0) scene.textures[0].sampler.lodBias = 0.0f;
    const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
    for (int x = 16; x < 48; x += 3) {
      EXPECT_NEAR(pixel(image, layers::kColor, x, 32).r, 0.5, 1e-6) << x << " depth " << depth;
    }
  }
  // Depth 1.5: lambda = log2(1.5), a blend of the checker and grey; the LOD layers straddle it.
  scene.objects[o].transform = facingCamera(-1.5);
  const images::LayeredImage image = renderReference(scene, 0, 64, 64, {});
  const double low = pixel(image, layers::kColorLodMin, 32, 32).r;
  const double high = pixel(image, layers::kColorLodMax, 32, 32).r;
  const double nominal = pixel(image, layers::kColor, 32, 32).r;
  EXPECT_LE(std::min(low, high), nominal + 1e-7);
  EXPECT_GE(std::max(low, high), nominal - 1e-7);
}

TEST(ReferenceRenderer, EveryHitProjectsBackOntoItsPixelCentre) {
  const scenes::Scene scene = scenes::loadScene(
      std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "default");
  const int w = 160, h = 90;
  const int cameraIndex = scene.findCamera("close");
  const images::LayeredImage image = renderReference(scene, cameraIndex, w, h, {});
  // The rasterizer's projection (GLM, as a TP2 student builds it).
  const scenes::Camera& c = scene.cameras[cameraIndex];
  const glm::dmat4 projection =
      glm::perspective(glm::radians(c.fovYDegrees), double(w) / h, c.near, c.far);
  int checked = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const glm::dvec3 n(value(image, "normal.X", x, y), value(image, "normal.Y", x, y),
                         value(image, "normal.Z", x, y));
      if (value(image, "object.id", x, y) < 0 || glm::length(n) < 0.5) continue;  // outlines
      const glm::dvec4 p(value(image, "position.X", x, y), value(image, "position.Y", x, y),
                         value(image, "position.Z", x, y), 1.0);
      const glm::dvec4 clip = projection * p;
      const double wx = (clip.x / clip.w + 1.0) * 0.5 * w;
      const double wy = (1.0 - clip.y / clip.w) * 0.5 * h;
      EXPECT_NEAR(wx, x + 0.5, 1e-3) << x << "," << y;
      EXPECT_NEAR(wy, y + 0.5, 1e-3) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, w * h / 2);
}

TEST(ReferenceRenderer, IdenticalBytesOnOneAndTwoThreads) {
  const scenes::Scene scene =
      scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "night");
  ReferenceSettings settings;
  settings.samplesPerAxis = 2;
  const auto render = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    return renderReference(scene, 0, 203, 101, settings);  // not multiples of the tile
  };
  const images::LayeredImage one = render(1), two = render(2);
  ASSERT_EQ(one.channelNames(), two.channelNames());
  for (const std::string& name : one.channelNames()) {
    const auto& a = one.channel(name);
    const auto& b = two.channel(name);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << name;
  }
}

// Rendering into an image that holds another frame (another camera, same size) must overwrite
// every channel of every pixel: the sky, where nothing is drawn, included.
TEST(ReferenceRenderer, RenderingIntoAUsedImageLeavesNothingOfTheLastFrame) {
  const scenes::Scene scene =
      scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "night");
  const ReferenceRenderer renderer(scene, {});
  const int close = scene.findCamera("close"), above = scene.findCamera("above");
  const images::LayeredImage fresh = renderer.render(close, 160, 90);
  images::LayeredImage reused = renderer.render(above, 160, 90);
  const float* before = reused.channel("color.R").data();
  renderer.render(close, 160, 90, reused);
  EXPECT_EQ(reused.channel("color.R").data(), before) << "the image's memory was not reused";
  ASSERT_EQ(fresh.channelNames(), reused.channelNames());
  for (const std::string& name : fresh.channelNames()) {
    const auto& a = fresh.channel(name);
    const auto& b = reused.channel(name);
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << name;
  }
  images::LayeredImage other(4, 4);  // another layout is replaced
  renderer.render(close, 160, 90, other);
  EXPECT_EQ(other.channelNames(), fresh.channelNames());
  EXPECT_EQ(other.channel("mask.Y"), fresh.channel("mask.Y"));
}

TEST(ReferenceRenderer, RefusesBadInputWithAClearMessage) {
  scenes::Scene scene = headOnSquare(glm::vec3(1.0f), glm::vec3(1.0f));
  EXPECT_THROW(renderReference(scene, 0, 0, 10, {}), std::invalid_argument);
  EXPECT_THROW(renderReference(scene, 0, 10, 16385, {}), std::invalid_argument);
  EXPECT_THROW(renderReference(scene, 3, 10, 10, {}), std::invalid_argument);
  ReferenceSettings spp;
  spp.samplesPerAxis = 0;
  EXPECT_THROW(renderReference(scene, 0, 10, 10, spp), std::invalid_argument);
  scene.cameras[0].fovYDegrees = 0.0;
  EXPECT_THROW(renderReference(scene, 0, 10, 10, {}), std::invalid_argument);
  scene.cameras[0].fovYDegrees = 90.0;
  scene.cameras[0].position.y = std::numeric_limits<double>::infinity();
  EXPECT_THROW(renderReference(scene, 0, 10, 10, {}), std::invalid_argument);
  scene.cameras[0].position.y = 0.0;
  scene.objects[0].glass = scene.objects[0].outlined = true;
  try {
    renderReference(scene, 0, 10, 10, {});
    ADD_FAILURE() << "a glass outlined object was accepted";
  } catch (const UnsupportedScene& e) {
    EXPECT_NE(std::string(e.what()).find("square"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truelight::rt

namespace truelight::rt {
namespace {

TEST(ReferenceRenderer, SupersamplingAveragesStratifiedSamples) {
  // A square over a black background: inside, every sample sees the square; on its edge the
  // mean lies between the two colours; and spp 1 adds no layer.
  scenes::Scene scene = testing::emptyScene();
  scene.lights.globalAmbient = glm::vec3(1.0f);
  const int mesh = testing::addMesh(scene, scenes::makePlane({4.0f, 4.0f}));
  const int white =
      testing::addMaterial(scene, testing::material(glm::vec3(1.0f), glm::vec3(0.0f), {}));
  testing::addObject(scene, "square", mesh, white, testing::facingCamera(-5.0, 0.3, 0.0));
  EXPECT_FALSE(renderReference(scene, 0, 20, 20, {}).hasChannel("colorSupersampled.R"));
  ReferenceSettings settings;
  settings.samplesPerAxis = 4;
  const images::LayeredImage image = renderReference(scene, 0, 20, 20, settings);
  EXPECT_NEAR(testing::value(image, "colorSupersampled.R", 10, 10), 1.0, 1e-6);
  EXPECT_NEAR(testing::value(image, "colorSupersampled.R", 0, 0), 0.0, 1e-6);
  // The square's right edge at x = 2.3 (depth 5, fovY 90, 20 px): ndc 0.46, pixel 14.6.
  const float edge = testing::value(image, "colorSupersampled.R", 14, 10);
  EXPECT_NEAR(edge, 0.5, 0.01);  // 2 of 4 sample columns fall inside (14.125, 14.375 < 14.6)
}

}  // namespace
}  // namespace truelight::rt
