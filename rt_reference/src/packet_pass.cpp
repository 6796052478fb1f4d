#include "packet_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "exact_geometry.hpp"
#include "fragment_shading.hpp"
#include "truelight/rt_reference/texture_sampler.hpp"

namespace truelight::rt::detail {

namespace {

// What every pixel starts from; the surface values (position, normal, lighting, uv) are set
// wherever something is drawn and read nowhere else, so they are not cleared (a packet's 16
// results are 4 KB: clearing them all was a measurable part of the frame).
void reset(PixelResult& r) {
  r.color[0] = r.color[1] = r.color[2] = r.glassSorted = glm::dvec4(0.0);
  r.object = -1;
  r.zeroNormal = false;
  r.mask = 0;
  r.ids = EdgeIds{};
}

glm::dvec4 skyColor(const Frame& f, const glm::dvec3& direction, unsigned& bits, bool full) {
  if (f.scene.skybox == scenes::kNoIndex) return kClearColor;
  const scenes::Cubemap& cube = f.scene.cubemaps[f.scene.skybox];
  const CubeFaceCoordinates c = cubeFaceCoordinates(direction);
  if (full) {
    const double texel = 1.0 / cube.faces[c.face].width;
    if (std::min({c.st.x, c.st.y, 1.0 - c.st.x, 1.0 - c.st.y}) < texel) bits |= mask::kCubeSeam;
  }
  return sampleCubemap(cube, c);
}

// The glass fragments of a ray's hits in front of `depth`, shaded, into `fragments`; their count.
// `fragments`: room for every hit; `glassReadings`: for the fragments' readings layers, or none.
int shadeGlassFragments(const Frame& f, TriangleCache& cache, const RaySegment& ray,
                        const HitList& hits, double depth, double sx, double sy, bool full,
                        ReadingValues* glassReadings, std::span<GlassFragment> fragments,
                        PixelResult& r) {
  int count = 0;
  for (const SurfaceHit& h : hits.hits) {
    GlassFragment& g = fragments[count];
    g = GlassFragment{};
    g.tri = triangleOf(f, f.glass, h.surface, h.triangle);
    const PlaneHit hit = intersectPlane(ray.origin, ray.direction, g.tri.position(0),
                                        g.tri.position(1), g.tri.position(2));
    if (!hit.ok) continue;
    g.b = hit.b;
    g.t = hit.t;
    if (!(g.t < depth) || g.t < ray.tnear) continue;
    // A ray along an edge shared by two triangles of one object meets it twice at one point;
    // the rasterizer makes one fragment there (and the pixel is on an edge).
    const bool duplicate =
        std::any_of(fragments.begin(), fragments.begin() + count, [&](const GlassFragment& other) {
          return other.tri.surface == g.tri.surface && std::abs(other.t - g.t) <= 1e-9 * g.t;
        });
    if (duplicate) {
      r.mask |= mask::kEdge;
      continue;
    }
    g.rank = f.glassLooks[g.tri.surfaceIndex].drawRank;
    g.shaded.readings = glassReadings ? &glassReadings[count] : nullptr;
    if (glassReadings) glassReadings[count].active = false;
    const SurfaceLook& look = f.glassLooks[g.tri.surfaceIndex];
    shade(f, look, cache.get(f, f.glass, g.tri.surfaceIndex, g.tri.triangle, look), g.b,
          surfacePoint(f, g.tri, g.b), sx, sy, full, f.allSpots, g.shaded);
    if (full && std::abs(g.t - depth) < kDepthSteps * depthStep(f.camera, g.t) * 2.0) {
      r.mask |= mask::kDepth;
    }
    ++count;
  }
  return count;
}

// Per pixel, back to front by depth: what sorting cannot get wrong (the glassSorted layer).
// `order`: room for the fragments' indices.
void blendGlassSorted(std::span<const GlassFragment> fragments, std::span<int> order,
                      PixelResult& r) {
  const int count = static_cast<int>(fragments.size());
  for (int k = 0; k < count; ++k) order[k] = k;
  std::sort(order.begin(), order.begin() + count,
            [&](int a, int b) { return fragments[a].t > fragments[b].t; });
  r.glassSorted = r.color[0];
  for (int k = 0; k < count; ++k)
    r.glassSorted = blend(fragments[order[k]].shaded.color[0], r.glassSorted);
}

// The glass as drawn: objects in rank order, each object's triangles in index order, depth test
// LESS from `depth` (depth writes as the settings say), each blended over the colours; the
// auxiliary layers take the last fragment drawn, the ids the nearest.
void blendGlassAsDrawn(const Frame& f, std::span<const GlassFragment> fragments,
                       std::span<int> order, double depth, PixelResult& r) {
  const int count = static_cast<int>(fragments.size());
  std::sort(order.begin(), order.begin() + count, [&](int a, int b) {
    const GlassFragment &x = fragments[a], &y = fragments[b];
    return x.rank < y.rank || (x.rank == y.rank && x.tri.triangle < y.tri.triangle);
  });
  double current = depth;
  double nearestDrawn = std::numeric_limits<double>::infinity();
  // The readings layers, and what an 8-bit framebuffer holds: each fragment clamped on its way in,
  // the blend of clamped values; and so for the bounds of the local readings (clamping and
  // blending are monotonic: the clamped blend of any combination lies between those of the ends).
  const glm::dvec3 kBlack(0.0), kWhite(1.0);
  const auto clamped = [&](const glm::dvec3& c) { return glm::clamp(c, kBlack, kWhite); };
  glm::dvec3 clampedBlend = clamped(rgbOf(r.color[0]));
  const bool behindActive = r.readings && r.readings->active;
  glm::dvec3 clampedLow = behindActive ? clamped(r.readings->low) : clampedBlend;
  glm::dvec3 clampedHigh = behindActive ? clamped(r.readings->high) : clampedBlend;
  bool blended = false;
  for (int k = 0; k < count; ++k) {
    const GlassFragment& g = fragments[order[k]];
    if (!(g.t < current)) continue;
    if (r.readings) {
      const glm::dvec4& src = g.shaded.color[0];
      const ReadingValues& own = *g.shaded.readings;
      blendReadings(own, rgbOf(src), src.a, rgbOf(r.color[0]), *r.readings);
      const auto over = [&](const glm::dvec3& s, const glm::dvec3& d) {
        return src.a * clamped(s) + (1.0 - src.a) * d;
      };
      clampedBlend = over(rgbOf(src), clampedBlend);
      clampedLow = over(own.active ? own.low : rgbOf(src), clampedLow);
      clampedHigh = over(own.active ? own.high : rgbOf(src), clampedHigh);
      blended = true;
    }
    for (int i = 0; i < 3; ++i) r.color[i] = blend(g.shaded.color[i], r.color[i]);
    if (f.settings.glassDepthWrites) current = g.t;
    // Blending is on for the colour target only: the auxiliary targets take the fragment as is.
    r.positionView = g.shaded.positionView;
    r.normalView = g.shaded.normalView;
    r.lighting = g.shaded.lighting;
    r.uv = g.shaded.uv;
    r.object = g.tri.surface->object;
    r.zeroNormal = false;
    if (g.t < nearestDrawn) {
      nearestDrawn = g.t;
      r.ids.glassSurface = g.tri.surfaceIndex;
      r.ids.glassTriangle = g.tri.triangle;
    }
  }
  if (blended) {
    ReadingValues& v = *r.readings;
    v.local[static_cast<int>(LocalReading::ClampedBlend)] = clampedBlend - rgbOf(r.color[0]);
    v.low = glm::min(v.low, glm::min(clampedBlend, clampedLow));
    v.high = glm::max(v.high, glm::max(clampedBlend, clampedHigh));
  }
}

// The glass over a pixel's opaque fragment, shell or sky: its fragments shaded, and blended
// sorted by depth and as drawn.
void shadeGlass(const Frame& f, Worker& worker, const RaySegment& ray, const HitList& hits,
                double depth, double sx, double sy, bool full, bool readings, PixelResult& r) {
  std::vector<GlassFragment>& fragments = worker.glassFragments;
  std::vector<int>& order = worker.glassOrder;
  if (fragments.size() < hits.hits.size()) {
    fragments.resize(hits.hits.size());
    order.resize(hits.hits.size());
  }
  if (readings && worker.glassReadings.size() < hits.hits.size()) {
    worker.glassReadings.resize(hits.hits.size());
  }
  const int count =
      shadeGlassFragments(f, worker.cache, ray, hits, depth, sx, sy, full,
                          readings ? worker.glassReadings.data() : nullptr, fragments, r);
  if (count == 0) return;
  r.mask |= mask::kGlass;
  for (int k = 0; k < count; ++k) r.mask |= fragments[k].shaded.mask;
  const std::span<const GlassFragment> shaded(fragments.data(), count);
  blendGlassSorted(shaded, order, r);
  blendGlassAsDrawn(f, shaded, order, depth, r);
}

// The windows' box is first looked up in the worker's last clear box; where it is not inside,
// othersNear is asked about the box widened by twice its size on every side (kClearBoxReach),
// which covers the next packets' boxes on the same triangle, and about the box itself only
// where that wider one is not clear.
constexpr double kClearBoxReach = 2.0;

// Whether a packet's depth-fight windows can be seen to meet nothing but their own triangle
// without tracing them: all on one triangle (95% of the street's packets), and no other
// triangle meets the box around the windows, widened by 1e-5 of the rays' extent
// (far above Embree's float rounding of the rays, 6e-8 of it). traceAny could then report only
// hits on that triangle, which it excludes: its answer is false for every lane.
bool fightWindowsClear(const Frame& f, const SegmentPacket& fightRays, ClearBox& known) {
  int surface = -1, triangle = -1;
  glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-low);
  double scale = 0.0;
  for (const RaySegment& r : fightRays) {
    if (!r.active) continue;
    if (surface < 0) {
      surface = r.excludeSurface;
      triangle = r.excludeTriangle;
    } else if (r.excludeSurface != surface || r.excludeTriangle != triangle) {
      return false;
    }
    for (const double t : {r.tnear, r.tfar}) {
      const glm::dvec3 p = r.origin + t * r.direction;
      if (!std::isfinite(p.x + p.y + p.z)) return false;
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    scale = std::max(scale,
                     largestMagnitude(r.origin) + std::abs(r.tfar) * largestMagnitude(r.direction));
  }
  if (surface < 0) return true;  // no window
  const glm::dvec3 margin(1e-5 * scale);
  const glm::dvec3 boxLow = low - margin, boxHigh = high + margin;
  if (known.surface == surface && known.triangle == triangle &&
      glm::all(glm::greaterThanEqual(boxLow, known.low)) &&
      glm::all(glm::lessThanEqual(boxHigh, known.high))) {
    return true;
  }
  const glm::dvec3 reach = kClearBoxReach * (boxHigh - boxLow);
  if (!othersNear(f.opaque, boxLow - reach, boxHigh + reach, surface, triangle)) {
    known = {surface, triangle, boxLow - reach, boxHigh + reach};
    return true;
  }
  return !othersNear(f.opaque, boxLow, boxHigh, surface, triangle);
}

// A packet's samples and its primary rays (inactive outside the image), its results reset.
struct PacketRays {
  std::array<double, kPacketSize> sampleX{}, sampleY{};
  SegmentPacket& rays;
};

void aimPacket(const Frame& f, Worker& worker, int x0, int y0, glm::dvec2 offset, bool full,
               PacketRays& p, std::array<PixelResult, kPacketSize>& out) {
  const CameraModel& camera = f.camera;
  for (int i = 0; i < kPacketSize; ++i) {
    const int x = x0 + i % kTileW, y = y0 + i / kTileW;
    p.sampleX[i] = x + offset.x;
    p.sampleY[i] = y + offset.y;
    p.rays[i] = segmentOf(camera.rayThrough(p.sampleX[i], p.sampleY[i]));
    p.rays[i].active = x < camera.width() && y < camera.height();
  }
  for (PixelResult& r : out) reset(r);
  if (full && !worker.readings.empty()) {
    for (int i = 0; i < kPacketSize; ++i) {
      out[i].readings = &worker.readings[i];
      out[i].readings->active = false;
    }
  }
}

// What a packet's rays meet before the glass: the nearest opaque hit (Embree's; its exact
// distance, barycentrics and triangle; its point), whether it fights with another surface, and
// the nearest shell the stencil lets draw in front of it.
struct OpaqueHits {
  std::array<SurfaceHit, kPacketSize> opaque, shells;
  std::array<bool, kPacketSize> fights{};
  std::array<PlaneHit, kPacketSize> exact;
  std::array<TriangleRef, kPacketSize> tri;
  std::array<SurfacePoint, kPacketSize> point;
};

// Exact distances and barycentrics in double, from Embree's hits; where `full`, the depth-fight
// windows around them in worker.fightRays. (The packets are 1.4 KB each: copied only where
// traced.)
void refineOpaqueHits(const Frame& f, Worker& worker, const SegmentPacket& rays, bool full,
                      OpaqueHits& h) {
  SegmentPacket& fightRays = worker.fightRays;
  if (full) fightRays = rays;
  for (int i = 0; i < kPacketSize; ++i) {
    if (full) fightRays[i].active = false;
    if (!rays[i].active || h.opaque[i].surface < 0) continue;
    h.tri[i] = triangleOf(f, f.opaque, h.opaque[i].surface, h.opaque[i].triangle);
    h.exact[i] = intersectPlane(rays[i].origin, rays[i].direction, h.tri[i].position(0),
                                h.tri[i].position(1), h.tri[i].position(2));
    if (!h.exact[i].ok) {
      const double u = h.opaque[i].u, v = h.opaque[i].v;
      h.exact[i] = {true, h.opaque[i].t, {1.0 - u - v, u, v}};
    }
    if (!full) continue;
    // kDepthSteps depth steps at the hit's view depth t / k as a distance along the ray (k =
    // tnear / near, the ray's length per unit of view depth): depthStep is quadratic in the
    // depth, so that is fightWindowScale t^2 / tnear, one division.
    const double window = f.fightWindowScale * h.exact[i].t * h.exact[i].t / rays[i].tnear;
    fightRays[i].active = true;
    fightRays[i].tnear = std::max(rays[i].tnear, h.exact[i].t - window);
    fightRays[i].tfar = h.exact[i].t + window;
    // The hit triangle itself is left out, not its surface: a thin object's far side within
    // the window fights with its near side (no face culling), as in the street's lamp posts
    // seen with a near plane of 1e-3 m.
    fightRays[i].excludeSurface = h.opaque[i].surface;
    fightRays[i].excludeTriangle = h.opaque[i].triangle;
    fightRays[i].excludeAt = h.opaque[i].t;
  }
}

// The shells where the stencil lets them, in front of the opaque surface; none where no shell
// projects. An inactive ray has no hit.
void traceShells(const Frame& f, const SegmentPacket& rays, int x0, int y0, OpaqueHits& h) {
  if (f.shells.surfaces().empty() || !f.shellTiles->covers(x0 / kTileW, y0 / kTileH)) {
    for (SurfaceHit& hit : h.shells) hit = SurfaceHit{};
    return;
  }
  SegmentPacket shellRays = rays;
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active || h.opaque[i].surface < 0) continue;
    shellRays[i].active = stencilLetsShells(f, h.opaque[i]);
    shellRays[i].tfar = h.opaque[i].t;
  }
  traceNearest(f.shells, shellRays, h.shells);
}

