#include "edge_pass.hpp"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <optional>
#include <span>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "exact_geometry.hpp"
#include "triangle_cache.hpp"
#include "truelight/rt_reference/uniform_neighbourhoods.hpp"

namespace truelight::rt::detail {

namespace {

// The triangles an edge pass task looked at last and their screen planes: neighbouring edge
// pixels look at the same few (a triangle's plane was built for each of its up to 8 neighbours).
class EdgePlaneCache {
 public:
  struct Entry {
    const RayScene* set = nullptr;
    int surface = -1, triangle = -1;
    TriangleRef tri;
    ScreenPlane plane;
  };

  const Entry& get(const Frame& f, const RayScene& set, int surface, int triangle) {
    return slots_.get(set, surface, triangle, [&](Entry& e) {
      e.tri = triangleOf(f, set, surface, triangle);
      e.plane = screenPlane(f, e.tri);
    });
  }

 private:
  TriangleSlots<Entry, 32> slots_;
};

// Pixel p is near an edge that changes what this layer shows when its centre is within
// kEdgeDistancePixels of the boundary of its own triangle on the side of a neighbour q showing
// something discontinuous, or within that distance outside q's triangle.
bool nearLayerEdge(const Frame& f, const IdPlane& plane, int x, int y, EdgePlaneCache& cache) {
  const int w = f.camera.width(), hgt = f.camera.height();
  const EdgeIds& p = (*plane.pixels)[static_cast<std::size_t>(y) * w + x];
  if (x > 0 && y > 0 && x + 1 < w && y + 1 < hgt) {
    // Away from the border, a layer that shows the same triangle (or nothing) at all nine pixels
    // has no edge here: the loop below would skip every neighbour. Tested branch-free first (at
    // a pixel whose neighbourhood differs in another layer, mostly so).
    bool same = true;
    for (int dy = -1; dy <= 1; ++dy) {
      const EdgeIds* row = &p + static_cast<std::ptrdiff_t>(dy) * w;
      for (int dx = -1; dx <= 1; ++dx) {
        same &= (row[dx].*plane.surface == p.*plane.surface) &
                (row[dx].*plane.triangle == p.*plane.triangle);
      }
    }
    if (same) return false;
  }
  const double cx = x + 0.5, cy = y + 0.5;
  // A copy: the cache may replace its entry while the neighbours are looked at.
  std::optional<EdgePlaneCache::Entry> own;
  std::optional<std::array<double, 3>> ownDistances;
  if (p.*plane.surface >= 0) {
    own = cache.get(f, *plane.set, p.*plane.surface, p.*plane.triangle);
    ownDistances = edgeDistances(own->plane, cx, cy);
  }
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if ((dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= w || qy >= hgt) continue;
      const EdgeIds& q = (*plane.pixels)[static_cast<std::size_t>(qy) * w + qx];
      if (q.*plane.surface == p.*plane.surface && q.*plane.triangle == p.*plane.triangle) continue;
      if (q.*plane.surface >= 0) {
        const EdgePlaneCache::Entry& other =
            cache.get(f, *plane.set, q.*plane.surface, q.*plane.triangle);
        if (own && continuous(own->tri, other.tri)) continue;
        const auto d = edgeDistances(other.plane, cx, cy);
        if (d && std::min({(*d)[0], (*d)[1], (*d)[2]}) > -kEdgeDistancePixels) return true;
      }
      if (own && ownDistances) {
        const auto dq = edgeDistances(own->plane, qx + 0.5, qy + 0.5);
        for (int k = 0; k < 3; ++k) {
          const bool towardsQ = !dq || (*dq)[k] < 0.0;
          if (towardsQ && (*ownDistances)[k] < kEdgeDistancePixels) return true;
        }
      }
    }
  }
  return false;
}

// Triangles smaller than a pixel can lie within kEdgeDistancePixels of a centre without showing
// in any neighbour: where the neighbourhood shows an edge, four rays at that distance around the
// centre look for them (the nearest opaque surface, and the outline drawn over it). Up to four
// pixels of one row at a time, their sixteen rays one packet: the rays nearestAt would trace one
// by one. (Embree's packet and single-ray kernels need not pick the same triangle where a ray
// meets two exactly on their shared edge; such a probe finds an edge either way.)
constexpr int kProbesPerPixel = 4;
constexpr int kProbedPixels = kPacketSize / kProbesPerPixel;

void probeAround(const Frame& f, const EdgeIdPlane& pixels, int y, std::span<const int> xs,
                 std::span<unsigned> bits) {
  const int count = static_cast<int>(xs.size());
  const double d = kEdgeDistancePixels;
  const double offsets[kProbesPerPixel][2] = {{d, 0.0}, {-d, 0.0}, {0.0, d}, {0.0, -d}};
  SegmentPacket rays;
  for (int i = 0; i < kPacketSize; ++i) {
    const int p = i / kProbesPerPixel;
    if (p >= count) continue;  // inactive
    const double* o = offsets[i % kProbesPerPixel];
    rays[i] = segmentOf(f.camera.rayThrough(xs[p] + 0.5 + o[0], y + 0.5 + o[1]));
  }
  std::array<SurfaceHit, kPacketSize> opaque, shell;
  traceNearest(f.opaque, rays, opaque);
  SegmentPacket shellRays = rays;
  for (int i = 0; i < kPacketSize; ++i) {
    shellRays[i].active =
        rays[i].active && !f.shells.surfaces().empty() && stencilLetsShells(f, opaque[i]);
    if (opaque[i].surface >= 0) shellRays[i].tfar = std::min(opaque[i].t, rays[i].tfar);
  }
  if (std::any_of(shellRays.begin(), shellRays.end(),
                  [](const RaySegment& r) { return r.active; })) {
    traceNearest(f.shells, shellRays, shell);
  } else {
    shell.fill(SurfaceHit{});
  }
  for (int i = 0; i < kPacketSize && i / kProbesPerPixel < count; ++i) {
    const int p = i / kProbesPerPixel;
    const EdgeIds& centre = pixels[static_cast<std::size_t>(y) * f.camera.width() + xs[p]];
    if (!sameOrContinuous(f, f.opaque, opaque[i].surface, opaque[i].triangle, centre.opaqueSurface,
                          centre.opaqueTriangle)) {
      bits[p] |= mask::kEdge;
    }
    if (!sameOrContinuous(f, f.shells, shell[i].surface, shell[i].triangle, centre.shellSurface,
                          centre.shellTriangle)) {
      bits[p] |= mask::kOutline;
    }
  }
}

}  // namespace

