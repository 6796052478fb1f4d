#include "truelight/rt_reference/uniform_neighbourhoods.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace truelight::rt {
namespace {

// A pixel of the edge pass's size (24 bytes, the size equalRecordBits compares four at a time),
// its value in one field of six.
struct Wide {
  std::int32_t v[6];
  friend bool operator!=(const Wide& a, const Wide& b) {
    return !std::equal(std::begin(a.v), std::end(a.v), std::begin(b.v));
  }
};

// The definition: every pixel of the 3x3 neighbourhood (clipped at the border) equals the centre.
template <class T>
bool uniformByDefinition(const std::vector<T>& p, int w, int h, int x, int y) {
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
// one per TBB range); forEachMixed visits exactly the others, from left to right.
template <class T>
void expectAsDefined(const std::vector<T>& p, int w, int h, int& uniform, int& mixed) {
  for (int first = 0; first < h; ++first) {
    UniformNeighbourhoods<T> scan(p.data(), w, h, first);
    for (int y = first; y < h; ++y) {
      if (y != first) scan.nextRow();
      std::vector<int> want;
      for (int x = 0; x < w; ++x) {
        const bool same = uniformByDefinition(p, w, h, x, y);
        ASSERT_EQ(scan.uniform(x), same)
            << w << "x" << h << " first row " << first << " pixel " << x << "," << y;
        (same ? uniform : mixed) += 1;
        if (!same) want.push_back(x);
      }
      std::vector<int> visited;
      scan.forEachMixed([&](int x) { visited.push_back(x); });
      ASSERT_EQ(visited, want) << w << "x" << h << " first row " << first << " row " << y;
    }
  }
}

// The same image with each value in one of the six fields of a 24-byte pixel (the others 0).
std::vector<Wide> widened(const std::vector<int>& p, int field) {
  std::vector<Wide> out(p.size(), Wide{});
  for (std::size_t i = 0; i < p.size(); ++i) out[i].v[field] = p[i];
  return out;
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
        expectAsDefined(widened(p, i % 6), w, h, uniform, mixed);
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
  // Widths across 64 (one word of bits) and across four pixels (one AVX2 step).
  const int sizes[][2] = {{1, 1},  {1, 7},   {7, 1},  {2, 3},  {3, 2},  {5, 5},
                          {13, 9}, {40, 31}, {63, 3}, {64, 4}, {65, 5}, {130, 6}};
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
      expectAsDefined(widened(p, trial % 6), w, h, uniform, mixed);
    }
  }
  EXPECT_GT(uniform, 1000);
  EXPECT_GT(mixed, 1000);
}

// equalRecordBits against memcmp, record by record, for the sizes it special-cases (24 bytes,
// four at a time) and another: runs of every length up to 200 (across words and steps), records
// differing in one byte anywhere, and the bits beyond the run cleared (the words start all ones).
TEST(UniformNeighbourhoods, EqualRecordBitsIsMemcmpRecordByRecord) {
  std::uint64_t state = 11;
  const auto next = [&](int n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<int>((state >> 33) % static_cast<std::uint64_t>(n));
  };
  int equal = 0, unequal = 0;
  for (const std::size_t size : {std::size_t{24}, std::size_t{12}}) {
    for (int n = 0; n <= 200; ++n) {
      std::vector<unsigned char> a(size * n + 1), b;
      for (unsigned char& c : a) c = static_cast<unsigned char>(next(3));
      b = a;
      for (int i = 0; i < n; ++i) {
        if (next(2) == 0) b[size * i + next(static_cast<int>(size))] ^= 1u << next(8);
      }
      std::vector<std::uint64_t> bits((n + 63) / 64 + 1, ~std::uint64_t{0});
      equalRecordBits(a.data(), b.data(), size, n, bits.data());
      for (int i = 0; i < 64 * ((n + 63) / 64); ++i) {
        const bool want = i < n && std::memcmp(&a[size * i], &b[size * i], size) == 0;
        ASSERT_EQ((bits[i / 64] >> (i % 64)) & 1u, want ? 1u : 0u)
            << size << "-byte records, n " << n << ", record " << i;
        if (i < n) (want ? equal : unequal) += 1;
      }
      ASSERT_EQ(bits.back(), ~std::uint64_t{0}) << "a word beyond the run written, n " << n;
    }
  }
  EXPECT_GT(equal, 5000);
  EXPECT_GT(unequal, 5000);
}

}  // namespace
}  // namespace truelight::rt
