#include "edge_pass.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/glm.hpp>

namespace truelight::rt::detail {

namespace {

// Where a ray through (sx, sy) stops for `set` (its tfar), or nullopt where the set is not drawn
// there at all (the stencil over an outlined object, for the shells).
std::optional<double> drawnBefore(const Frame& f, const RayScene& set, double sx, double sy) {
  double tfar = std::numeric_limits<double>::max();
  if (&set == &f.opaque) return tfar;
  const SurfaceHit opaque = nearestAt(f, f.opaque, sx, sy, tfar);
  const bool shellsDrawn = stencilLetsShells(f, opaque);
  if (opaque.surface >= 0) tfar = opaque.t;
  if (&set == &f.shells) return shellsDrawn ? std::optional<double>(tfar) : std::nullopt;
  if (shellsDrawn && !f.shells.surfaces().empty()) {
    const SurfaceHit shell = nearestAt(f, f.shells, sx, sy, tfar);
    if (shell.surface >= 0) tfar = std::min(tfar, shell.t);
  }
  return tfar;
}

// Whether any pixel of the 3x3 neighbourhood of (x, y) shows triangle t of surface s.
bool shownAround(const Frame& f, const IdPlane& plane, int s, int t, int x, int y) {
  const int w = f.camera.width(), h = f.camera.height();
  for (int qy = std::max(y - 1, 0); qy <= std::min(y + 1, h - 1); ++qy) {
    for (int qx = std::max(x - 1, 0); qx <= std::min(x + 1, w - 1); ++qx) {
      const EdgeIds& q = (*plane.pixels)[static_cast<std::size_t>(qy) * w + qx];
      if (q.*plane.surface == s && q.*plane.triangle == t) return true;
    }
  }
  return false;
}

// Whether the centre q near edge k of triangle t (its nearest point on the edge `nearest`) is
// a near miss: no neighbour shows t, the pixel's own triangle is not t or continuous with it,
// and t is what the frame draws just inside the edge there.
bool nearMissAt(const Frame& f, const NearMissLayer& layer, int s, int t,
                const ClippedTriangle& clipped, double area, int k, glm::dvec2 q,
                glm::dvec2 nearest) {
  const IdPlane& plane = *layer.plane;
  const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
  if (shownAround(f, plane, s, t, x, y)) return false;  // the neighbour passes see it
  const EdgeIds& own = (*plane.pixels)[static_cast<std::size_t>(y) * f.camera.width() + x];
  if (sameOrContinuous(f, *plane.set, own.*plane.surface, own.*plane.triangle, s, t)) {
    return false;  // a triangle across a shared edge: the same values on both sides
  }
  const glm::dvec2 probe = probeInside(clipped, area, k, nearest);
  const std::optional<double> tfar = drawnBefore(f, *plane.set, probe.x, probe.y);
  if (!tfar) return false;
  const SurfaceHit hit = nearestAt(f, *plane.set, probe.x, probe.y, *tfar);
  return sameOrContinuous(f, *plane.set, hit.surface, hit.triangle, s, t);
}

// The near misses along edge k of triangle t (clipped and projected), each centre within
// kEdgeDistancePixels outside it tried once.
void nearMissesAlong(const Frame& f, const NearMissLayer& layer, int s, int t,
                     const ClippedTriangle& clipped, double area, int k,
                     std::vector<std::pair<std::size_t, unsigned>>& out) {
  const int w = f.camera.width(), h = f.camera.height();
  const double d = kEdgeDistancePixels;
  const int n = clipped.n;
  const glm::dvec2 a = clipped.v[k], b = clipped.v[(k + 1) % n];
  const glm::dvec2 e = b - a;
  const double length2 = glm::dot(e, e);
  if (!(length2 > 0.0)) return;  // a point: the edges on either side end at it
  // Every centre within d of the segment lies in its bounding box widened by d; with
  // |slope| <= 1 along the walk, less than 2d across from where the segment (its end, beyond
  // it) crosses its column. Only the centres that close are tried (1e-6 px more for the
  // rounding): at d = 0.01 px, a column mostly has none.
  const bool alongX = std::abs(e.x) >= std::abs(e.y);
  const int extent = alongX ? w : h, across = alongX ? h : w;
  const double lo = (alongX ? std::min(a.x, b.x) : std::min(a.y, b.y)) - d;
  const double hi = (alongX ? std::max(a.x, b.x) : std::max(a.y, b.y)) + d;
  const int first = static_cast<int>(std::clamp(std::ceil(lo - 0.5), 0.0, extent - 1.0));
  const int last = static_cast<int>(std::clamp(std::floor(hi - 0.5), -1.0, extent - 1.0));
  for (int i = first; i <= last; ++i) {
    const double c = i + 0.5;
    const double along = alongX ? e.x : e.y;
    const double u = along != 0.0 ? std::clamp((c - (alongX ? a.x : a.y)) / along, 0.0, 1.0) : 0.0;
    const double other = std::clamp(alongX ? a.y + u * e.y : a.x + u * e.x, -2.0, across + 2.0);
    const double band = 2.0 * d + 1e-6;
    const int j0 = std::max(static_cast<int>(std::ceil(other - 0.5 - band)), 0);
    const int j1 = std::min(static_cast<int>(std::floor(other - 0.5 + band)), across - 1);
    for (int j = j0; j <= j1; ++j) {
      const glm::dvec2 q = alongX ? glm::dvec2(c, j + 0.5) : glm::dvec2(j + 0.5, c);
      const double r = std::clamp(glm::dot(q - a, e) / length2, 0.0, 1.0);
      const glm::dvec2 nearest = a + r * e;
      if (glm::length(q - nearest) >= d || strictlyInside(clipped, area, q)) continue;
      if (nearMissAt(f, layer, s, t, clipped, area, k, q, nearest)) {
        out.emplace_back(
            static_cast<std::size_t>(static_cast<int>(q.y)) * w + static_cast<int>(q.x), layer.bit);
      }
    }
  }
}

}  // namespace

ClippedTriangle clipAtNearPlane(const CameraModel& camera, const glm::dvec3 (&view)[3]) {
  ClippedTriangle c;
  const double near = camera.near();
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 &a = view[k], &b = view[(k + 1) % 3];
    const double da = -a.z - near, db = -b.z - near;
    const auto project = [&](const glm::dvec3& p) {
      const glm::dvec2 q = camera.imagePoint(p, std::max(-p.z, near));
      c.finite = c.finite && std::isfinite(q.x) && std::isfinite(q.y);
      return q;
    };
    if (da >= 0.0) c.v[c.n++] = project(a);
    if ((da >= 0.0) != (db >= 0.0)) c.v[c.n++] = project(a + (b - a) * (da / (da - db)));
  }
  return c;
}

