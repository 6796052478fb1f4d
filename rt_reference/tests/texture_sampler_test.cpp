#include "truelight/rt_reference/texture_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_scenes.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::rt {
namespace {

using testing::image;

// Texel (x, y) of a 4x2 image holds (x, y, 10x + y, 1), so every lookup names its texels.
glm::vec4 numbered(int x, int y) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(10 * x + y), 1.0f};
}

void expectNear(const glm::dvec4& a, const glm::dvec4& b, double tolerance = 1e-12) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << "channel " << c;
}

TEST(TextureSampler, NearestReadsTheTexelUnderTheCoordinate) {
  const scenes::Image img = image(4, 2, numbered);
  // s = 0.3 -> u = 1.2 -> column 1; t = 0.8 -> v = 1.6 -> row 1 (v = 0 is row 0).
  expectNear(sampleLevel(img, scenes::Wrap::ClampToEdge, scenes::Filter::Nearest, {0.3, 0.8}),
             {1, 1, 11, 1});
  // REPEAT: s = -0.1 -> u = -0.4 -> column -1 = 3; CLAMP: s = 1.2 -> column 3.
  expectNear(sampleLevel(img, scenes::Wrap::Repeat, scenes::Filter::Nearest, {-0.1, 0.1}),
             {3, 0, 30, 1});
  expectNear(sampleLevel(img, scenes::Wrap::ClampToEdge, scenes::Filter::Nearest, {1.2, 0.1}),
             {3, 0, 30, 1});
}

TEST(TextureSampler, LinearWeighsTheFourTexelsAroundTheCoordinate) {
  const scenes::Image img = image(4, 2, numbered);
  // At a texel centre: the texel itself.
  expectNear(sampleLevel(img, scenes::Wrap::Repeat, scenes::Filter::Linear, {1.5 / 4, 0.5 / 2}),
             {1, 0, 10, 1});
  // u = 2.0, v = 1.0: halfway between columns 1, 2 and rows 0, 1.
  expectNear(sampleLevel(img, scenes::Wrap::ClampToEdge, scenes::Filter::Linear, {0.5, 0.5}),
             {1.5, 0.5, 15.5, 1});
  // REPEAT at s = 0: halfway between columns 3 and 0.
  expectNear(sampleLevel(img, scenes::Wrap::Repeat, scenes::Filter::Linear, {0.0, 0.25}),
             {1.5, 0, 15, 1});
  // CLAMP_TO_EDGE at s = 0: column 0 only.
  expectNear(sampleLevel(img, scenes::Wrap::ClampToEdge, scenes::Filter::Linear, {0.0, 0.25}),
             {0, 0, 0, 1});
}

// A lookup moved by less than a texel can read texels outside its own footprint: the 4x4 block
// around it bounds the change, where the footprint's own spread (0 on a flat patch next to a
// bright texel) does not.
glm::vec4 oneBrightTexel(int x, int y) {
  return glm::vec4(x == 5 && y == 5 ? 1.0f : 0.0f);
}

glm::vec4 pseudoRandom(int x, int y) {
  const float v = static_cast<float>((x * 7919 + y * 104729) % 97) / 96.0f;
  return {v, 1.0f - v, 0.5f * v, 1.0f};
}

