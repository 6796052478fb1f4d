// Geometry in double precision: a ray's plane hit on a triangle re-computed from Embree's float
// hit, a triangle's vertices and screen plane, the distances to its edges, whether two
// triangles meet without a discontinuity, and a depth buffer's resolution.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <glm/glm.hpp>

#include "frame.hpp"
#include "truelight/rt_reference/screen_plane.hpp"

namespace truelight::rt::detail {

struct PlaneHit {
  bool ok = false;
  double t = 0.0;
  glm::dvec3 b{0.0};  // barycentrics (1-u-v, u, v), unbounded
};

// Moller-Trumbore without bounds: where the line meets the triangle's plane.
inline PlaneHit intersectPlane(const glm::dvec3& origin, const glm::dvec3& direction,
                               const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& p2) {
  const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::dvec3 pvec = glm::cross(direction, e2);
  const double det = glm::dot(e1, pvec);
  PlaneHit hit;
  if (!(std::abs(det) > 1e-300)) return hit;
  const double inv = 1.0 / det;
  const glm::dvec3 tvec = origin - p0;
  const double u = glm::dot(tvec, pvec) * inv;
  const glm::dvec3 qvec = glm::cross(tvec, e1);
  const double v = glm::dot(direction, qvec) * inv;
  hit.t = glm::dot(e2, qvec) * inv;
  hit.b = {1.0 - u - v, u, v};
  hit.ok = std::isfinite(hit.t);
  return hit;
}

struct TriangleRef {
  const Surface* surface = nullptr;
  const scenes::Mesh* mesh = nullptr;
  int surfaceIndex = -1;
  int triangle = -1;
  std::uint32_t index[3] = {0, 0, 0};
  const glm::dvec3& position(int k) const { return surface->positions[index[k]]; }
};

inline glm::dvec3 viewPoint(const Frame& f, const glm::dvec3& world) {
  return glm::dvec3(f.view * glm::dvec4(world, 1.0));
}

// The point of a triangle with barycentrics b, in world and in view space: computed once per
// fragment, for the packet's spot cull and for its shading alike.
struct SurfacePoint {
  glm::dvec3 world{0.0}, view{0.0};
};

inline SurfacePoint surfacePoint(const Frame& f, const TriangleRef& tri, const glm::dvec3& b) {
  SurfacePoint p;
  for (int k = 0; k < 3; ++k) p.world += b[k] * tri.position(k);
  p.view = viewPoint(f, p.world);
  return p;
}

inline TriangleRef triangleOf(const Frame& f, const RayScene& set, int surfaceIndex, int triangle) {
  TriangleRef ref;
  ref.surface = &set.surfaces()[surfaceIndex];
  ref.mesh = &f.scene.meshes[ref.surface->mesh];
  ref.surfaceIndex = surfaceIndex;
  ref.triangle = triangle;
  for (int k = 0; k < 3; ++k) ref.index[k] = ref.mesh->indices[3 * triangle + k];
  return ref;
}

inline ScreenPlane screenPlane(const Frame& f, const TriangleRef& tri) {
  return ScreenPlane({f.eye, f.screenDx, f.screenDy, f.screenD0}, tri.position(0), tri.position(1),
                     tri.position(2));
}

// Signed screen-space distances (pixels, positive inside) from (sx, sy) to the lines of the
// triangle's three edges (edge k is opposite vertex k); nullopt where the plane is not in front.
inline std::optional<std::array<double, 3>> edgeDistances(const ScreenPlane& plane, double sx,
                                                          double sy) {
  glm::dvec3 b, gx, gy;
  if (!plane.at(sx, sy, b)) return std::nullopt;
  plane.gradient(sx, sy, gx, gy);
  std::array<double, 3> d{};
  for (int k = 0; k < 3; ++k) {
    const double g = std::sqrt(gx[k] * gx[k] + gy[k] * gy[k]);
    d[k] = g > 0.0 ? b[k] / g : std::numeric_limits<double>::infinity();
  }
  return d;
}

// Two triangles meet without a discontinuity when they are of one surface and share an edge's
// two vertices (so every attribute interpolates identically along it).
inline bool continuous(const TriangleRef& a, const TriangleRef& b) {
  if (a.surface != b.surface) return false;
  if (a.triangle == b.triangle) return true;
  int shared = 0;
  for (std::uint32_t i : a.index) {
    for (std::uint32_t j : b.index) shared += (i == j) ? 1 : 0;
  }
  return shared >= 2;
}

// The view-space depth resolution of a 24-bit depth buffer at view depth d (> 0).
inline double depthStep(const CameraModel& camera, double d) {
  const double n = camera.near(), fa = camera.far();
  return 0x1p-24 * (fa - n) * d * d / (fa * n);
}

}  // namespace truelight::rt::detail
