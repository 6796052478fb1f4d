// Coherent 16-wide packets (rtcIntersect16, COHERENT context flag) over a RayScene, in three
// modes: the nearest hit in a segment; whether there is any, some triangles left out
// (rtcOccluded16); and every hit in a segment, collected by a context filter function that
// records each candidate and rejects it so that traversal goes on. Embree may report one triangle
// more than once (spatial splits); the collected hits are deduplicated and sorted by distance.
// Also the nearest hit of one segment on its own (rtcIntersect1), the set-up of a packet's lane
// from a segment (the packet traces and the visibility pass) and of a segment from a camera ray.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/ray_scene.hpp"

namespace truelight::rt {

inline constexpr int kPacketSize = 16;
// Room for this many hits along one ray is made once per list; a ray that meets more makes more
// room (traceAll).
inline constexpr int kCollectedHitsReserved = 32;

struct RaySegment {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0.0, 0.0, -1.0};  // unit
  double tnear = 0.0;
  double tfar = 0.0;
  bool active = false;
  // traceAny: on surface excludeSurface, hits on triangle excludeTriangle and those at distance
  // excludeAt (within 1e-6 of it, relative: the triangles that share an edge or a vertex with
  // it, met where the ray crosses it) are ignored.
  int excludeSurface = -1;
  int excludeTriangle = -1;
  double excludeAt = 0.0;
};

struct SurfaceHit {
  int surface = -1;  // index into RayScene::surfaces(); -1: none
  int triangle = -1;
  double t = 0.0;  // Embree's distance (float precision)
  float u = 0.0f;  // Embree's barycentrics: (1-u-v) p0 + u p1 + v p2
  float v = 0.0f;
};

// Every distinct triangle a ray meets in its segment, by distance.
struct HitList {
  HitList() { hits.reserve(kCollectedHitsReserved); }
  std::vector<SurfaceHit> hits;
};

using SegmentPacket = std::array<RaySegment, kPacketSize>;

// Lane i of an Embree packet: the segment in float, its hit fields invalid (not its valid mask).
inline void setLane(RTCRayHit16& packet, int i, const RaySegment& ray) {
  packet.ray.org_x[i] = static_cast<float>(ray.origin.x);
  packet.ray.org_y[i] = static_cast<float>(ray.origin.y);
  packet.ray.org_z[i] = static_cast<float>(ray.origin.z);
  packet.ray.dir_x[i] = static_cast<float>(ray.direction.x);
  packet.ray.dir_y[i] = static_cast<float>(ray.direction.y);
  packet.ray.dir_z[i] = static_cast<float>(ray.direction.z);
  packet.ray.tnear[i] = static_cast<float>(ray.tnear);
  packet.ray.tfar[i] = static_cast<float>(ray.tfar);
  packet.ray.time[i] = 0.0f;
  packet.ray.mask[i] = 0xFFFFFFFFu;
  packet.ray.id[i] = static_cast<unsigned>(i);
  packet.ray.flags[i] = 0;
  packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
}

// setLane of every lane i with rays[i], the same bytes (eight lanes at a time with AVX2 where the
// module is built for it: the packets' traces run it for every packet).
void setLanes(const SegmentPacket& rays, RTCRayHit16& packet);

// A camera ray (CameraModel::rayThrough) as an active segment between its near and far ends.
inline RaySegment segmentOf(const Ray& ray) {
  RaySegment s;
  s.active = true;
  s.origin = ray.origin;
  s.direction = ray.direction;
  s.tnear = ray.tnear;
  s.tfar = ray.tfar;
  return s;
}

void traceNearest(const RayScene& scene, const SegmentPacket& rays,
                  std::array<SurfaceHit, kPacketSize>& out);
// The same for one segment, on its own (rtcIntersect1, no context flag): where few rays are
// traced, far apart. An inactive segment has no hit.
SurfaceHit traceNearest(const RayScene& scene, const RaySegment& ray);
// Whether each ray meets anything in its segment but what it excludes: an occlusion query,
// which stops at the first hit it accepts.
void traceAny(const RayScene& scene, const SegmentPacket& rays, std::array<bool, kPacketSize>& out);
// The largest of |v.x|, |v.y|, |v.z|: the scale of a point's float rounding, by which othersNear
// widens its boxes and its callers theirs.
inline double largestMagnitude(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Whether any triangle of `scene` but triangle `triangle` of surface `surface` meets the box
// [low, high] (world space; the box widened, for each triangle, by 1e-5 of its coordinates for
// their rounding to float): an Embree point query around the box, each triangle it finds tested
// against the box by separating axes. True where unsure (NaNs, infinities).
bool othersNear(const RayScene& scene, const glm::dvec3& low, const glm::dvec3& high, int surface,
                int triangle);
// Every hit of each ray in its segment, however many (glass: a packet's rays cross every glass
// triangle in front of what they drew). Throws std::bad_alloc where no room can be made.
void traceAll(const RayScene& scene, const SegmentPacket& rays,
              std::array<HitList, kPacketSize>& out);

}  // namespace truelight::rt