// The opaque fragments' points, and the spots that may reach them, tested once for all
// (spotsNear).
void opaquePoints(const Frame& f, const SegmentPacket& rays, OpaqueHits& h, SpotCandidates& spots) {
  glm::dvec3 views[kPacketSize];
  int count = 0;
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active || h.opaque[i].surface < 0) continue;
    h.point[i] = surfacePoint(f, h.tri[i], h.exact[i].b);
    views[count++] = h.point[i].view;
  }
  spotsNear(f, views, count, spots);
}

// Lane i's shell over what is drawn at `depth`, where it is nearer: black, the outlined
// object's id and zero surface values, as the edge shader writes them.
bool drawShell(const Frame& f, const SegmentPacket& rays, const OpaqueHits& h, int i, bool full,
               double& depth, PixelResult& r) {
  const TriangleRef shell = triangleOf(f, f.shells, h.shells[i].surface, h.shells[i].triangle);
  const PlaneHit hit = intersectPlane(rays[i].origin, rays[i].direction, shell.position(0),
                                      shell.position(1), shell.position(2));
  const double t = hit.ok ? hit.t : h.shells[i].t;
  if (!(t < depth)) return false;
  if (full && std::abs(t - depth) < 2.0 * kDepthSteps * depthStep(f.camera, t)) {
    r.mask |= mask::kDepth;
  }
  for (glm::dvec4& c : r.color) c = kOutlineColor;
  if (r.readings) r.readings->active = false;
  r.object = shell.surface->object;
  r.positionView = r.normalView = r.lighting = glm::dvec3(0.0);
  r.uv = glm::dvec2(0.0);
  r.zeroNormal = true;
  depth = t;
  r.ids.shellSurface = h.shells[i].surface;
  r.ids.shellTriangle = h.shells[i].triangle;
  return true;
}

