// The edge pass: the mask's edge and outline bits, where a pixel's centre is so near an edge
// that changes what it shows that a rasterizer's snapping may cover it either way. Ids of
// neighbouring pixels compared, rays probed around the centres, and every triangle's edges
// walked in screen space for the sub-pixel ones (near_misses.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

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
// A triangle clipped at depth = near as GL clips it (Sutherland-Hodgman: at most 4 vertices),
// in image points. n < 2: nothing of it in front of the near plane; finite false: a vertex that
// does not project.
struct ClippedTriangle {
  glm::dvec2 v[4];
  int n = 0;
  bool finite = true;
};
// `view`: the triangle's vertices in view space.
ClippedTriangle clipAtNearPlane(const CameraModel& camera, const glm::dvec3 (&view)[3]);
// Twice the clipped polygon's signed area (positive counter-clockwise in image coordinates).
double twiceSignedArea(const ClippedTriangle& c);
// Strictly inside (a centre on an edge is a near miss too: a ray there may miss it); `area`:
// twiceSignedArea(c).
bool strictlyInside(const ClippedTriangle& c, double area, glm::dvec2 q);
// Where a ray meets the triangle just inside edge k, next to `nearest` (a point of that edge):
// along the edge's inward normal, 1e-3 px or half way across a thinner sliver.
glm::dvec2 probeInside(const ClippedTriangle& c, double area, int k, glm::dvec2 nearest);
// The near misses (NearMissLayer) of triangles [firstTriangle, lastTriangle) of surface s, as
// (pixel index, bit).
void nearMissesOf(const Frame& f, const NearMissLayer& layer, int s, int firstTriangle,
                  int lastTriangle, std::vector<std::pair<std::size_t, unsigned>>& out);
// Adds the edge and outline bits of every pixel to maskPlane, from the packets' ids.
void markEdges(const Frame& f, const EdgeIdPlane& pixels, float* maskPlane);

}  // namespace truelight::rt::detail
