#include "truelight/rt_reference/tile_cover.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace truelight::rt {

namespace {

// How far (in pixels) a hit of the traced rays may lie outside the projection of the exact
// geometry: the rays and the vertices reach Embree in float, so the eye and each vertex move by
// up to |p| 2^-24 per component, which seen from depth d turns the ray by up to |p| 2^-23 / d,
// and the unit directions by 2^-23 more. This allows 8 times that, plus a whole pixel.
double roundingMargin(double focalPixels, double eyeNorm, double pointNorm, double nearestDepth) {
  const double turn = 0x1p-20 * ((eyeNorm + pointNorm) / nearestDepth + 1.0);
  return 1.0 + focalPixels * turn;
}

}  // namespace

TileCover::TileCover(const RayScene& set, const CameraModel& camera, int tileWidth, int tileHeight)
    : tileWidth_(tileWidth),
      tileHeight_(tileHeight),
      width_(camera.width()),
      height_(camera.height()),
      tilesX_((camera.width() + tileWidth - 1) / tileWidth),
      tilesY_((camera.height() + tileHeight - 1) / tileHeight),
      covered_(static_cast<std::size_t>(tilesX_) * tilesY_, 0) {
  // The view direction through image point (x, y) is ((2x / w - 1) ax, (1 - 2y / h) ay, -1).
  const double ax = camera.viewDirectionThrough(width_, 0.0).x;
  const double ay = camera.viewDirectionThrough(0.0, 0.0).y;
  const double focalPixels = std::max(width_ / (2.0 * ax), height_ / (2.0 * ay));
  const glm::dvec3 eye(camera.worldFromView()[3]);
  const double eyeNorm = glm::length(eye);
  for (const Surface& surface : set.surfaces()) {
    if (surface.positions.empty()) continue;
    glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-low);
    bool finite = true;
    for (const glm::dvec3& p : surface.positions) {
      finite = finite && std::isfinite(p.x + p.y + p.z);
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    if (!finite) {
      cover(0, 0, width_ - 1, height_ - 1);  // cannot be bounded: may show anywhere
      continue;
    }
    // The box's corners in view space, and the part of it the rays can reach: in front of half
    // the near plane (they start on it), the corners there and the box's edges cut by it.
    glm::dvec3 corners[8];
    double pointNorm = 0.0;
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 p((k & 1) ? high.x : low.x, (k & 2) ? high.y : low.y,
                         (k & 4) ? high.z : low.z);
      corners[k] = glm::dvec3(camera.viewFromWorld() * glm::dvec4(p, 1.0));
      pointNorm = std::max(pointNorm, glm::length(p));
    }
    const double cut = 0.5 * camera.near();
    glm::dvec3 reachable[8 + 12];
    int count = 0;
    for (int k = 0; k < 8; ++k) {
      if (-corners[k].z >= cut) reachable[count++] = corners[k];
      for (int axis = 1; axis < 8; axis <<= 1) {
        if (k & axis) continue;
        const glm::dvec3 &a = corners[k], &b = corners[k | axis];
        const double da = -a.z - cut, db = -b.z - cut;
        if ((da < 0.0) != (db < 0.0)) reachable[count++] = a + (b - a) * (da / (da - db));
      }
    }
    if (count == 0) continue;  // wholly behind: no ray meets it
    double xMin = std::numeric_limits<double>::infinity(), xMax = -xMin;
    double yMin = xMin, yMax = -xMin, nearest = xMin, stretch = 1.0;
    for (int k = 0; k < count; ++k) {
      const glm::dvec3& v = reachable[k];
      const double depth = std::max(-v.z, cut);  // = cut on the cut edges, up to rounding
      // Off the axis, a turn of the ray moves its image point by up to 1 + tan^2 times more.
      stretch = std::max(stretch, 1.0 + (v.x * v.x + v.y * v.y) / (depth * depth));
      const glm::dvec2 image = camera.imagePoint(v, depth);
      xMin = std::min(xMin, image.x);
      xMax = std::max(xMax, image.x);
      yMin = std::min(yMin, image.y);
      yMax = std::max(yMax, image.y);
      nearest = std::min(nearest, depth);
    }
    const double m = roundingMargin(focalPixels * stretch, eyeNorm, pointNorm, nearest);
    if (!std::isfinite(xMin - m + xMax + m + yMin - m + yMax + m)) {
      cover(0, 0, width_ - 1, height_ - 1);
      continue;
    }
    // Pixel column c spans [c, c + 1]: every column whose span meets [xMin - m, xMax + m].
    const auto column = [](double x) {
      return static_cast<int>(std::clamp(std::floor(x), -1.0, 1e9));
    };
    cover(column(xMin - m), column(yMin - m), column(xMax + m), column(yMax + m));
  }
}

void TileCover::cover(int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_ - 1);
  y1 = std::min(y1, height_ - 1);
  if (x0 > x1 || y0 > y1) return;
  for (int ty = y0 / tileHeight_; ty <= y1 / tileHeight_; ++ty) {
    std::fill_n(&covered_[static_cast<std::size_t>(ty) * tilesX_ + x0 / tileWidth_],
                x1 / tileWidth_ - x0 / tileWidth_ + 1, std::uint8_t{1});
  }
}

double TileCover::coveredFraction() const {
  if (covered_.empty()) return 0.0;
  const auto n = std::count(covered_.begin(), covered_.end(), std::uint8_t{1});
  return static_cast<double>(n) / static_cast<double>(covered_.size());
}

}  // namespace truelight::rt
