#include "truelight/rt_reference/tile_cover.hpp"

#include <random>
#include <string>

#include <embree3/rtcore.h>
#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/rt_reference/packet_tracer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::rt {
namespace {

// Whether the ray the frame traces through image point (x, y), from the eye between the near and
// far planes, meets the set anywhere (traced on its own).
bool rayMeets(const RayScene& set, const CameraModel& camera, double x, double y) {
  return traceNearest(set, segmentOf(camera.rayThrough(x, y))).surface >= 0;
}

// Of the rays through 9 points of each pixel (corners, edge midpoints, centre), those that meet
// the set (`met`) and, of those, the ones in a tile the 4x4 cover leaves out (`missed`).
void countRaysOutside(const RayScene& set, const CameraModel& camera, const TileCover& cover,
                      long& met, long& missed) {
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      for (const double oy : {0.0, 0.5, 0.999}) {
        for (const double ox : {0.0, 0.5, 0.999}) {
          if (!rayMeets(set, camera, x + ox, y + oy)) continue;
          ++met;
          missed += cover.covers(x / 4, y / 4) ? 0 : 1;
        }
      }
    }
  }
}

// Every pixel, at its centre and at points near its corners (supersampled packets), whose ray
// meets the outline shells or the glass of the street lies in a covered tile, from every camera
// of the scene; and the cover leaves out part of the image (or it would save nothing).
TEST(TileCover, CoversEveryPixelWhoseRayMeetsTheSet) {
  const scenes::Scene scene =
      scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "night");
  const EmbreeDevice device;
  const RayScene shells(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::OutlineShells);
  const RayScene glass(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
  const int w = 160, h = 90, tile = 4;
  const double offsets[][2] = {{0.5, 0.5}, {0.01, 0.01}, {0.99, 0.01}, {0.01, 0.99}, {0.99, 0.99}};
  for (int c = 0; c < static_cast<int>(scene.cameras.size()); ++c) {
    const CameraModel camera(scene.cameras[c], w, h);
    for (const RayScene* set : {&shells, &glass}) {
      const TileCover cover(*set, camera, tile, tile);
      int met = 0;
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          for (const auto& o : offsets) {
            if (!rayMeets(*set, camera, x + o[0], y + o[1])) continue;
            ++met;
            ASSERT_TRUE(cover.covers(x / tile, y / tile))
                << "camera " << scene.cameras[c].name << ", pixel " << x << "," << y;
          }
        }
      }
      EXPECT_LT(cover.coveredFraction(), 1.0) << scene.cameras[c].name;
      if (set == &shells) {
        EXPECT_GT(met, 0) << scene.cameras[c].name;  // trees, lamps, car
      }
    }
  }
}

// Random cameras (fovY 60 and 170, near 0.5 and 1e-3, wide and square images), each with 20
// glass triangles, tiny and small, right at the eye and a little farther (some straddling the
// near plane): every ray through 9 points of each pixel that meets one lies in a covered tile.
TEST(TileCover, CoversRandomTrianglesAroundRandomCameras) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const EmbreeDevice device;
  long met = 0, missed = 0;
  double covered = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    scenes::Scene scene = testing::emptyScene();
    scenes::Camera& c = scene.cameras[0];
    c.fovYDegrees = trial % 3 == 0 ? 170.0 : 60.0;
    c.near = trial % 2 ? 1e-3 : 0.5;
    c.position = {static_cast<float>(u(rng) * 100), static_cast<float>(u(rng) * 10),
                  static_cast<float>(u(rng) * 100)};
    c.yawDegrees = u(rng) * 180;
    c.pitchDegrees = u(rng) * 80;
    const int m = testing::addMaterial(scene, {});
    for (int o = 0; o < 20; ++o) {
      scenes::Mesh mesh;
      const glm::dvec3 centre =
          glm::dvec3(c.position) + glm::dvec3(u(rng), u(rng), u(rng)) * (o % 2 ? 2.0 : 0.05);
      const double size = o % 3 == 0 ? 0.001 : 0.3;
      for (int k = 0; k < 3; ++k) {
        scenes::Vertex v;
        v.position = glm::vec3(centre + glm::dvec3(u(rng), u(rng), u(rng)) * size);
        mesh.vertices.push_back(v);
      }
      mesh.indices = {0, 1, 2};
      testing::addObject(scene, "pane", testing::addMesh(scene, mesh), m, {});
      scene.objects.back().glass = true;
    }
    const RayScene glass(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
    const int w = trial % 4 == 0 ? 200 : 64, h = trial % 4 == 0 ? 20 : 64;
    const CameraModel camera(c, w, h);
    const TileCover cover(glass, camera, 4, 4);
    covered += cover.coveredFraction() / 60.0;
    countRaysOutside(glass, camera, cover, met, missed);
  }
  EXPECT_EQ(missed, 0) << "of " << met << " rays that meet the glass";
  EXPECT_GT(met, 10000);     // the triangles are seen
  EXPECT_LT(covered, 0.75);  // and the cover leaves much of the images out
}