// Each lane's opaque fragment, the shell over it, or the sky; `depth`: where the glass stops.
void drawOpaqueAndShells(const Frame& f, Worker& worker, const PacketRays& p, const OpaqueHits& h,
                         const SpotCandidates& spots, bool full,
                         std::array<double, kPacketSize>& depth,
                         std::array<PixelResult, kPacketSize>& out) {
  const SegmentPacket& rays = p.rays;
  // The last opaque triangle's entry: neighbouring fragments mostly share it (and nothing else
  // asks the cache for an entry in this loop, so it stays in place).
  TriangleData* last = nullptr;
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active) continue;
    PixelResult& r = out[i];
    depth[i] = std::numeric_limits<double>::infinity();
    bool drawn = false;
    if (h.opaque[i].surface >= 0) {
      const SurfaceLook& look = f.opaqueLooks[h.opaque[i].surface];
      if (!last || last->surface != h.opaque[i].surface || last->triangle != h.opaque[i].triangle) {
        last = &worker.cache.get(f, f.opaque, h.opaque[i].surface, h.opaque[i].triangle, look);
      }
      // r.mask is 0 (reset).
      shade(f, look, *last, h.exact[i].b, h.point[i], p.sampleX[i], p.sampleY[i], full, spots, r);
      r.object = h.tri[i].surface->object;
      r.ids.opaqueSurface = h.opaque[i].surface;
      r.ids.opaqueTriangle = h.opaque[i].triangle;
      depth[i] = h.exact[i].t;
      drawn = true;
      if (full && h.fights[i]) r.mask |= mask::kDepth;
    }
    if (h.shells[i].surface >= 0 && drawShell(f, rays, h, i, full, depth[i], r)) drawn = true;
    if (!drawn) {
      const glm::dvec4 sky = skyColor(f, rays[i].direction, r.mask, full);
      for (glm::dvec4& c : r.color) c = sky;
    }
    r.glassSorted = r.color[0];
  }
}

