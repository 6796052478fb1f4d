#include "truelight/rt_reference/uniform_neighbourhoods.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace truelight::rt {
namespace {

// The definition: every pixel of the 3x3 neighbourhood (clipped at the border) equals the centre.
bool uniformByDefinition(const std::vector<int>& p, int w, int h, int x, int y) {
  for (int qy = std::max(y - 1, 0); qy <= std::min(y + 1, h - 1); ++qy) {
    for (int qx = std::max(x - 1, 0); qx <= std::min(x + 1, w - 1); ++qx) {
      if (p[static_cast<std::size_t>(qy) * w + qx] != p[static_cast<std::size_t>(y) * w + x]) {
        return false;
      }
    }
  }
  return true;
}

// Every pixel as the definition says, from every row a scan may start at (the edge pass starts
// one per TBB range).
void expectAsDefined(const std::vector<int>& p, int w, int h, int& uniform, int& mixed) {
  for (int first = 0; first < h; ++first) {
    UniformNeighbourhoods<int, std::equal_to<int>> scan(p.data(), w, h, first);
    for (int y = first; y < h; ++y) {
      if (y != first) scan.nextRow();
      for (int x = 0; x < w; ++x) {
        const bool want = uniformByDefinition(p, w, h, x, y);
        ASSERT_EQ(scan.uniform(x), want)
            << w << "x" << h << " first row " << first << " pixel " << x << "," << y;
        (want ? uniform : mixed) += 1;
      }
    }
  }
}

// One odd pixel: each of its eight neighbours differs from it alone, the four diagonal ones only
// diagonally; at the corners and sides of the image too.
TEST(UniformNeighbourhoods, OneOddPixelAnywhere) {
  int uniform = 0, mixed = 0;
  for (const int w : {1, 2, 5}) {
    for (const int h : {1, 3, 5}) {
      for (int i = 0; i < w * h; ++i) {
        std::vector<int> p(static_cast<std::size_t>(w) * h, 0);
        p[static_cast<std::size_t>(i)] = 1;
        expectAsDefined(p, w, h, uniform, mixed);
      }
    }
  }
  EXPECT_GT(uniform, 50);
  EXPECT_GT(mixed, 200);
}

// Images of few values in blocks (uniform regions and edges of every direction, a few odd
// pixels) of 8 sizes down to one pixel wide or high.
TEST(UniformNeighbourhoods, EveryPixelAsTheDefinitionFromEveryFirstRow) {
  std::uint64_t state = 7;
  const auto next = [&](int n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(n));
  };
  const int sizes[][2] = {{1, 1}, {1, 7}, {7, 1}, {2, 3}, {3, 2}, {5, 5}, {13, 9}, {40, 31}};
  int uniform = 0, mixed = 0;
  for (const auto& size : sizes) {
    const int w = size[0], h = size[1];
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<int> p(static_cast<std::size_t>(w) * h);
      const int block = 1 + next(4);
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          p[static_cast<std::size_t>(y) * w + x] = (x / block + y / block) % 2;
        }
      }
      for (int k = next(4); k > 0; --k) p[static_cast<std::size_t>(next(h)) * w + next(w)] = 2;
      SCOPED_TRACE("trial " + std::to_string(trial));
      expectAsDefined(p, w, h, uniform, mixed);
    }
  }
  EXPECT_GT(uniform, 1000);
  EXPECT_GT(mixed, 1000);
}

}  // namespace
}  // namespace truelight::rt