TEST(TextureSampler, NeighbourhoodSpreadBoundsALookupMovedByUnderATexel) {
  const scenes::Image bright = image(8, 8, oneBrightTexel);
  const glm::dvec2 flat(3.5 / 8, 3.5 / 8);  // a texel centre: footprint columns and rows 3, 4
  expectNear(linearFootprintSpread(bright, scenes::Wrap::Repeat, flat), glm::dvec4(0.0));
  expectNear(linearNeighbourhoodSpread(bright, scenes::Wrap::Repeat, flat), glm::dvec4(1.0));
  expectNear(linearNeighbourhoodSpread(bright, scenes::Wrap::Repeat, {1.5 / 8, 1.5 / 8}),
             glm::dvec4(0.0));
  // Moved by d texels (d < 1 along each axis), a LINEAR lookup changes by at most
  // (|du| + |dv|) x the neighbourhood's spread, with either wrap mode.
  const scenes::Image noisy = image(8, 8, pseudoRandom);
  for (const scenes::Wrap wrap : {scenes::Wrap::Repeat, scenes::Wrap::ClampToEdge}) {
    for (int k = 0; k < 200; ++k) {
      const glm::dvec2 st((k % 17) / 16.0 + 0.013, (k % 13) / 12.0 + 0.007);
      const glm::dvec2 d(((k * 37) % 199) / 100.0 - 0.99, ((k * 53) % 199) / 100.0 - 0.99);
      const glm::dvec4 bound =
          (std::abs(d.x) + std::abs(d.y)) * linearNeighbourhoodSpread(noisy, wrap, st);
      const glm::dvec4 a = sampleLevel(noisy, wrap, scenes::Filter::Linear, st);
      const glm::dvec4 b =
          sampleLevel(noisy, wrap, scenes::Filter::Linear, st + d / glm::dvec2(8.0, 8.0));
      for (int c = 0; c < 4; ++c) EXPECT_LE(std::abs(a[c] - b[c]), bound[c] + 1e-12) << k;
    }
  }
}

// The table gives the function's value bit for bit, wherever the coordinate lies: inside,
// outside on either side (clamped or wrapped many times over), exactly on texel boundaries, and
// for sizes that are and are not powers of two, down to one texel.
TEST(TextureSampler, NeighbourhoodTableIsTheSpreadBitForBit) {
  const int sizes[][2] = {{1, 1}, {1, 5}, {3, 5}, {4, 2}, {8, 8}, {7, 16}};
  for (const auto& size : sizes) {
    const scenes::Image img = image(size[0], size[1], pseudoRandom);
    for (const scenes::Wrap wrap : {scenes::Wrap::Repeat, scenes::Wrap::ClampToEdge}) {
      const NeighbourhoodSpreadTable table(img, wrap);
      scenes::Texture texture;  // for the footprint origin a LINEAR lookup reports
      texture.sampler = {wrap, scenes::Filter::Linear, false, 0.0f};
      texture.levels = {img};
      int checked = 0;
      for (int i = -70; i <= 70; ++i) {
        for (int j = -70; j <= 70; j += 3) {
          // Steps of a quarter texel of a 4-wide image, and a little off them.
          for (const double jitter : {0.0, 1e-9, -1e-9, 0.37}) {
            const glm::dvec2 st((i + jitter) / 16.0, (j - jitter) / 12.0);
            const glm::dvec4 want = linearNeighbourhoodSpread(img, wrap, st);
            const glm::dvec4 got = table.at(st);
            const glm::dvec4 byFootprint =
                table.atFootprint(TextureAt(texture, st).level(0).footprint);
            for (int c = 0; c < 4; ++c) {
              ASSERT_EQ(want[c], got[c])
                  << size[0] << "x" << size[1] << " wrap " << static_cast<int>(wrap) << " st "
                  << st.x << ", " << st.y << " channel " << c;
              ASSERT_EQ(want[c], byFootprint[c])
                  << "by the footprint's origin, st " << st.x << ", " << st.y << " channel " << c;
            }
            ++checked;
          }
        }
      }
      EXPECT_GT(checked, 10000);
      // Coordinates a floor cannot take to an int read the origin's block, as the function does.
      for (const double odd : {std::numeric_limits<double>::quiet_NaN(), 1e300, -1e300}) {
        const glm::dvec4 want = linearNeighbourhoodSpread(img, wrap, {odd, 0.3});
        const glm::dvec4 got = table.at({odd, 0.3});
        for (int c = 0; c < 4; ++c) EXPECT_EQ(want[c], got[c]);
      }
    }
  }
  // One bright texel shows in exactly the 4x4 blocks that hold it.
  const NeighbourhoodSpreadTable bright(image(8, 8, oneBrightTexel), scenes::Wrap::Repeat);
  EXPECT_EQ(bright.at({3.5 / 8, 3.5 / 8}), glm::dvec4(1.0));
  EXPECT_EQ(bright.at({1.5 / 8, 1.5 / 8}), glm::dvec4(0.0));
}

