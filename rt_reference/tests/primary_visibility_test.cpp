#include "truelight/rt_reference/primary_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "test_scenes.hpp"

namespace truelight::rt {
namespace {

// A square of side `size` in the plane z = `z`, facing +Z (testing::handBuiltSquare).
scenes::Scene squareScene(double size, double z) {
  scenes::Scene scene;
  scene.meshes.push_back(testing::handBuiltSquare(static_cast<float>(size / 2.0)));
  scene.materials.push_back({});
  scenes::Object object;
  object.name = "square";
  object.mesh = 0;
  object.material = 0;
  object.transform.push_back(testing::translate({0.0, 0.0, z}));
  scene.objects.push_back(object);
  return scene;
}

TEST(PrimaryVisibility, HitsExactlyWhereThePixelCentreLooksAtTheSquare) {
  const EmbreeDevice device;
  const scenes::Scene scene = squareScene(4.0, -5.0);
  const RayScene rayScene(device, scene);
  const int size = 64;
  const CameraModel camera(testing::originCamera(90.0), size, size);
  const auto hits = tracePrimaryVisibility(rayScene, camera);
  ASSERT_EQ(hits.size(), static_cast<std::size_t>(size * size));
  int covered = 0;
  for (int row = 0; row < size; ++row) {
    for (int column = 0; column < size; ++column) {
      const PrimaryHit& hit = hits[row * size + column];
      // With fovY 90 and a square image, the square (half-side 2 at depth 5) spans
      // |ndc| < 0.4; pixel centres are never exactly on its edge at this size.
      const double ndcX = 2.0 * (column + 0.5) / size - 1.0;
      const double ndcY = 1.0 - 2.0 * (row + 0.5) / size;
      const bool inside = std::abs(ndcX) < 0.4 && std::abs(ndcY) < 0.4;
      ASSERT_EQ(hit.surface, inside ? 0 : -1) << "pixel " << column << "," << row;
      if (!inside) continue;
      ++covered;
      // The distance to the plane z = -5 along the unit ray.
      const double expected = 5.0 * std::sqrt(1.0 + ndcX * ndcX + ndcY * ndcY);
      EXPECT_NEAR(hit.t, expected, 1e-5 * expected);
    }
  }
  EXPECT_GT(covered, 0);
}

TEST(PrimaryVisibility, ClipsAtTheNearAndFarPlanes) {
  const EmbreeDevice device;
  for (double z : {-0.05, -150.0}) {
    const scenes::Scene scene = squareScene(400.0, z);
    const RayScene rayScene(device, scene);
    const CameraModel camera(testing::originCamera(60.0), 16, 16);
    for (const PrimaryHit& hit : tracePrimaryVisibility(rayScene, camera)) {
      EXPECT_EQ(hit.surface, -1) << "square at z = " << z << " should be clipped";
    }
  }
}

TEST(PrimaryVisibility, IdenticalOnOneAndTwoThreads) {
  const EmbreeDevice device;
  const scenes::Scene scene = squareScene(4.0, -5.0);
  const RayScene rayScene(device, scene);
  const CameraModel camera(testing::originCamera(70.0), 203,
                           101);  // sizes not multiples of the tile
  std::vector<PrimaryHit> one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = tracePrimaryVisibility(rayScene, camera);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = tracePrimaryVisibility(rayScene, camera);
  }
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(PrimaryHit)), 0);
}

// Into a buffer of another size whose entries all hold a hit: every entry is rewritten, the
// misses included, so the result is the fresh one byte for byte.
TEST(PrimaryVisibility, IntoAReusedBufferEqualsAFreshOne) {
  const EmbreeDevice device;
  const scenes::Scene scene = squareScene(4.0, -5.0);
  const RayScene rayScene(device, scene);
  const CameraModel camera(testing::originCamera(90.0), 67, 45);
  const std::vector<PrimaryHit> fresh = tracePrimaryVisibility(rayScene, camera);
  std::vector<PrimaryHit> reused(100, PrimaryHit{7, 3, 0.25f, 0.5f, 2.0f});
  tracePrimaryVisibility(rayScene, camera, reused);
  ASSERT_EQ(reused.size(), fresh.size());
  EXPECT_EQ(std::memcmp(reused.data(), fresh.data(), fresh.size() * sizeof(PrimaryHit)), 0);
  const auto misses =
      std::count_if(fresh.begin(), fresh.end(), [](const PrimaryHit& h) { return h.surface < 0; });
  EXPECT_GT(misses, 0);  // the misses had a hit in the buffer before
  std::fill(reused.begin(), reused.end(), PrimaryHit{7, 3, 0.25f, 0.5f, 2.0f});
  tracePrimaryVisibility(rayScene, camera, reused);
  EXPECT_EQ(std::memcmp(reused.data(), fresh.data(), fresh.size() * sizeof(PrimaryHit)), 0);
}

}  // namespace
}  // namespace truelight::rt
