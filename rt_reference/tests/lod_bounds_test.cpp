// The LOD bounds alone, on a known footprint: a square filling a 16-pixel-wide image head-on,
// its texture coordinates 0..1 across it, so that one pixel spans width / 16 texels on each axis.
#include <cmath>

#include <gtest/gtest.h>

#include "frame_fixture.hpp"
#include "lod_bounds.hpp"
#include "test_scenes.hpp"
#include "triangle_cache.hpp"

namespace truelight::rt::detail {
namespace {

using testing::FrameFixture;

constexpr double kSlack = 1.0 / 16.0;  // GL's latitude on lambda (kLodSlack)

// The square x, y in [-1, 1] at depth 1 (fovY 90: the whole 16x16 image), uv 0..1, textured
// with a width x width texture.
scenes::Scene footprintScene(int width, bool mipmaps, float bias = 0.0f) {
  scenes::Scene scene = testing::emptyScene();
  scenes::Mesh mesh;
  mesh.name = "square";
  for (auto [x, y] : {std::pair{-1.0f, -1.0f}, {1.0f, -1.0f}, {1.0f, 1.0f}, {-1.0f, 1.0f}}) {
    scenes::Vertex v;
    v.position = {x, y, 0.0f};
    v.normal = {0.0f, 0.0f, 1.0f};
    v.uv = {0.5f * (x + 1.0f), 0.5f * (1.0f - y)};
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  const int m = testing::addMesh(scene, mesh);
  const int material =
      testing::addMaterial(scene, testing::material(glm::vec3(1.0f), glm::vec3(0.0f), {}));
  const int o = testing::addObject(scene, "square", m, material, {testing::translate({0, 0, -1})});
  scenes::Texture texture;
  texture.name = "t";
  texture.sampler.mipmaps = mipmaps;
  texture.sampler.lodBias = bias;
  texture.levels = {testing::image(width, width, [](int, int) { return glm::vec4(0.5f); })};
  scene.textures.push_back(texture);
  scene.objects[o].texture = 0;
  return scene;
}

TriangleData& squareData(const FrameFixture& fixture, TriangleCache& cache) {
  const Frame& f = fixture.frame();
  return cache.get(f, f.opaque, 0, 0, f.opaqueLooks[0]);
}

TEST(LodBounds, FourTexelsAPixelGiveLevelTwoWithinGlsBounds) {
  const FrameFixture fixture(footprintScene(64, true), 16, 16);
  const Frame& f = fixture.frame();
  TriangleCache cache;
  const scenes::Texture& texture = f.scene.textures[0];
  double lambda[3];
  levelsOfDetail(f, squareData(fixture, cache), texture, 10.5, 4.5, true, lambda);
  // rho = 64 / 16 = 4 exactly (the derivatives are exact for a head-on plane); GL's bounds on
  // the scale factor are max(m_u, m_v) = 4 and m_u + m_v = 8.
  EXPECT_NEAR(lambda[0], 2.0, 1e-12);
  EXPECT_NEAR(lambda[1], 2.0 - kSlack, 1e-12);
  EXPECT_NEAR(lambda[2], 3.0 + kSlack, 1e-12);
  // Without quads (no mipmaps): the nominal value -/+ the slack.
  levelsOfDetail(f, squareData(fixture, cache), texture, 10.5, 4.5, false, lambda);
  EXPECT_NEAR(lambda[0], 2.0, 1e-12);
  EXPECT_NEAR(lambda[1], 2.0 - kSlack, 1e-12);
  EXPECT_NEAR(lambda[2], 2.0 + kSlack, 1e-12);
}

TEST(LodBounds, BiasMovesEveryEnd) {
  const FrameFixture fixture(footprintScene(64, true, 0.5f), 16, 16);
  const Frame& f = fixture.frame();
  TriangleCache cache;
  double lambda[3];
  levelsOfDetail(f, squareData(fixture, cache), f.scene.textures[0], 3.5, 12.5, true, lambda);
  EXPECT_NEAR(lambda[0], 2.5, 1e-12);
  EXPECT_NEAR(lambda[1], 2.5 - kSlack, 1e-12);
  EXPECT_NEAR(lambda[2], 3.5 + kSlack, 1e-12);
}

TEST(LodBounds, MagnifiedPacketIsSeenWithoutTheLogarithm) {
  // 4 texels over 16 pixels: at most 0.25 + 0.25 texels a pixel, below 2^-(1/16): every end
  // of every range of the packet is <= 0.
  {
    const FrameFixture fixture(footprintScene(4, true), 16, 16);
    TriangleCache cache;
    EXPECT_TRUE(magnifiedAcrossPacket(fixture.frame(), squareData(fixture, cache),
                                      fixture.frame().scene.textures[0], 5.5, 5.5));
  }
  // 8 texels: m_u + m_v = 1 may give lambda up to 0 + the slack, above 0: not magnified.
  for (const int width : {8, 64}) {
    const FrameFixture fixture(footprintScene(width, true), 16, 16);
    TriangleCache cache;
    EXPECT_FALSE(magnifiedAcrossPacket(fixture.frame(), squareData(fixture, cache),
                                       fixture.frame().scene.textures[0], 5.5, 5.5))
        << width;
  }
}

TEST(LodBounds, GreatestLevelIsZeroOnlyWhereTheRangeEndsBelowZero) {
  for (const float bias : {0.0f, -0.75f, 1.5f}) {
    const FrameFixture fixture(footprintScene(64, true, bias), 16, 16);
    const Frame& f = fixture.frame();
    const scenes::Texture& texture = f.scene.textures[0];
    const double threshold = (*f.greatestLevelBelowZero)[0];
    EXPECT_NEAR(threshold, std::exp2(-(kSlack + bias)), 1e-5) << bias;
    for (double rho = threshold / 4.0; rho < threshold * 4.0; rho *= 1.0 + 1e-3) {
      const double exact = levelOfDetail(texture, rho) + kSlack;
      const double level = greatestLevel(f, texture, rho);
      if (rho < threshold) {
        EXPECT_EQ(level, 0.0) << rho;
        EXPECT_LT(exact, 0.0) << "the shortcut hides a range end above 0 at rho " << rho;
      } else {
        EXPECT_EQ(level, exact) << rho;
      }
    }
    // The magnified shortcut of the nominal level: 0 exactly where log2 gives <= 0.
    EXPECT_EQ(levelUnlessMagnified(texture, 0.5), bias <= 0.0f ? 0.0 : levelOfDetail(texture, 0.5));
    EXPECT_EQ(levelUnlessMagnified(texture, 2.0), levelOfDetail(texture, 2.0));
  }
}

}  // namespace
}  // namespace truelight::rt::detail