// linearLevel, the reference's one-level path, is a LINEAR lookup and its footprint's spread bit
// for bit, and what TextureAt gives for level 0 wherever lambda <= 0 (magnification).
TEST(TextureSampler, LinearLevelIsTheLookupItsSpreadAndTextureAtsLevel) {
  for (const auto& size : {glm::ivec2(1, 1), glm::ivec2(3, 5), glm::ivec2(8, 8)}) {
    const scenes::Image img = image(size.x, size.y, pseudoRandom);
    for (const scenes::Wrap wrap : {scenes::Wrap::Repeat, scenes::Wrap::ClampToEdge}) {
      scenes::Texture texture;
      texture.sampler = {wrap, scenes::Filter::Linear, true, 0.0f};
      texture.levels = scenes::buildMipChain(img);
      for (int i = -40; i <= 40; ++i) {
        const glm::dvec2 st(i / 16.0 + 0.003, (i * 7 % 23) / 11.0 - 0.9);
        const TextureAt::Level l = linearLevel(img, wrap, st);
        const glm::dvec4 value = sampleLevel(img, wrap, scenes::Filter::Linear, st);
        const glm::dvec4 spread = linearFootprintSpread(img, wrap, st);
        const TextureAt at(texture, st);
        for (int c = 0; c < 4; ++c) {
          ASSERT_EQ(l.value[c], value[c]) << st.x << ", " << st.y;
          ASSERT_EQ(l.spread[c], spread[c]) << st.x << ", " << st.y;
          ASSERT_EQ(l.value[c], at.sample(-0.5)[c]) << st.x << ", " << st.y;
          ASSERT_EQ(l.value[c], at.sample(0.0)[c]) << st.x << ", " << st.y;
        }
        ASSERT_EQ(l.footprint, at.level(0).footprint);
      }
    }
  }
}

// LinearFootprintCache gives linearLevel bit for bit: along a walk across an 8x8 image (and over
// its borders, where the wrap modes read different texels) under one image and wrap mode (each
// footprint met for a few steps), then each lookup of the walk asked for twice (the second in the
// kept footprint) under each image and wrap mode in turn (the same origin, another key).
TEST(TextureSampler, LinearFootprintCacheIsLinearLevel) {
  const scenes::Image first = image(8, 8, pseudoRandom);
  scenes::Image second = first;
  for (float& v : second.texels) v = 1.0f - v;
  const std::pair<const scenes::Image*, scenes::Wrap> keys[] = {
      {&first, scenes::Wrap::Repeat},
      {&first, scenes::Wrap::ClampToEdge},
      {&second, scenes::Wrap::ClampToEdge},
      {&second, scenes::Wrap::Repeat}};
  LinearFootprintCache cache;
  // Steps of 0.1 texel along s, 0.3 along t.
  const auto walk = [](int i) { return glm::dvec2(-0.1 + i * 0.1 / 8, 1.1 - i * 0.3 / 8); };
  for (int i = 0; i < 120; ++i) {
    const TextureAt::Level want = linearLevel(first, scenes::Wrap::Repeat, walk(i));
    const TextureAt::Level got = cache.level(first, scenes::Wrap::Repeat, walk(i));
    for (int c = 0; c < 4; ++c) ASSERT_EQ(got.value[c], want.value[c]) << "step " << i;
    ASSERT_EQ(got.footprint, want.footprint) << "step " << i;
  }
  for (int i = 0; i < 120; ++i) {
    const glm::dvec2 st = walk(i);
    for (const auto& [img, wrap] : keys) {
      const TextureAt::Level want = linearLevel(*img, wrap, st);
      for (int again = 0; again < 2; ++again) {
        const TextureAt::Level got = cache.level(*img, wrap, st);
        for (int c = 0; c < 4; ++c) {
          ASSERT_EQ(got.value[c], want.value[c]) << "lookup " << i;
          ASSERT_EQ(got.spread[c], want.spread[c]) << "lookup " << i;
        }
        ASSERT_EQ(got.footprint, want.footprint) << "lookup " << i;
      }
    }
  }
}