// Far from the origin float rounding moves what the rays meet: Embree takes the rays and the
// vertices in float and intersects in float, where a step is 1/4 m at 3e6 m, and triangles a metre
// away show up to about 16 pixels off their exact (double) image. The cover's rounding margin must
// hold them: every ray through 9 points of each pixel that meets one lies in a covered tile.
// Measured with the margin's rounding term replaced by a constant: 1 893 rays of these views fall
// outside with 1 pixel, 585 with 4, none with 16. (The real margin is far wider here: these
// covers cover the whole image.)
TEST(TileCover, CoversWhatFloatRoundingMovesFarFromTheOrigin) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const EmbreeDevice device;
  long met = 0, missed = 0;
  for (int trial = 0; trial < 40; ++trial) {
    scenes::Scene scene = testing::emptyScene();
    scenes::Camera& c = scene.cameras[0];
    c.fovYDegrees = 60.0;
    c.near = 1e-3;
    c.position = {static_cast<float>(3e6 + u(rng) * 1e5), static_cast<float>(u(rng) * 100),
                  static_cast<float>(-2e6 + u(rng) * 1e5)};
    c.yawDegrees = u(rng) * 180;
    c.pitchDegrees = u(rng) * 60;
    const CameraModel camera(c, 64, 64);
    const int m = testing::addMaterial(scene, {});
    const glm::dvec3 eye(camera.worldFromView()[3]);
    const glm::dvec3 ahead = glm::dmat3(camera.worldFromView()) * glm::dvec3(0.0, 0.0, -1.0);
    for (int o = 0; o < 10; ++o) {
      scenes::Mesh mesh;
      const glm::dvec3 centre =
          eye + ahead * (0.3 + 0.7 * (u(rng) + 1.0)) + glm::dvec3(u(rng), u(rng), u(rng)) * 0.3;
      for (int k = 0; k < 3; ++k) {
        scenes::Vertex v;
        v.position = glm::vec3(centre + glm::dvec3(u(rng), u(rng), u(rng)) * 0.05);
        mesh.vertices.push_back(v);
      }
      mesh.indices = {0, 1, 2};
      testing::addObject(scene, "pane", testing::addMesh(scene, mesh), m, {});
      scene.objects.back().glass = true;
    }
    const RayScene glass(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
    const TileCover cover(glass, camera, 4, 4);
    countRaysOutside(glass, camera, cover, met, missed);
  }
  EXPECT_EQ(missed, 0) << "of " << met << " rays that meet the glass";
  EXPECT_GT(met, 10000);
}

// A box around the eye is cut at the near plane: seen from inside, it covers the whole image;
// one wholly behind the eye covers nothing.
TEST(TileCover, ABoxAroundTheEyeCoversEverythingOneBehindItNothing) {
  scenes::Scene scene = testing::emptyScene();
  scenes::Mesh mesh;
  // Its bounding box is [-1, 1]^3, around the camera at the origin.
  for (const glm::vec3 p : {glm::vec3(-1.0f, -1.0f, -1.0f), glm::vec3(1.0f, 1.0f, 1.0f),
                            glm::vec3(-1.0f, 1.0f, -1.0f)}) {
    scenes::Vertex v;
    v.position = p;
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2};
  const int m = testing::addMesh(scene, mesh);
  testing::addObject(scene, "wall", m, testing::addMaterial(scene, {}), {});
  scene.objects.back().glass = true;
  const EmbreeDevice device;
  const RayScene glass(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
  const CameraModel camera(testing::originCamera(), 64, 48);
  EXPECT_EQ(TileCover(glass, camera, 4, 4).coveredFraction(), 1.0);
  scenes::Scene behind = scene;
  behind.objects.back().transform = {testing::translate({0.0, 0.0, 1.5})};  // z in 0.5 .. 2.5
  const RayScene behindGlass(device, behind, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
  EXPECT_EQ(TileCover(behindGlass, camera, 4, 4).coveredFraction(), 0.0);
}

// A small square straight ahead covers only the tiles around its projection.
TEST(TileCover, ASmallSquareCoversTheTilesAroundItsImage) {
  scenes::Scene scene = testing::emptyScene();
  scenes::Mesh mesh;
  for (auto [x, y] : {std::pair{-0.1f, -0.1f}, {0.1f, -0.1f}, {0.1f, 0.1f}, {-0.1f, 0.1f}}) {
    scenes::Vertex v;
    v.position = {x, y, 0.0f};
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  const int m = testing::addMesh(scene, mesh);
  testing::addObject(scene, "pane", m, testing::addMaterial(scene, {}),
                     {testing::translate({0.0, 0.0, -5.0})});
  scene.objects.back().glass = true;
  const EmbreeDevice device;
  const RayScene glass(device, scene, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass);
  // fovY 90 on 64x64: the square (half-side 0.1 at depth 5) spans |ndc| < 0.02, pixels 31.36 to
  // 32.64, widened by about a pixel: columns 30 to 33, tiles 7 and 8 of 16.
  const CameraModel camera(testing::originCamera(), 64, 64);
  const TileCover cover(glass, camera, 4, 4);
  for (int ty = 0; ty < 16; ++ty) {
    for (int tx = 0; tx < 16; ++tx) {
      EXPECT_EQ(cover.covers(tx, ty), (tx == 7 || tx == 8) && (ty == 7 || ty == 8))
          << tx << "," << ty;
    }
  }
}

}  // namespace
}  // namespace truelight::rt