double twiceSignedArea(const ClippedTriangle& c) {
  double area = 0.0;
  for (int k = 0; k < c.n; ++k) {
    area += c.v[k].x * c.v[(k + 1) % c.n].y - c.v[(k + 1) % c.n].x * c.v[k].y;
  }
  return area;
}

bool strictlyInside(const ClippedTriangle& c, double area, glm::dvec2 q) {
  if (area == 0.0) return false;
  for (int k = 0; k < c.n; ++k) {
    const glm::dvec2 a = c.v[k], b = c.v[(k + 1) % c.n];
    const double e = (b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y);
    if (!(e * area > 0.0)) return false;
  }
  return true;
}

glm::dvec2 probeInside(const ClippedTriangle& c, double area, int k, glm::dvec2 nearest) {
  const glm::dvec2 e = c.v[(k + 1) % c.n] - c.v[k];
  const glm::dvec2 inward =
      glm::dvec2(-e.y, e.x) * ((area > 0.0 ? 1.0 : -1.0) / std::sqrt(glm::dot(e, e)));
  double inset = 1e-3;
  for (int o = 0; o < c.n; ++o) {
    if (o == k) continue;
    const glm::dvec2 p0 = c.v[o], p1 = c.v[(o + 1) % c.n];
    const glm::dvec2 normal(-(p1 - p0).y, (p1 - p0).x);
    const double facing = glm::dot(inward, normal);
    if (facing == 0.0) continue;
    const double reach = glm::dot(p0 - nearest, normal) / facing;
    if (reach > 0.0) inset = std::min(inset, 0.5 * reach);
  }
  return nearest + inward * inset;
}

void nearMissesOf(const Frame& f, const NearMissLayer& layer, int s, int firstTriangle,
                  int lastTriangle, std::vector<std::pair<std::size_t, unsigned>>& out) {
  const IdPlane& plane = *layer.plane;
  const int w = f.camera.width(), h = f.camera.height();
  const double d = kEdgeDistancePixels;
  const Surface& surface = plane.set->surfaces()[s];
  const scenes::Mesh& mesh = f.scene.meshes[surface.mesh];
  for (int t = firstTriangle; t < lastTriangle; ++t) {
    const std::uint32_t* index = &mesh.indices[3 * static_cast<std::size_t>(t)];
    glm::dvec3 view[3];
    for (int k = 0; k < 3; ++k) {
      view[k] = glm::dvec3(f.view * glm::dvec4(surface.positions[index[k]], 1.0));
    }
    const ClippedTriangle clipped = clipAtNearPlane(f.camera, view);
    if (clipped.n < 2 || !clipped.finite) continue;  // behind the near plane, or not bounded
    glm::dvec2 low(std::numeric_limits<double>::infinity()), high(-low);
    for (int k = 0; k < clipped.n; ++k) {
      low = glm::min(low, clipped.v[k]);
      high = glm::max(high, clipped.v[k]);
    }
    if (high.x < -d || high.y < -d || low.x > w + d || low.y > h + d) continue;  // off the image
    const double area = twiceSignedArea(clipped);
    for (int k = 0; k < clipped.n; ++k) nearMissesAlong(f, layer, s, t, clipped, area, k, out);
  }
}

}  // namespace truelight::rt::detail