// TextureAt's levels: each the level's own lookup, the same when read again from its cache, the
// levels past the cache's 16 computed on each read; a level that does not exist is refused.
TEST(TextureSampler, TextureAtLevelsAreTheLevelsLookupsCachedOrNot) {
  scenes::Texture texture;
  texture.sampler = {scenes::Wrap::Repeat, scenes::Filter::Linear, true, 0.0f};
  texture.levels = scenes::buildMipChain(image(1 << 17, 1, pseudoRandom));
  ASSERT_EQ(texture.levels.size(), 18u);  // more levels than TextureAt caches
  const glm::dvec2 st(0.3712, 0.25);
  const TextureAt at(texture, st);
  for (int pass = 0; pass < 2; ++pass) {
    for (int level = 17; level >= 0; --level) {  // 17 and 16 use the overflow slot in turn
      const glm::dvec4 expected =
          sampleLevel(texture.levels[level], texture.sampler.wrap, texture.sampler.filter, st);
      const TextureAt::Level& l = at.level(level);
      for (int c = 0; c < 4; ++c) ASSERT_EQ(l.value[c], expected[c]) << "level " << level;
    }
  }
  EXPECT_THROW(at.level(-1), std::out_of_range);
  EXPECT_THROW(at.level(18), std::out_of_range);
  EXPECT_THROW(TextureAt(texture, st).level(18), std::out_of_range);  // before any level is read
}

TEST(TextureSampler, TrilinearBetweenLevelsAndClampedAtTheLast) {
  scenes::Texture texture;
  texture.sampler = {scenes::Wrap::Repeat, scenes::Filter::Linear, true, 0.0f};
  texture.levels = scenes::buildMipChain(image(4, 2, numbered));
  ASSERT_EQ(texture.levels.size(), 3u);  // 4x2, 2x1, 1x1
  const glm::dvec2 st{0.125, 0.25};      // level 0: the centre of texel (0, 0)
  const glm::dvec4 level0 =
      sampleLevel(texture.levels[0], texture.sampler.wrap, texture.sampler.filter, st);
  const glm::dvec4 level1 =
      sampleLevel(texture.levels[1], texture.sampler.wrap, texture.sampler.filter, st);
  expectNear(level0, {0, 0, 0, 1});
  // Level 1 texel 0 = mean of columns 0-1 = (0.5, 0.5, 5.5); at u = 0.25 it blends with texel 1
  // (2.5, 0.5, 25.5) by 0.75/0.25 under REPEAT (u - 0.5 = -0.25).
  expectNear(level1, 0.75 * glm::dvec4(0.5, 0.5, 5.5, 1) + 0.25 * glm::dvec4(2.5, 0.5, 25.5, 1),
             1e-6);
  expectNear(sampleTexture(texture, st, -2.0), level0);  // magnification: level 0
  expectNear(sampleTexture(texture, st, 0.25), 0.75 * level0 + 0.25 * level1, 1e-6);
  expectNear(sampleTexture(texture, st, 1.0), level1, 1e-6);
  expectNear(sampleTexture(texture, st, 7.0), glm::dvec4(texture.levels[2].texel(0, 0)), 1e-6);
}

