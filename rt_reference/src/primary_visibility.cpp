#include "truelight/rt_reference/primary_visibility.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "truelight/rt_reference/packet_tracer.hpp"

namespace truelight::rt {

namespace {

constexpr int kTile = 4;  // 4x4 pixels: one 16-wide packet

void traceTile(const RayScene& scene, const CameraModel& camera, int x0, int y0,
               std::vector<PrimaryHit>& out) {
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  for (int i = 0; i < 16; ++i) {
    const int x = x0 + i % kTile, y = y0 + i / kTile;
    valid[i] = (x < camera.width() && y < camera.height()) ? -1 : 0;
    setLane(packet, i, segmentOf(camera.rayThrough(x + 0.5, y + 0.5)));
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, scene.handle(), &context, &packet);
  for (int i = 0; i < 16; ++i) {
    if (!valid[i]) continue;
    const int x = x0 + i % kTile, y = y0 + i / kTile;
    PrimaryHit& hit = out[static_cast<std::size_t>(y) * camera.width() + x];
    if (packet.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) {
      hit = PrimaryHit{};
      continue;
    }
    hit.surface = static_cast<std::int32_t>(packet.hit.geomID[i]);
    hit.triangle = static_cast<std::int32_t>(packet.hit.primID[i]);
    hit.u = packet.hit.u[i];
    hit.v = packet.hit.v[i];
    hit.t = packet.ray.tfar[i];
  }
}

}  // namespace

std::vector<PrimaryHit> tracePrimaryVisibility(const RayScene& scene, const CameraModel& camera) {
  std::vector<PrimaryHit> hits;
  tracePrimaryVisibility(scene, camera, hits);
  return hits;
}

void tracePrimaryVisibility(const RayScene& scene, const CameraModel& camera,
                            std::vector<PrimaryHit>& out) {
  out.resize(static_cast<std::size_t>(camera.width()) * camera.height());
  const int tilesX = (camera.width() + kTile - 1) / kTile;
  const int tilesY = (camera.height() + kTile - 1) / kTile;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, tilesY, 0, tilesX),
                    [&](const tbb::blocked_range2d<int>& range) {
                      for (int ty = range.rows().begin(); ty != range.rows().end(); ++ty) {
                        for (int tx = range.cols().begin(); tx != range.cols().end(); ++tx) {
                          traceTile(scene, camera, tx * kTile, ty * kTile, out);
                        }
                      }
                    });
}

}  // namespace truelight::rt
