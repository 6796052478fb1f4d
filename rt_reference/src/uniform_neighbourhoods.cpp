#include "truelight/rt_reference/uniform_neighbourhoods.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <cstring>

namespace truelight::rt {

namespace {

// Records i0 .. n - 1 one by one; kBytes > 0: the size known at compile time, so that memcmp is
// a few compares.
template <std::size_t kBytes>
void equalOneByOne(const unsigned char* a, const unsigned char* b, std::size_t recordBytes, int i0,
                   int n, std::uint64_t* bits) {
  const std::size_t size = kBytes > 0 ? kBytes : recordBytes;
  for (int i = i0; i < n; ++i) {
    const std::size_t offset = size * static_cast<std::size_t>(i);
    if (std::memcmp(a + offset, b + offset, size) == 0) {
      bits[i / 64] |= std::uint64_t{1} << (i % 64);
    }
  }
}

}  // namespace

void equalRecordBits(const void* a, const void* b, std::size_t recordBytes, int n,
                     std::uint64_t* bits) {
  const auto* pa = static_cast<const unsigned char*>(a);
  const auto* pb = static_cast<const unsigned char*>(b);
  const int words = (n + 63) / 64;
  for (int k = 0; k < words; ++k) bits[k] = 0;
  int i = 0;
#if defined(__AVX2__)
  if (recordBytes == 24) {
    // Four records are 12 eight-byte lanes, three vectors; record r is equal where its lanes
    // 3r, 3r + 1 and 3r + 2 all are.
    for (; i + 4 <= n; i += 4) {
      const unsigned char* ra = pa + 24 * static_cast<std::size_t>(i);
      const unsigned char* rb = pb + 24 * static_cast<std::size_t>(i);
      unsigned lanes = 0;
      for (int v = 0; v < 3; ++v) {
        const __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ra + 32 * v));
        const __m256i y = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(rb + 32 * v));
        const unsigned m = static_cast<unsigned>(
            _mm256_movemask_pd(_mm256_castsi256_pd(_mm256_cmpeq_epi64(x, y))));
        lanes |= m << (4 * v);
      }
      // Mostly all four are (an image's regions are wide): its bits at once.
      const unsigned all = lanes & (lanes >> 1) & (lanes >> 2);  // bit 3r: record r
      const unsigned records =
          lanes == 0xfffu ? 0xfu
                          : (all & 1u) | ((all >> 2) & 2u) | ((all >> 4) & 4u) | ((all >> 6) & 8u);
      bits[i / 64] |= static_cast<std::uint64_t>(records) << (i % 64);  // i % 4 == 0: one word
    }
  }
#endif
  if (recordBytes == 24) {
    equalOneByOne<24>(pa, pb, recordBytes, i, n, bits);
  } else {
    equalOneByOne<0>(pa, pb, recordBytes, i, n, bits);
  }
}

}  // namespace truelight::rt