TEST(TextureSampler, LevelOfDetailFollowsEquation8Point7AndTheBias) {
  scenes::Texture texture;
  texture.levels = {image(64, 32, numbered)};
  // 1/16 of s per pixel along x: 4 texels per pixel; along y 1/32 of t: 1 texel.
  const UvDerivatives d{{1.0 / 16, 0.0}, {0.0, 1.0 / 32}};
  EXPECT_DOUBLE_EQ(scaleFactor(texture.levels[0], d), 4.0);
  EXPECT_DOUBLE_EQ(levelOfDetail(texture, 4.0), 2.0);
  texture.sampler.lodBias = -0.5f;
  EXPECT_DOUBLE_EQ(levelOfDetail(texture, 4.0), 1.5);
  // Diagonal derivatives: exact sqrt(2) * 2, bounds max = 2 and sum = 4.
  const UvDerivatives diagonal{{2.0 / 64, 2.0 / 32}, {0.0, 0.0}};
  EXPECT_DOUBLE_EQ(scaleFactor(texture.levels[0], diagonal), std::sqrt(8.0));
  EXPECT_DOUBLE_EQ(scaleFactorBounds(texture.levels[0], diagonal).low, 2.0);
  EXPECT_DOUBLE_EQ(scaleFactorBounds(texture.levels[0], diagonal).high, 4.0);
  // Bit for bit the larger of the two lengths, each with its own square root (equation 8.7 as
  // written), over derivatives of every magnitude and NaN.
  std::uint64_t state = 12345;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 200000; ++i) {
    const auto component = [&] {
      const double r = next();
      if (r < 0.01) return nan;
      return (next() - 0.5) * std::exp2(std::floor(next() * 60.0) - 40.0);
    };
    const UvDerivatives g{{component(), component()}, {component(), component()}};
    const double ux = 64.0 * g.dx.x, vx = 32.0 * g.dx.y, uy = 64.0 * g.dy.x, vy = 32.0 * g.dy.y;
    const double want = std::max(std::sqrt(ux * ux + vx * vx), std::sqrt(uy * uy + vy * vy));
    const double got = scaleFactor(texture.levels[0], g);
    ASSERT_TRUE(std::memcmp(&want, &got, sizeof want) == 0 || (std::isnan(want) && std::isnan(got)))
        << i << ": " << want << " against " << got;
  }
}

TEST(TextureSampler, CubemapFacesFollowTable8Point19) {
  struct Case {
    glm::dvec3 direction;
    int face;
    glm::dvec2 st;
  };
  // (s, t) = ((sc/|ma| + 1)/2, (tc/|ma| + 1)/2) with the table's sc, tc per face.
  const Case cases[] = {
      {{1, 0.5, 0.25}, 0, {0.375, 0.25}},   // +X: sc = -rz, tc = -ry
      {{-1, 0.5, 0.25}, 1, {0.625, 0.25}},  // -X: sc = +rz, tc = -ry
      {{0.5, 1, 0.25}, 2, {0.75, 0.625}},   // +Y: sc = +rx, tc = +rz
      {{0.5, -1, 0.25}, 3, {0.75, 0.375}},  // -Y: sc = +rx, tc = -rz
      {{0.5, 0.25, 1}, 4, {0.75, 0.375}},   // +Z: sc = +rx, tc = -ry
      {{0.5, 0.25, -1}, 5, {0.25, 0.375}},  // -Z: sc = -rx, tc = -ry
  };
  for (const Case& c : cases) {
    const CubeFaceCoordinates got = cubeFaceCoordinates(c.direction);
    EXPECT_EQ(got.face, c.face);
    EXPECT_DOUBLE_EQ(got.st.x, c.st.x) << "face " << c.face;
    EXPECT_DOUBLE_EQ(got.st.y, c.st.y) << "face " << c.face;
  }
}

TEST(TextureSampler, NearestBoundaryDistanceInTexels) {
  const scenes::Image img = image(4, 2, numbered);
  EXPECT_NEAR(nearestTexelBoundaryDistance(img, scenes::Wrap::Repeat, {0.26, 0.25}), 0.04, 1e-12);
  // Under CLAMP_TO_EDGE the image border is no boundary: the nearest one is u = 1.
  EXPECT_NEAR(nearestTexelBoundaryDistance(img, scenes::Wrap::ClampToEdge, {0.01, 0.25}), 0.5,
              1e-12);
}

}  // namespace
}  // namespace truelight::rt
