// Splitting a model file's polygon into triangles that cover it and keep its winding.
#pragma once

#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace truelight::scenes::detail {

// The n - 2 triangles of the polygon whose corners are `corners` in order, as corner numbers
// (0 ... n - 1), each wound like the polygon. Convex polygons become a fan from corner 0; other
// polygons are cut by ear clipping in the plane that best fits them (Newell's normal), so a
// concave quad or n-gon (a letter, a notched cap) is covered exactly. Degenerate or
// self-intersecting polygons still get n - 2 triangles (where no ear exists, the first corner
// left is cut). Appends to `triangles`.
void triangulatePolygon(std::span<const glm::vec3> corners,
                        std::vector<std::array<int, 3>>& triangles);

}  // namespace truelight::scenes::detail
