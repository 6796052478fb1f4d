// What shading needs of a triangle whatever the pixel, kept per worker for the last few triangles
// it met (neighbouring pixels mostly hit the same ones).
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "exact_geometry.hpp"
#include "frame.hpp"

namespace truelight::rt::detail {

// A table's neighbourhood spread at the last footprint asked for, kept.
class NeighbourhoodAt {
 public:
  glm::dvec4 at(const NeighbourhoodSpreadTable& table, glm::ivec2 origin) {
    if (&table != table_ || origin != origin_) {
      spread_ = table.atFootprint(origin);
      table_ = &table;
      origin_ = origin;
    }
    return spread_;
  }

 private:
  const NeighbourhoodSpreadTable* table_ = nullptr;  // none kept yet
  glm::ivec2 origin_{0};
  glm::dvec4 spread_{0.0};
};

// ---- Per-triangle data ----------------------------------------------------------------------

// What shading needs of one triangle, whatever the pixel: its screen plane, its vertices'
// view-space normals (after the normal hypotheses) and texture coordinates. Neighbouring pixels
// mostly hit the same triangle, so each worker keeps the last few (TriangleCache).
struct TriangleData {
  const RayScene* set = nullptr;
  int surface = -1;
  int triangle = -1;
  TriangleRef tri;
  ScreenPlane plane;
  glm::dvec3 normalViewVertex[3];
  glm::dvec2 uv[3];
  // Whether GL sees the triangle's front (counter-clockwise on screen); set where
  // Frame::needFacing.
  bool frontFacing = true;
  // For the precision of GL's interpolated texture coordinates: the largest 1 / w (view depth)
  // of the vertices, and per component the largest |uv| / w.
  double maxInverseDepth = 0.0;
  glm::dvec2 maxUvOverDepth{0.0};
  // The bounds of the scale factor over a 2x2 quad's fine and coarse derivatives (the same for
  // its four pixels): the last quads seen, by the parity of the quad's column and row (a packet's
  // rows visit two quads side by side, two rows at a time).
  struct QuadBounds {
    int column = -1, windowRow = -1;
    double low = 0.0, high = 0.0;
    double lambdaLow = 0.0, lambdaHigh = 0.0;  // levelUnlessMagnified of low, greatestLevel of high
  };
  QuadBounds quads[4];
  // Whether every LOD range of the packet whose first pixel is (packetColumn, packetRow) reads
  // level 0 alone (magnifiedAcrossPacket); -1: not known yet.
  int packetColumn = -1, packetRow = -1;
  bool packetMagnified = false;
  // Level 0's last LINEAR footprint and its neighbourhood spread: where the texture is magnified,
  // the next fragment mostly falls in the same footprint.
  LinearFootprintCache footprints;
  NeighbourhoodAt neighbourhood;
};

inline glm::dvec2 uvAt(const TriangleData& t, const glm::dvec3& b) {
  glm::dvec2 uv(0.0);
  for (int k = 0; k < 3; ++k) uv += b[k] * t.uv[k];
  return uv;
}

// A direct-mapped cache of per-triangle entries (each with the members set, surface and
// triangle naming the triangle it holds): neighbouring pixels mostly look at the same few.
template <class Entry, unsigned kEntries>
class TriangleSlots {
 public:
  // The entry of (set, surface, triangle); `fill(entry)` where its slot held another triangle.
  template <class Fill>
  Entry& get(const RayScene& set, int surface, int triangle, const Fill& fill) {
    Entry& e = entries_[(static_cast<unsigned>(triangle) * 7u + surface) % kEntries];
    if (e.set != &set || e.surface != surface || e.triangle != triangle) {
      e.set = &set;
      e.surface = surface;
      e.triangle = triangle;
      fill(e);
    }
    return e;
  }

 private:
  Entry entries_[kEntries];
};

class TriangleCache {
 public:
  TriangleData& get(const Frame& f, const RayScene& set, int surface, int triangle,
                    const SurfaceLook& look) {
    return slots_.get(set, surface, triangle,
                      [&](TriangleData& d) { fill(f, set, surface, triangle, look, d); });
  }

 private:
  static void fill(const Frame& f, const RayScene& set, int surface, int triangle,
                   const SurfaceLook& look, TriangleData& d) {
    for (TriangleData::QuadBounds& q : d.quads) q = TriangleData::QuadBounds{};
    d.packetColumn = d.packetRow = -1;
    d.tri = triangleOf(f, set, surface, triangle);
    d.plane = screenPlane(f, d.tri);
    for (int k = 0; k < 3; ++k) {
      const scenes::Vertex& v = d.tri.mesh->vertices[d.tri.index[k]];
      d.normalViewVertex[k] = look.normalView * glm::dvec3(v.normal);
      if (f.recipe.unitVertexNormals) {
        const double length = glm::length(d.normalViewVertex[k]);
        if (length > 0.0) d.normalViewVertex[k] /= length;
      }
      d.uv[k] = glm::dvec2(v.uv);
    }
    if (f.needFacing) {
      // Counter-clockwise seen from the eye: the winding's normal points towards it.
      const glm::dvec3 p0 = d.tri.position(0);
      d.frontFacing =
          glm::dot(glm::cross(d.tri.position(1) - p0, d.tri.position(2) - p0), f.eye - p0) > 0.0;
    }
    d.maxInverseDepth = 0.0;
    d.maxUvOverDepth = glm::dvec2(0.0);
    for (int k = 0; k < 3; ++k) {
      const double w = std::abs((f.view * glm::dvec4(d.tri.position(k), 1.0)).z);
      if (!(w > 0.0)) continue;
      d.maxInverseDepth = std::max(d.maxInverseDepth, 1.0 / w);
      d.maxUvOverDepth = glm::max(d.maxUvOverDepth, glm::abs(d.uv[k]) / w);
    }
  }

  TriangleSlots<TriangleData, 8> slots_;
};

}  // namespace truelight::rt::detail
