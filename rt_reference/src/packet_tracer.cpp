#include "truelight/rt_reference/packet_tracer.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include <embree3/rtcore.h>

namespace truelight::rt {

namespace {

// Embree hands the filter the context pointer given to rtcIntersect16: the extension follows.
struct TraceContext {
  RTCIntersectContext base;
  const SegmentPacket* rays = nullptr;
  std::array<HitList, kPacketSize>* lists = nullptr;
  // Set by the collecting filter where a list could not grow (an exception must not cross
  // Embree's C interface): traceAll throws once the traversal is over.
  mutable bool outOfMemory = false;
};
static_assert(offsetof(TraceContext, base) == 0);

void excludeFilter(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const TraceContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned id = RTCRayN_id(args->ray, args->N, i);
    const RaySegment& ray = (*context->rays)[id];
    if (static_cast<int>(RTCHitN_geomID(args->hit, args->N, i)) != ray.excludeSurface) continue;
    const double t = RTCRayN_tfar(args->ray, args->N, i);
    if (static_cast<int>(RTCHitN_primID(args->hit, args->N, i)) == ray.excludeTriangle ||
        std::abs(t - ray.excludeAt) <= 1e-6 * ray.excludeAt) {
      args->valid[i] = 0;
    }
  }
}

void collectFilter(const RTCFilterFunctionNArguments* args) {
  const auto* context = reinterpret_cast<const TraceContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;  // keep going
    const unsigned id = RTCRayN_id(args->ray, args->N, i);
    HitList& list = (*context->lists)[id];
    const int surface = static_cast<int>(RTCHitN_geomID(args->hit, args->N, i));
    const int triangle = static_cast<int>(RTCHitN_primID(args->hit, args->N, i));
    const bool seen = std::any_of(list.hits.begin(), list.hits.end(), [&](const SurfaceHit& h) {
      return h.surface == surface && h.triangle == triangle;
    });
    if (seen) continue;
    try {
      list.hits.push_back({surface, triangle, RTCRayN_tfar(args->ray, args->N, i),
                           RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i)});
    } catch (const std::bad_alloc&) {
      context->outOfMemory = true;
    }
  }
}

#if defined(__AVX2__)
// setLane for all sixteen lanes, eight at a time: each segment's origin, direction, tnear and
// tfar (eight contiguous doubles) converted as setLane converts them (the same rounding, bit for
// bit), then transposed into the packet's arrays; the other fields stored as vectors. Measured:
// traceNearest's own instructions halved (about 90 000 packets a frame).
static_assert(offsetof(RaySegment, origin) == 0 && offsetof(RaySegment, direction) == 24 &&
                  offsetof(RaySegment, tnear) == 48 && offsetof(RaySegment, tfar) == 56,
              "a segment's first eight doubles are origin, direction, tnear, tfar");

// rows[j], j < 8: eight floats each; afterwards rows[j] holds element j of every row in turn.
void transpose8(__m256 (&rows)[8]) {
  __m256 t[8], u[8];
  for (int k = 0; k < 8; k += 2) {
    t[k] = _mm256_unpacklo_ps(rows[k], rows[k + 1]);
    t[k + 1] = _mm256_unpackhi_ps(rows[k], rows[k + 1]);
  }
  for (int k = 0; k < 8; k += 4) {
    u[k] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(1, 0, 1, 0));
    u[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], _MM_SHUFFLE(3, 2, 3, 2));
    u[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(1, 0, 1, 0));
    u[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], _MM_SHUFFLE(3, 2, 3, 2));
  }
  for (int k = 0; k < 4; ++k) {
    rows[k] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x20);
    rows[k + 4] = _mm256_permute2f128_ps(u[k], u[k + 4], 0x31);
  }
}

}  // namespace

