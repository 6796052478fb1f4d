// One packet of 4x4 samples traced and shaded as the frame draws it: the nearest opaque
// fragment with its depth-fight window, the outline shells where the stencil lets them, the
// sky, and the glass blended over them in draw order; with each pixel's ids for the edge pass.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "fragment_readings.hpp"
#include "fragment_shading.hpp"
#include "frame.hpp"
#include "triangle_cache.hpp"
#include "truelight/images/plane_allocator.hpp"
#include "truelight/rt_reference/packet_tracer.hpp"

namespace truelight::rt::detail {

// For the edge pass: the nearest opaque, the drawn shell and the nearest drawn glass triangle.
struct EdgeIds {
  std::int32_t opaqueSurface = -1, opaqueTriangle = -1;
  std::int32_t shellSurface = -1, shellTriangle = -1;
  std::int32_t glassSurface = -1, glassTriangle = -1;
};
// One per pixel (22 MB at 1280x720): in huge pages where the kernel gives them.
using EdgeIdPlane = std::vector<EdgeIds, images::PlaneAllocator<EdgeIds>>;

// The opaque fragment is shaded into the pixel's own Shaded part (a copy of it from a Shaded of
// its own was a measurable store-to-load stall).
struct PixelResult : Shaded {
  glm::dvec4 glassSorted{0.0};
  int object = -1;
  bool zeroNormal = false;  // written as 0 (outline shells), not normalized
  EdgeIds ids;
};

// Whether the shells may be drawn in front of the opaque hit `opaque` (surface -1: none): the
// stencil is 1 where an outlined object's fragment was drawn, and the shells only draw elsewhere.
inline bool stencilLetsShells(const Frame& f, const SurfaceHit& opaque) {
  return opaque.surface < 0 || !f.opaque.surfaces()[opaque.surface].outlined;
}

// A box around some packets' windows on one triangle that no other triangle meets
// (othersNear): a box inside it meets none either.
struct ClearBox {
  int surface = -1, triangle = -1;
  glm::dvec3 low{0.0}, high{0.0};
};

// A glass hit in front of what a pixel drew, shaded.
struct GlassFragment {
  TriangleRef tri;
  glm::dvec3 b{0.0};
  double t = 0.0;
  int rank = 0;
  Shaded shaded;
};

// A worker's state, kept from packet to packet: the triangles it shaded last, and room for the
// glass hits (12 KB), the primary and the depth-fight segments (1.4 KB each) of a packet, not to
// be initialized again for every packet (each is filled before it is read).
struct Worker {
  TriangleCache cache;
  ClearBox clearBox;  // fightWindowsClear's last
  // The readings layers of a packet's pixels and of one pixel's glass fragments (empty where the
  // frame writes none).
  std::vector<ReadingValues> readings, glassReadings;
  std::array<HitList, kPacketSize> glassHits;
  // One pixel's glass fragments and their order (as many as its ray meets).
  std::vector<GlassFragment> glassFragments = std::vector<GlassFragment>(kCollectedHitsReserved);
  std::vector<int> glassOrder = std::vector<int>(kCollectedHitsReserved);
  SegmentPacket rays;
  SegmentPacket fightRays;
};

// The packet whose first pixel is (x0, y0), sampled at offset within each pixel; `full`: the
// frame's own samples (mask bits, readings layers), not the extra ones of --spp.
void renderPacket(const Frame& f, Worker& worker, int x0, int y0, glm::dvec2 offset, bool full,
                  std::array<PixelResult, kPacketSize>& out);

}  // namespace truelight::rt::detail
