// The edge pass: the mask's edge and outline bits, where a pixel's centre is so near an edge
// that changes what it shows that a rasterizer's snapping may cover it either way. Ids of
// neighbouring pixels compared, rays probed around the centres, and every triangle's edges
// walked in screen space for the sub-pixel ones (near_misses.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "frame.hpp"
#include "packet_pass.hpp"

namespace truelight::rt::detail {

struct IdPlane {
  const EdgeIdPlane* pixels;
  std::int32_t EdgeIds::*surface;
  std::int32_t EdgeIds::*triangle;
  const RayScene* set;
};

// A triangle that passes within kEdgeDistancePixels of a pixel centre without covering any centre
// of that pixel's 3x3 neighbourhood (a sub-pixel triangle, a sliver between rows of centres) shows
// in no id the passes above compare: a rasterizer's vertex snapping may still cover the centre.
// Each triangle, clipped at the near plane as GL clips it, has its edges walked in screen space;
// each centre within that distance outside it, where no neighbour shows it, is flagged (`bit`)
// if the triangle is what a ray meets just inside it, next to that centre, as the frame draws it
// (the shells only where the stencil lets them, the shells and the glass in front of the opaque
// surface, the glass in front of the shells too).
struct NearMissLayer {
  const IdPlane* plane;
  unsigned bit;
};

// ORs bits into a value of the mask plane (bits as a float).
inline void addBits(float& mask, unsigned bits) {
  mask = static_cast<float>(static_cast<unsigned>(mask) | bits);
}

// The nearest hit of one ray through (sx, sy) (CameraModel::rayThrough, ending at tfar at the
// latest).
SurfaceHit nearestAt(const Frame& f, const RayScene& set, double sx, double sy, double tfar);
bool sameOrContinuous(const Frame& f, const RayScene& set, int surfaceA, int triangleA,
                      int surfaceB, int triangleB);
void nearMissesOf(const Frame& f, const NearMissLayer& layer, int s, int firstTriangle,
                  int lastTriangle, std::vector<std::pair<std::size_t, unsigned>>& out);
// Adds the edge and outline bits of every pixel to maskPlane, from the packets' ids.
void markEdges(const Frame& f, const EdgeIdPlane& pixels, float* maskPlane);

}  // namespace truelight::rt::detail
