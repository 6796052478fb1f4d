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

}  // namespace

void nearMissesOf(const Frame& f, const NearMissLayer& layer, int s, int firstTriangle,
                  int lastTriangle, std::vector<std::pair<std::size_t, unsigned>>& out) {
  const IdPlane& plane = *layer.plane;
  const int w = f.camera.width(), h = f.camera.height();
  const double d = kEdgeDistancePixels;
  const double near = f.camera.near();
  const Surface& surface = plane.set->surfaces()[s];
  const scenes::Mesh& mesh = f.scene.meshes[surface.mesh];
  for (int t = firstTriangle; t < lastTriangle; ++t) {
    const std::uint32_t* index = &mesh.indices[3 * static_cast<std::size_t>(t)];
    glm::dvec3 view[3];
    for (int k = 0; k < 3; ++k) {
      view[k] = glm::dvec3(f.view * glm::dvec4(surface.positions[index[k]], 1.0));
    }
    // Clipped at depth = near (Sutherland-Hodgman: at most 4 vertices), then projected.
    glm::dvec2 v[4];
    int n = 0;
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 &a = view[k], &b = view[(k + 1) % 3];
      const double da = -a.z - near, db = -b.z - near;
      const auto project = [&](const glm::dvec3& p) {
        const glm::dvec2 q = f.camera.imagePoint(p, std::max(-p.z, near));
        finite = finite && std::isfinite(q.x) && std::isfinite(q.y);
        return q;
      };
      if (da >= 0.0) v[n++] = project(a);
      if ((da >= 0.0) != (db >= 0.0)) v[n++] = project(a + (b - a) * (da / (da - db)));
    }
    if (n < 2 || !finite) continue;  // behind the near plane, or not bounded
    glm::dvec2 low(std::numeric_limits<double>::infinity()), high(-low);
    for (int k = 0; k < n; ++k) {
      low = glm::min(low, v[k]);
      high = glm::max(high, v[k]);
    }
    if (high.x < -d || high.y < -d || low.x > w + d || low.y > h + d) continue;  // off the image
    double area = 0.0;
    for (int k = 0; k < n; ++k) {
      area += v[k].x * v[(k + 1) % n].y - v[(k + 1) % n].x * v[k].y;
    }
    // Strictly inside (a centre on an edge is a near miss too: a ray there may miss it).
    const auto inside = [&](glm::dvec2 q) {
      if (area == 0.0) return false;
      for (int k = 0; k < n; ++k) {
        const glm::dvec2 a = v[k], b = v[(k + 1) % n];
        const double e = (b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y);
        if (!(e * area > 0.0)) return false;
      }
      return true;
    };
    const auto shownAround = [&](int x, int y) {
      for (int qy = std::max(y - 1, 0); qy <= std::min(y + 1, h - 1); ++qy) {
        for (int qx = std::max(x - 1, 0); qx <= std::min(x + 1, w - 1); ++qx) {
          const EdgeIds& q = (*plane.pixels)[static_cast<std::size_t>(qy) * w + qx];
          if (q.*plane.surface == s && q.*plane.triangle == t) return true;
        }
      }
      return false;
    };
    for (int k = 0; k < n; ++k) {
      const glm::dvec2 a = v[k], b = v[(k + 1) % n];
      const glm::dvec2 e = b - a;
      const double length2 = glm::dot(e, e);
      if (!(length2 > 0.0)) continue;  // a point: the edges on either side end at it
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
        const double u =
            along != 0.0 ? std::clamp((c - (alongX ? a.x : a.y)) / along, 0.0, 1.0) : 0.0;
        const double other = std::clamp(alongX ? a.y + u * e.y : a.x + u * e.x, -2.0, across + 2.0);
        const double band = 2.0 * d + 1e-6;
        const int j0 = std::max(static_cast<int>(std::ceil(other - 0.5 - band)), 0);
        const int j1 = std::min(static_cast<int>(std::floor(other - 0.5 + band)), across - 1);
        for (int j = j0; j <= j1; ++j) {
          const glm::dvec2 q = alongX ? glm::dvec2(c, j + 0.5) : glm::dvec2(j + 0.5, c);
          const double r = std::clamp(glm::dot(q - a, e) / length2, 0.0, 1.0);
          const glm::dvec2 nearest = a + r * e;
          if (glm::length(q - nearest) >= d || inside(q)) continue;
          const int x = static_cast<int>(q.x), y = static_cast<int>(q.y);
          if (shownAround(x, y)) continue;  // the neighbour passes see it
          const EdgeIds& own = (*plane.pixels)[static_cast<std::size_t>(y) * w + x];
          if (sameOrContinuous(f, *plane.set, own.*plane.surface, own.*plane.triangle, s, t)) {
            continue;  // a triangle across a shared edge: the same values on both sides
          }
          // What a ray meets just inside the triangle, next to the centre: from the edge's
          // nearest point along its inward normal, 1e-3 px or half way across a thinner sliver.
          const glm::dvec2 inward =
              glm::dvec2(-e.y, e.x) * ((area > 0.0 ? 1.0 : -1.0) / std::sqrt(length2));
          double inset = 1e-3;
          for (int o = 0; o < n; ++o) {
            if (o == k) continue;
            const glm::dvec2 p0 = v[o], p1 = v[(o + 1) % n];
            const glm::dvec2 normal(-(p1 - p0).y, (p1 - p0).x);
            const double facing = glm::dot(inward, normal);
            if (facing == 0.0) continue;
            const double reach = glm::dot(p0 - nearest, normal) / facing;
            if (reach > 0.0) inset = std::min(inset, 0.5 * reach);
          }
          const glm::dvec2 probe = nearest + inward * inset;
          const std::optional<double> tfar = drawnBefore(f, *plane.set, probe.x, probe.y);
          if (!tfar) continue;
          const SurfaceHit hit = nearestAt(f, *plane.set, probe.x, probe.y, *tfar);
          if (sameOrContinuous(f, *plane.set, hit.surface, hit.triangle, s, t)) {
            out.emplace_back(static_cast<std::size_t>(y) * w + x, layer.bit);
          }
        }
      }
    }
  }
}

}  // namespace truelight::rt::detail