// The nearest hit of one ray through (sx, sy) (CameraModel::rayThrough, ending at tfar at the
// latest).
SurfaceHit nearestAt(const Frame& f, const RayScene& set, double sx, double sy, double tfar) {
  RaySegment ray = segmentOf(f.camera.rayThrough(sx, sy));
  ray.tfar = std::min(tfar, ray.tfar);
  return traceNearest(set, ray);
}

bool sameOrContinuous(const Frame& f, const RayScene& set, int surfaceA, int triangleA,
                      int surfaceB, int triangleB) {
  if (surfaceA == surfaceB && triangleA == triangleB) return true;
  if (surfaceA < 0 || surfaceB < 0) return false;
  return continuous(triangleOf(f, set, surfaceA, triangleA),
                    triangleOf(f, set, surfaceB, triangleB));
}

namespace {

// The three id layers the edge pass compares.
struct IdLayers {
  IdPlane opaque, shells, glass;
};

// The bits that the neighbours' ids and the probes around the centres give, row by row.
void markNeighbourEdges(const Frame& f, const EdgeIdPlane& pixels, const IdLayers& layers,
                        float* maskPlane) {
  const int w = f.camera.width(), h = f.camera.height();
  const IdPlane &opaque = layers.opaque, &shells = layers.shells, &glass = layers.glass;
  // Each pixel's bits are added by the one task that owns its row; the ids it reads are final.
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    _mm_setcsr(_mm_getcsr() | 0x8040);  // flush to zero, denormals are zero
    int xs[kProbedPixels];
    unsigned bits[kProbedPixels];
    int count = 0;
    const auto flush = [&](int y) {
      probeAround(f, pixels, y, std::span<const int>(xs, count), std::span<unsigned>(bits, count));
      for (int p = 0; p < count; ++p) {
        const std::size_t i = static_cast<std::size_t>(y) * w + xs[p];
        if (bits[p] != 0) {
          addBits(maskPlane[i], bits[p]);
        }
      }
      count = 0;
    };
    UniformNeighbourhoods<EdgeIds> neighbourhoods(pixels.data(), w, h, rows.begin());
    EdgePlaneCache cache;
    for (int y = rows.begin(); y != rows.end(); ++y) {
      if (y != rows.begin()) neighbourhoods.nextRow();
      neighbourhoods.forEachMixed([&](int x) {
        unsigned b = 0;
        if (nearLayerEdge(f, opaque, x, y, cache) || nearLayerEdge(f, glass, x, y, cache)) {
          b |= mask::kEdge;
        }
        if (nearLayerEdge(f, shells, x, y, cache)) b |= mask::kOutline;
        // The probes add kEdge and kOutline, nothing else; kOutline only where a shell may be met
        // in the pixel (TileCover: through any point of it). Where they could add nothing, the
        // pixel is not probed.
        const bool outlinePossible =
            !f.shells.surfaces().empty() && f.shellTiles->covers(x / kTileW, y / kTileH);
        if ((b & mask::kEdge) != 0 && ((b & mask::kOutline) != 0 || !outlinePossible)) {
          addBits(maskPlane[static_cast<std::size_t>(y) * w + x], b);
          return;
        }
        xs[count] = x;
        bits[count++] = b;
        if (count == kProbedPixels) flush(y);
      });
      if (count > 0) flush(y);
    }
  });
}