// The glass in front of what each lane drew, where the packet's tile may meet any.
void drawGlass(const Frame& f, Worker& worker, int x0, int y0, const PacketRays& p, bool full,
               const std::array<double, kPacketSize>& depth,
               std::array<PixelResult, kPacketSize>& out) {
  if (f.glass.surfaces().empty() || !f.glassTiles->covers(x0 / kTileW, y0 / kTileH)) return;
  const SegmentPacket& rays = p.rays;
  SegmentPacket glassRays = rays;
  for (int i = 0; i < kPacketSize; ++i) glassRays[i].tfar = std::min(rays[i].tfar, depth[i]);
  std::array<HitList, kPacketSize>& glassHits = worker.glassHits;
  traceAll(f.glass, glassRays, glassHits);
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active || glassHits[i].hits.empty()) continue;
    shadeGlass(f, worker, rays[i], glassHits[i], depth[i], p.sampleX[i], p.sampleY[i], full,
               out[i].readings != nullptr, out[i]);
  }
}

}  // namespace

void renderPacket(const Frame& f, Worker& worker, int x0, int y0, glm::dvec2 offset, bool full,
                  std::array<PixelResult, kPacketSize>& out) {
  PacketRays p{.rays = worker.rays};
  aimPacket(f, worker, x0, y0, offset, full, p, out);
  OpaqueHits h;
  traceNearest(f.opaque, p.rays, h.opaque);
  refineOpaqueHits(f, worker, p.rays, full, h);
  traceShells(f, p.rays, x0, y0, h);
  if (full && !fightWindowsClear(f, worker.fightRays, worker.clearBox)) {
    traceAny(f.opaque, worker.fightRays, h.fights);
  }
  SpotCandidates spots;
  opaquePoints(f, p.rays, h, spots);
  std::array<double, kPacketSize> depth{};
  drawOpaqueAndShells(f, worker, p, h, spots, full, depth, out);
  drawGlass(f, worker, x0, y0, p, full, depth, out);
}

}  // namespace truelight::rt::detail