void setLanes(const SegmentPacket& rays, RTCRayHit16& packet) {
  float* const fields[8] = {packet.ray.org_x, packet.ray.org_y, packet.ray.org_z, packet.ray.dir_x,
                            packet.ray.dir_y, packet.ray.dir_z, packet.ray.tnear, packet.ray.tfar};
  for (int first = 0; first < kPacketSize; first += 8) {
    __m256 rows[8];
    for (int k = 0; k < 8; ++k) {
      const double* d = &rays[first + k].origin.x;
      rows[k] = _mm256_set_m128(_mm256_cvtpd_ps(_mm256_loadu_pd(d + 4)),
                                _mm256_cvtpd_ps(_mm256_loadu_pd(d)));
    }
    transpose8(rows);
    for (int j = 0; j < 8; ++j) _mm256_storeu_ps(fields[j] + first, rows[j]);
    const __m256i invalid = _mm256_set1_epi32(static_cast<int>(RTC_INVALID_GEOMETRY_ID));
    const __m256i ids =
        _mm256_add_epi32(_mm256_set1_epi32(first), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
    _mm256_storeu_ps(packet.ray.time + first, _mm256_setzero_ps());
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(packet.ray.mask + first), _mm256_set1_epi32(-1));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(packet.ray.id + first), ids);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(packet.ray.flags + first),
                        _mm256_setzero_si256());
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(packet.hit.geomID + first), invalid);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(packet.hit.instID[0] + first), invalid);
  }
}
#else
}  // namespace

void setLanes(const SegmentPacket& rays, RTCRayHit16& packet) {
  for (int i = 0; i < kPacketSize; ++i) setLane(packet, i, rays[i]);
}
#endif

namespace {

void fillPacket(const SegmentPacket& rays, RTCRayHit16& packet, int (&valid)[kPacketSize]) {
  setLanes(rays, packet);
  for (int i = 0; i < kPacketSize; ++i) valid[i] = rays[i].active ? -1 : 0;
}

// A packet ready for Embree: its rays in Embree's layout, their valid mask, and a coherent
// context whose filter (none where null) reads the segments.
struct PreparedPacket {
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[kPacketSize];
  TraceContext context;
};

void prepare(const SegmentPacket& rays, RTCFilterFunctionN filter, PreparedPacket& p) {
  fillPacket(rays, p.packet, p.valid);
  rtcInitIntersectContext(&p.context.base);
  p.context.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  p.context.base.filter = filter;
  p.context.rays = &rays;
}

}  // namespace

