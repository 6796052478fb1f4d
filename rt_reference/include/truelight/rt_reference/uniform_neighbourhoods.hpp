// Which pixels of a row-major image have a uniform 3x3 neighbourhood (clipped at the image's
// border), row after row: the edge pass's first filter. A neighbourhood is uniform where each of
// its rows is (the pixel equal to its left and its right neighbour) and its middle column is;
// equality being transitive, that is all nine equal. Two comparisons a pixel, each row's results
// kept for the next rows.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace truelight::rt {

// Equal: a transitive equality of two T (bitwise, say).
template <class T, class Equal>
class UniformNeighbourhoods {
 public:
  // From row firstRow on; pixels holds w x h values and outlives this.
  UniformNeighbourhoods(const T* pixels, int w, int h, int firstRow, Equal equal = Equal{})
      : pixels_(pixels),
        w_(w),
        h_(h),
        y_(firstRow),
        equal_(equal),
        above_(w),
        here_(w),
        below_(w),
        up_(w),
        down_(w) {
    if (y_ > 0) {
      rowUniform(y_ - 1, above_);
      columnSame(y_ - 1, up_);
    }
    rowUniform(y_, here_);
    if (y_ + 1 < h_) {
      rowUniform(y_ + 1, below_);
      columnSame(y_, down_);
    }
  }

  // Of the current row.
  bool uniform(int x) const {
    return here_[x] && (y_ == 0 || (above_[x] && up_[x])) &&
           (y_ + 1 == h_ || (below_[x] && down_[x]));
  }

  void nextRow() {
    ++y_;
    std::swap(above_, here_);
    std::swap(here_, below_);
    std::swap(up_, down_);
    if (y_ + 1 < h_) {
      rowUniform(y_ + 1, below_);
      columnSame(y_, down_);
    }
  }

 private:
  // Per pixel of row y: equal to its left and to its right neighbour (where it has them).
  void rowUniform(int y, std::vector<unsigned char>& out) const {
    const T* row = pixels_ + static_cast<std::size_t>(y) * w_;
    bool left = true;
    for (int x = 0; x < w_; ++x) {
      const bool right = x + 1 == w_ || equal_(row[x], row[x + 1]);
      out[x] = left && right;
      left = right;
    }
  }
  // Per pixel of row y: equal to the pixel below it.
  void columnSame(int y, std::vector<unsigned char>& out) const {
    const T* row = pixels_ + static_cast<std::size_t>(y) * w_;
    for (int x = 0; x < w_; ++x) out[x] = equal_(row[x], row[x + w_]);
  }

  const T* pixels_;
  int w_, h_, y_;
  Equal equal_;
  std::vector<unsigned char> above_, here_, below_;  // rowUniform of rows y - 1, y, y + 1
  std::vector<unsigned char> up_, down_;             // columnSame of rows y - 1 and y
};

}  // namespace truelight::rt
