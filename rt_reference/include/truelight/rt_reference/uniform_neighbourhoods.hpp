// Which pixels of a row-major image have a uniform 3x3 neighbourhood (clipped at the image's
// border), row after row: the edge pass's first filter. A neighbourhood is uniform where each of
// its rows is (the pixel equal to its left and its right neighbour) and its middle column is;
// equality being transitive, that is all nine equal. Two comparisons a pixel, each row's results
// kept for the next rows, as bits: 64 pixels a word, so that the edge pass visits only the
// pixels that are not uniform.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace truelight::rt {

// Bit i of bits[i / 64] (least significant first): whether the `recordBytes` bytes of record i
// at `a` equal those at `b` (records side by side), for i < n; the other bits of the last word
// are 0. 24-byte records (the edge pass's ids) four at a time with AVX2 where the build has it.
void equalRecordBits(const void* a, const void* b, std::size_t recordBytes, int n,
                     std::uint64_t* bits);

// T compares as its bytes (no padding, no two representations of one value).
template <class T>
class UniformNeighbourhoods {
  static_assert(std::is_trivially_copyable_v<T> && std::has_unique_object_representations_v<T>,
                "pixels compare as their bytes");

 public:
  // From row firstRow on; pixels holds w x h values and outlives this.
  UniformNeighbourhoods(const T* pixels, int w, int h, int firstRow)
      : pixels_(pixels),
        w_(w),
        h_(h),
        y_(firstRow),
        words_((w + 63) / 64),
        above_(words_),
        here_(words_),
        below_(words_),
        up_(words_),
        down_(words_),
        uniform_(words_) {
    if (y_ > 0) {
      rowUniform(y_ - 1, above_);
      columnSame(y_ - 1, up_);
    }
    rowUniform(y_, here_);
    if (y_ + 1 < h_) {
      rowUniform(y_ + 1, below_);
      columnSame(y_, down_);
    }
    combine();
  }

  // Of the current row.
  bool uniform(int x) const { return (uniform_[x / 64] >> (x % 64)) & 1u; }

  void nextRow() {
    ++y_;
    std::swap(above_, here_);
    std::swap(here_, below_);
    std::swap(up_, down_);
    if (y_ + 1 < h_) {
      rowUniform(y_ + 1, below_);
      columnSame(y_, down_);
    }
    combine();
  }

  // Calls visit(x) for each pixel of the current row whose neighbourhood is not uniform, from
  // left to right.
  template <class Visit>
  void forEachMixed(const Visit& visit) const {
    for (int k = 0; k < words_; ++k) {
      const int left = w_ - 64 * k;
      const std::uint64_t inRow = left >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << left) - 1;
      for (std::uint64_t mixed = ~uniform_[k] & inRow; mixed != 0; mixed &= mixed - 1) {
        visit(64 * k + std::countr_zero(mixed));
      }
    }
  }

 private:
  using Bits = std::vector<std::uint64_t>;

  // Per pixel of row y: equal to its left and to its right neighbour (where it has them).
  void rowUniform(int y, Bits& out) const {
    const T* row = pixels_ + static_cast<std::size_t>(y) * w_;
    equalRecordBits(row, row + 1, sizeof(T), w_ - 1, out.data());  // x and x + 1
    out[(w_ - 1) / 64] |= std::uint64_t{1} << ((w_ - 1) % 64);     // the last has no right
    // Equal to the left: the bit of x - 1 (the first pixel has no left neighbour).
    std::uint64_t carry = 1;
    for (int k = 0; k < words_; ++k) {
      const std::uint64_t right = out[k];
      out[k] = right & ((right << 1) | carry);
      carry = right >> 63;
    }
  }
  // Per pixel of row y: equal to the pixel below it.
  void columnSame(int y, Bits& out) const {
    const T* row = pixels_ + static_cast<std::size_t>(y) * w_;
    equalRecordBits(row, row + w_, sizeof(T), w_, out.data());
  }
  void combine() {
    for (int k = 0; k < words_; ++k) {
      std::uint64_t u = here_[k];
      if (y_ > 0) u &= above_[k] & up_[k];
      if (y_ + 1 < h_) u &= below_[k] & down_[k];
      uniform_[k] = u;
    }
  }

  const T* pixels_;
  int w_, h_, y_, words_;
  Bits above_, here_, below_;  // rowUniform of rows y - 1, y, y + 1
  Bits up_, down_;             // columnSame of rows y - 1 and y
  Bits uniform_;               // of row y
};

}  // namespace truelight::rt