void traceNearest(const RayScene& scene, const SegmentPacket& rays,
                  std::array<SurfaceHit, kPacketSize>& out) {
  PreparedPacket p;
  prepare(rays, nullptr, p);
  rtcIntersect16(p.valid, scene.handle(), &p.context.base, &p.packet);
  for (int i = 0; i < kPacketSize; ++i) {
    out[i] = SurfaceHit{};
    if (!rays[i].active || p.packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    out[i] = {static_cast<int>(p.packet.hit.geomID[i]), static_cast<int>(p.packet.hit.primID[i]),
              p.packet.ray.tfar[i], p.packet.hit.u[i], p.packet.hit.v[i]};
  }
}

SurfaceHit traceNearest(const RayScene& scene, const RaySegment& ray) {
  if (!ray.active) return {};
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(ray.origin.x);
  rh.ray.org_y = static_cast<float>(ray.origin.y);
  rh.ray.org_z = static_cast<float>(ray.origin.z);
  rh.ray.dir_x = static_cast<float>(ray.direction.x);
  rh.ray.dir_y = static_cast<float>(ray.direction.y);
  rh.ray.dir_z = static_cast<float>(ray.direction.z);
  rh.ray.tnear = static_cast<float>(ray.tnear);
  rh.ray.tfar = static_cast<float>(ray.tfar);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcIntersect1(scene.handle(), &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return {static_cast<int>(rh.hit.geomID), static_cast<int>(rh.hit.primID), rh.ray.tfar, rh.hit.u,
          rh.hit.v};
}

void traceAny(const RayScene& scene, const SegmentPacket& rays,
              std::array<bool, kPacketSize>& out) {
  PreparedPacket p;
  prepare(rays, excludeFilter, p);
  // Embree marks an occluded ray by setting its tfar to -inf.
  rtcOccluded16(p.valid, scene.handle(), &p.context.base, &p.packet.ray);
  for (int i = 0; i < kPacketSize; ++i) {
    out[i] = rays[i].active && p.packet.ray.tfar[i] == -std::numeric_limits<float>::infinity();
  }
}

namespace {

struct NearQuery {
  const RayScene* scene;
  glm::dvec3 low, high;
  int surface, triangle;
  bool found = false;
};

// Whether the triangle v meets the box [low, high]: no separating axis among the box's three,
// the triangle's normal and the nine cross products of their edges (Akenine-Moller's test, in
// double). NaNs separate nothing: such a triangle meets the box.
bool triangleMeetsBox(const glm::dvec3 (&v)[3], const glm::dvec3& low, const glm::dvec3& high) {
  const glm::dvec3 centre = 0.5 * (low + high), half = 0.5 * (high - low);
  const glm::dvec3 p[3] = {v[0] - centre, v[1] - centre, v[2] - centre};
  const auto separates = [&](const glm::dvec3& axis) {
    const double a = glm::dot(axis, p[0]), b = glm::dot(axis, p[1]), c = glm::dot(axis, p[2]);
    const double r = glm::dot(half, glm::abs(axis));
    return std::min({a, b, c}) > r || std::max({a, b, c}) < -r;
  };
  const glm::dvec3 units[3] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  const glm::dvec3 edges[3] = {p[1] - p[0], p[2] - p[1], p[0] - p[2]};
  for (const glm::dvec3& u : units) {
    if (separates(u)) return false;
  }
  if (separates(glm::cross(edges[0], edges[1]))) return false;
  for (const glm::dvec3& u : units) {
    for (const glm::dvec3& e : edges) {
      if (separates(glm::cross(u, e))) return false;
    }
  }
  return true;
}

bool nearCandidate(RTCPointQueryFunctionArguments* args) {
  auto& q = *static_cast<NearQuery*>(args->userPtr);
  const int surface = static_cast<int>(args->geomID), triangle = static_cast<int>(args->primID);
  if (surface == q.surface && triangle == q.triangle) return false;
  const Surface& s = q.scene->surfaces()[surface];
  const std::vector<std::uint32_t>& indices = q.scene->scene().meshes[s.mesh].indices;
  glm::dvec3 v[3];
  double largest = 0.0;
  for (int k = 0; k < 3; ++k) {
    v[k] = s.positions[indices[3 * static_cast<std::size_t>(triangle) + k]];
    largest = std::max(largest, largestMagnitude(v[k]));
  }
  // The box widened for the rounding of this triangle's vertices to float in Embree's buffers.
  const glm::dvec3 slack(1e-5 * largest);
  if (!triangleMeetsBox(v, q.low - slack, q.high + slack)) return false;
  q.found = true;
  args->query->radius = 0.0f;  // nothing more to look for
  return true;
}

}  // namespace

bool othersNear(const RayScene& scene, const glm::dvec3& low, const glm::dvec3& high, int surface,
                int triangle) {
  const glm::dvec3 centre = 0.5 * (low + high);
  const double radius = 0.5 * glm::length(high - low);
  if (!std::isfinite(centre.x + centre.y + centre.z + radius)) return true;
  NearQuery q{&scene, low, high, surface, triangle};
  RTCPointQuery query;
  query.x = static_cast<float>(centre.x);
  query.y = static_cast<float>(centre.y);
  query.z = static_cast<float>(centre.z);
  query.time = 0.0f;
  // The ball around the box, widened for the query point's and the radius's rounding to float
  // and for Embree's node bounds (float): every box meeting the box meets the ball.
  query.radius =
      static_cast<float>(radius * (1.0 + 1e-5) + 1e-5 * largestMagnitude(centre) + 1e-30);
  RTCPointQueryContext context;
  rtcInitPointQueryContext(&context);
  rtcPointQuery(scene.handle(), &query, &context, nearCandidate, &q);
  return q.found;
}

void traceAll(const RayScene& scene, const SegmentPacket& rays,
              std::array<HitList, kPacketSize>& out) {
  for (HitList& list : out) list.hits.clear();
  PreparedPacket p;
  prepare(rays, collectFilter, p);
  p.context.lists = &out;
  rtcIntersect16(p.valid, scene.handle(), &p.context.base, &p.packet);
  if (p.context.outOfMemory) throw std::bad_alloc();
  for (HitList& list : out) {
    std::sort(list.hits.begin(), list.hits.end(), [](const SurfaceHit& a, const SurfaceHit& b) {
      return a.t < b.t || (a.t == b.t && (a.surface < b.surface ||
                                          (a.surface == b.surface && a.triangle < b.triangle)));
    });
  }
}

}  // namespace truelight::rt
