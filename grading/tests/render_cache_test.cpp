// The reference cache: memory hits, the byte budget, entries on disk read back exactly, written
// at once or when reused, corrupt entries rendered again; and the scene digest.
#include "truelight/grading/render_cache.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "truelight/grading/content_hash.hpp"
#include "truelight/grading/temp_dir.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::grading {
namespace {

images::LayeredImage image(float value) {
  images::LayeredImage out(8, 4);
  out.addLayer("color", {"R", "G", "B", "A"});
  out.addLayer("mask", {"Y"});
  for (std::size_t i = 0; i < 32; ++i) {
    out.channel("color.R")[i] = value + static_cast<float>(i) * 1e-7f;
    out.channel("mask.Y")[i] = static_cast<float>(i % 3);
  }
  return out;
}

bool same(const images::LayeredImage& a, const images::LayeredImage& b) {
  if (a.channelNames() != b.channelNames()) return false;
  for (const auto& name : a.channelNames()) {
    if (std::vector<float>(a.channel(name).begin(), a.channel(name).end()) !=
        std::vector<float>(b.channel(name).begin(), b.channel(name).end()))
      return false;
  }
  return true;
}

TEST(RenderCacheTest, RendersOnceAndReadsBackBitForBit) {
  TempDir dir;
  int renders = 0;
  const auto render = [&] {
    ++renders;
    return image(0.25f);
  };
  {
    RenderCache cache(dir.path() / "c", 1 << 20);
    EXPECT_TRUE(same(cache.get("k", 8, 4, render), image(0.25f)));
    EXPECT_TRUE(same(cache.get("k", 8, 4, render), image(0.25f)));
    EXPECT_EQ(renders, 1);
    EXPECT_EQ(cache.stats().memoryHits, 1);
  }
  RenderCache again(dir.path() / "c", 1 << 20);
  EXPECT_TRUE(same(again.get("k", 8, 4, render), image(0.25f)));
  EXPECT_EQ(renders, 1);
  EXPECT_EQ(again.stats().diskHits, 1);
  // Another size under the same key is not that entry.
  again.get("k", 4, 8, [&] {
    ++renders;
    images::LayeredImage i(4, 8);
    i.addLayer("color", {"R", "G", "B", "A"});
    return i;
  });
  EXPECT_EQ(renders, 2);
}

TEST(RenderCacheTest, CorruptEntriesAreRenderedAgain) {
  TempDir dir;
  RenderCache cache(dir.path(), 1 << 20);
  cache.get("k", 8, 4, [] { return image(0.5f); });
  const auto file = cache.fileFor("k");
  ASSERT_TRUE(std::filesystem::exists(file));
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const std::string& broken : {bytes.substr(0, bytes.size() / 2), std::string("junk"),
                                    bytes.substr(0, 30) + std::string(bytes.size() - 30, 'x')}) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << broken;
    RenderCache fresh(dir.path(), 1 << 20);
    int renders = 0;
    EXPECT_TRUE(same(fresh.get("k", 8, 4,
                               [&] {
                                 ++renders;
                                 return image(0.5f);
                               }),
                     image(0.5f)));
    EXPECT_EQ(renders, 1);
    EXPECT_EQ(fresh.stats().rebuilt, 1);
  }
}

TEST(RenderCacheTest, MemoryOnlyRendersNeverReachTheDisk) {
  TempDir dir;
  RenderCache cache(dir.path(), 1 << 20);
  int renders = 0;
  cache.get(
      "h", 8, 4,
      [&] {
        ++renders;
        return image(1.0f);
      },
      RenderCache::Persist::MemoryOnly);
  cache.get(
      "h", 8, 4,
      [&] {
        ++renders;
        return image(1.0f);
      },
      RenderCache::Persist::MemoryOnly);
  EXPECT_EQ(renders, 1);
  EXPECT_FALSE(std::filesystem::exists(cache.fileFor("h")));
}

TEST(RenderCacheTest, KeepsWithinItsMemoryBudget) {
  RenderCache cache("", 2 * 8 * 4 * 5 * sizeof(float));  // two images of 5 channels
  int renders = 0;
  for (const char* key : {"a", "b", "c", "a"})
    cache.get(key, 8, 4, [&] {
      ++renders;
      return image(0);
    });
  EXPECT_EQ(renders, 4);  // "a" was the oldest when "c" came
  cache.get("c", 8, 4, [&] {
    ++renders;
    return image(0);
  });
  EXPECT_EQ(renders, 4);
}

TEST(ContentHashTest, SceneDigestFollowsTheFileAndTheVariant) {
  const std::filesystem::path street =
      std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "scenes/street/street.json";
  const std::string day = sceneContentHash(scenes::loadScene(street, "default"));
  EXPECT_EQ(day, sceneContentHash(scenes::loadScene(street, "default")));
  EXPECT_NE(day, sceneContentHash(scenes::loadScene(street, "night")));
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

}  // namespace
}  // namespace truelight::grading