// The near misses of every layer's triangles (nearMissesOf).
void markNearMisses(const Frame& f, const IdLayers& layers, float* maskPlane) {
  const IdPlane &opaque = layers.opaque, &shells = layers.shells, &glass = layers.glass;
  // The near misses of every layer's triangles, in chunks of a surface's triangles on TBB; the
  // bits are ORed in afterwards, so neither the split nor the order matters.
  const NearMissLayer missLayers[3] = {
      {&opaque, mask::kEdge}, {&glass, mask::kEdge}, {&shells, mask::kOutline}};
  struct Chunk {
    int layer, surface, first, last;
  };
  constexpr int kChunkTriangles = 256;
  std::vector<Chunk> chunks;
  for (int l = 0; l < 3; ++l) {
    const auto& surfaces = missLayers[l].plane->set->surfaces();
    for (int s = 0; s < static_cast<int>(surfaces.size()); ++s) {
      const int count = static_cast<int>(f.scene.meshes[surfaces[s].mesh].indices.size() / 3);
      for (int t = 0; t < count; t += kChunkTriangles) {
        chunks.push_back({l, s, t, std::min(count, t + kChunkTriangles)});
      }
    }
  }
  std::vector<std::vector<std::pair<std::size_t, unsigned>>> misses(chunks.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks.size()),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      _mm_setcsr(_mm_getcsr() | 0x8040);
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        const Chunk& k = chunks[c];
                        nearMissesOf(f, missLayers[k.layer], k.surface, k.first, k.last, misses[c]);
                      }
                    });
  for (const auto& list : misses) {
    for (const auto& [i, bit] : list) {
      addBits(maskPlane[i], bit);
    }
  }
}

}  // namespace

void markEdges(const Frame& f, const EdgeIdPlane& pixels, float* maskPlane) {
  const IdLayers layers{{&pixels, &EdgeIds::opaqueSurface, &EdgeIds::opaqueTriangle, &f.opaque},
                        {&pixels, &EdgeIds::shellSurface, &EdgeIds::shellTriangle, &f.shells},
                        {&pixels, &EdgeIds::glassSurface, &EdgeIds::glassTriangle, &f.glass}};
  markNeighbourEdges(f, pixels, layers, maskPlane);
  markNearMisses(f, layers, maskPlane);
}

}  // namespace truelight::rt::detail
