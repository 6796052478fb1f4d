// The first surface along the ray through each pixel centre: the fragment that wins the depth
// test where only opaque geometry is drawn. Traced in 4x4 tiles as coherent 16-wide packets
// over TBB; each pixel's result depends on nothing but its own ray, so the output is identical
// whatever the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/ray_scene.hpp"

namespace truelight::rt {

struct PrimaryHit {
  std::int32_t surface = -1;  // index into RayScene::surfaces(); -1: nothing (sky)
  std::int32_t triangle = -1;
  float u = 0.0f;  // Embree's barycentrics: the hit is (1-u-v) p0 + u p1 + v p2
  float v = 0.0f;
  float t = 0.0f;  // distance along the unit world-space ray
};

// Row-major, row 0 at the top; width() * height() entries. Rays start at the near plane and end
// at the far plane, as OpenGL's clipping does.
std::vector<PrimaryHit> tracePrimaryVisibility(const RayScene& scene, const CameraModel& camera);
// The same into `out`, resized to width() * height() and every entry written: a frame rendered
// into the previous frame's buffer, as a viewer renders into its framebuffer (a new 18 MB
// buffer per 1280x720 frame is that many page faults).
void tracePrimaryVisibility(const RayScene& scene, const CameraModel& camera,
                            std::vector<PrimaryHit>& out);

}  // namespace truelight::rt
