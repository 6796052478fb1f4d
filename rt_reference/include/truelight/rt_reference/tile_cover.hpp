// The tiles of the image where a set of surfaces may be met by the frame's rays: each surface's
// world-space bounding box, projected through the reference's own camera, covers a rectangle of
// the image; a tile outside every rectangle (widened for float rounding) cannot show the set, so
// its packets need not be traced against it. Conservative by construction: a box is cut where
// it comes closer than half the near plane (the rays start on it), and one that cannot be bounded
// (non-finite positions) covers the whole image.
#pragma once

#include <cstdint>
#include <vector>

#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/ray_scene.hpp"

namespace truelight::rt {

class TileCover {
 public:
  // Tiles of tileWidth x tileHeight pixels, from the top-left corner of the image. A tile is
  // covered where a ray through any point of its pixels (not only their centres: supersampled
  // packets too) may meet a surface of `set`.
  TileCover(const RayScene& set, const CameraModel& camera, int tileWidth, int tileHeight);

  bool covers(int tileX, int tileY) const {
    return covered_[static_cast<std::size_t>(tileY) * tilesX_ + tileX] != 0;
  }
  // The share of the image's tiles that are covered, in [0, 1].
  double coveredFraction() const;

 private:
  void cover(int x0, int y0, int x1, int y1);  // pixels, inclusive, clamped here

  int tileWidth_, tileHeight_, width_, height_, tilesX_, tilesY_;
  std::vector<std::uint8_t> covered_;
};

}  // namespace truelight::rt
