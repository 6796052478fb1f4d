#include "polygon_triangulation.hpp"

#include <cmath>

namespace truelight::scenes::detail {
namespace {

// The polygon projected onto the plane of its dominant normal axis, oriented so that a convex
// corner turns left (positive turn()).
class ProjectedPolygon {
 public:
  explicit ProjectedPolygon(std::span<const glm::vec3> corners) {
    glm::dvec3 normal(0.0);
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i < n; ++i) {
      const glm::dvec3 a(corners[i]);
      const glm::dvec3 b(corners[(i + 1) % n]);
      normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                           (a.x - b.x) * (a.y + b.y));
    }
    const glm::dvec3 size = glm::abs(normal);
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    // (u, v) follow `axis` cyclically, so the projection's signed area has the sign of
    // normal[axis]; a negative one is mirrored.
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double mirror = normal[axis] < 0.0 ? -1.0 : 1.0;
    points_.reserve(n);
    for (const glm::vec3& c : corners) points_.emplace_back(c[u], mirror * c[v]);
  }

  // > 0 when going a -> b -> c turns left.
  double turn(int a, int b, int c) const {
    const glm::dvec2 ab = points_[b] - points_[a];
    const glm::dvec2 ac = points_[c] - points_[a];
    return ab.x * ac.y - ab.y * ac.x;
  }

  // Whether p lies inside or on triangle (a, b, c), a counter-clockwise triangle; a point at
  // one of the triangle's corners (a repeated position) does not count.
  bool inTriangle(int p, int a, int b, int c) const {
    const glm::dvec2& q = points_[p];
    if (q == points_[a] || q == points_[b] || q == points_[c]) return false;
    return turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
  }

 private:
  std::vector<glm::dvec2> points_;
};

class EarClipper {
 public:
  EarClipper(const ProjectedPolygon& polygon, int n)
      : polygon_(polygon), previous_(n), next_(n), reflex_(n), ear_(n), remaining_(n) {
    for (int i = 0; i < n; ++i) {
      previous_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    for (int i = 0; i < n; ++i) reflex_[i] = isReflex(i);
    for (int i = 0; i < n; ++i) ear_[i] = isEar(i);
  }

  void run(std::vector<std::array<int, 3>>& triangles) {
    int corner = 0;
    while (remaining_ > 3) {
      int candidate = corner;
      for (int step = 0; step < remaining_ && !ear_[candidate]; ++step) {
        candidate = next_[candidate];
      }
      // No ear (a degenerate or self-intersecting polygon): cut where the walk started.
      if (!ear_[candidate]) candidate = corner;
      triangles.push_back({previous_[candidate], candidate, next_[candidate]});
      corner = cut(candidate);
    }
    triangles.push_back({previous_[corner], corner, next_[corner]});
  }

 private:
  bool isReflex(int i) const { return polygon_.turn(previous_[i], i, next_[i]) <= 0.0; }

  bool isEar(int i) const {
    if (reflex_[i]) return false;
    const int a = previous_[i];
    const int c = next_[i];
    for (int p = next_[c]; p != a; p = next_[p]) {
      if (reflex_[p] && polygon_.inTriangle(p, a, i, c)) return false;
    }
    return true;
  }

  // Removes corner i and returns its predecessor, whose neighbourhood changed.
  int cut(int i) {
    const int a = previous_[i];
    const int c = next_[i];
    next_[a] = c;
    previous_[c] = a;
    --remaining_;
    for (const int j : {a, c}) reflex_[j] = isReflex(j);
    for (const int j : {a, c}) ear_[j] = isEar(j);
    return a;
  }

  const ProjectedPolygon& polygon_;
  std::vector<int> previous_;
  std::vector<int> next_;
  std::vector<char> reflex_;
  std::vector<char> ear_;
  int remaining_;
};

}  // namespace

void triangulatePolygon(std::span<const glm::vec3> corners,
                        std::vector<std::array<int, 3>>& triangles) {
  const int n = static_cast<int>(corners.size());
  if (n < 3) return;
  bool convex = n == 3;
  if (!convex) {
    const ProjectedPolygon polygon(corners);
    convex = true;
    for (int i = 0; i < n && convex; ++i)
      convex = polygon.turn((i + n - 1) % n, i, (i + 1) % n) > 0.0;
    if (!convex) {
      EarClipper(polygon, n).run(triangles);
      return;
    }
  }
  for (int i = 1; i + 1 < n; ++i) triangles.push_back({0, i, i + 1});
}

}  // namespace truelight::scenes::detail
