#include "truelight/rt_reference/texture_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace truelight::rt {

namespace {

int wrapIndex(int i, int size, scenes::Wrap wrap) {
  if (wrap == scenes::Wrap::Repeat) {
    const int r = i % size;
    return r < 0 ? r + size : r;
  }
  return std::clamp(i, 0, size - 1);
}

// CLAMP_TO_EDGE clamps the coordinate to [0, 1] before it is scaled (8.14.2); REPEAT wraps the
// texel indices instead, so the coordinate is used as is.
double prepare(double s, scenes::Wrap wrap) {
  return wrap == scenes::Wrap::ClampToEdge ? std::clamp(s, 0.0, 1.0) : s;
}

glm::dvec4 texel(const scenes::Image& image, int x, int y) {
  return glm::dvec4(image.texel(x, y));
}

// A checked floor to int: coordinates from finite scene data stay far inside int's range, but a
// NaN or huge value must not become undefined behaviour.
int floorIndex(double u) {
  const double f = std::floor(u);
  if (!(f > -1e9 && f < 1e9)) return 0;
  return static_cast<int>(f);
}

}  // namespace

glm::dvec4 sampleLevel(const scenes::Image& image, scenes::Wrap wrap, scenes::Filter filter,
                       glm::dvec2 st) {
  const double u = prepare(st.x, wrap) * image.width;
  const double v = prepare(st.y, wrap) * image.height;
  if (filter == scenes::Filter::Nearest) {
    return texel(image, wrapIndex(floorIndex(u), image.width, wrap),
                 wrapIndex(floorIndex(v), image.height, wrap));
  }
  const int i0 = floorIndex(u - 0.5), j0 = floorIndex(v - 0.5);
  const double a = (u - 0.5) - std::floor(u - 0.5);
  const double b = (v - 0.5) - std::floor(v - 0.5);
  const int x0 = wrapIndex(i0, image.width, wrap), x1 = wrapIndex(i0 + 1, image.width, wrap);
  const int y0 = wrapIndex(j0, image.height, wrap), y1 = wrapIndex(j0 + 1, image.height, wrap);
  return (1.0 - a) * (1.0 - b) * texel(image, x0, y0) + a * (1.0 - b) * texel(image, x1, y0) +
         (1.0 - a) * b * texel(image, x0, y1) + a * b * texel(image, x1, y1);
}

glm::dvec4 linearFootprintSpread(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  const double u = prepare(st.x, wrap) * image.width;
  const double v = prepare(st.y, wrap) * image.height;
  const int i0 = floorIndex(u - 0.5), j0 = floorIndex(v - 0.5);
  const int x0 = wrapIndex(i0, image.width, wrap), x1 = wrapIndex(i0 + 1, image.width, wrap);
  const int y0 = wrapIndex(j0, image.height, wrap), y1 = wrapIndex(j0 + 1, image.height, wrap);
  const glm::dvec4 a = texel(image, x0, y0), b = texel(image, x1, y0);
  const glm::dvec4 c = texel(image, x0, y1), d = texel(image, x1, y1);
  return glm::max(glm::max(a, b), glm::max(c, d)) - glm::min(glm::min(a, b), glm::min(c, d));
}

double nearestTexelBoundaryDistance(const scenes::Image& image, scenes::Wrap wrap, glm::dvec2 st) {
  double distance = std::numeric_limits<double>::infinity();
  const double coords[2] = {st.x, st.y};
  const int sizes[2] = {image.width, image.height};
  for (int k = 0; k < 2; ++k) {
    const double u = coords[k] * sizes[k];
    if (wrap == scenes::Wrap::ClampToEdge && (coords[k] <= 0.0 || coords[k] >= 1.0)) continue;
    if (sizes[k] == 1 && wrap == scenes::Wrap::Repeat) continue;  // every texel is the same
    const double nearest = std::round(u);
    // Under CLAMP_TO_EDGE the image's own borders are not boundaries between two texels.
    if (wrap == scenes::Wrap::ClampToEdge && (nearest <= 0.0 || nearest >= sizes[k])) {
      distance = std::min(distance, std::min(std::abs(u - 1.0), std::abs(u - (sizes[k] - 1.0))));
      continue;
    }
    distance = std::min(distance, std::abs(u - nearest));
  }
  return distance;
}

double scaleFactor(const scenes::Image& level0, const UvDerivatives& d) {
  const double w = level0.width, h = level0.height;
  const double x = std::hypot(w * d.dx.x, h * d.dx.y);
  const double y = std::hypot(w * d.dy.x, h * d.dy.y);
  return std::max(x, y);
}

double scaleFactorLowerBound(const scenes::Image& level0, const UvDerivatives& d) {
  const double mu = level0.width * std::max(std::abs(d.dx.x), std::abs(d.dy.x));
  const double mv = level0.height * std::max(std::abs(d.dx.y), std::abs(d.dy.y));
  return std::max(mu, mv);
}

double scaleFactorUpperBound(const scenes::Image& level0, const UvDerivatives& d) {
  const double mu = level0.width * std::max(std::abs(d.dx.x), std::abs(d.dy.x));
  const double mv = level0.height * std::max(std::abs(d.dx.y), std::abs(d.dy.y));
  return mu + mv;
}

double levelOfDetail(const scenes::Texture& texture, double rho) {
  // TEXTURE_MIN_LOD / MAX_LOD default to -1000 / 1000; log2(0) = -inf clamps to -1000.
  const double lambda = std::log2(rho) + texture.sampler.lodBias;
  return std::clamp(std::isnan(lambda) ? 0.0 : lambda, -1000.0, 1000.0);
}

glm::dvec4 sampleTexture(const scenes::Texture& texture, glm::dvec2 st, double lambda) {
  const scenes::Sampler& sampler = texture.sampler;
  // c = 0: the magnification filter equals the minification one within a level (8.14.3).
  if (lambda <= 0.0 || !sampler.mipmaps || texture.levels.size() == 1) {
    return sampleLevel(texture.levels[0], sampler.wrap, sampler.filter, st);
  }
  const int q = static_cast<int>(texture.levels.size()) - 1;
  if (lambda >= q) return sampleLevel(texture.levels[q], sampler.wrap, sampler.filter, st);
  const int d1 = static_cast<int>(std::floor(lambda));
  const double f = lambda - d1;
  const glm::dvec4 t1 = sampleLevel(texture.levels[d1], sampler.wrap, sampler.filter, st);
  const glm::dvec4 t2 = sampleLevel(texture.levels[d1 + 1], sampler.wrap, sampler.filter, st);
  return (1.0 - f) * t1 + f * t2;
}

int nearestLevel(const scenes::Texture& texture, double lambda) {
  if (lambda <= 0.0 || !texture.sampler.mipmaps) return 0;
  const int q = static_cast<int>(texture.levels.size()) - 1;
  return std::min(q, static_cast<int>(std::floor(lambda)));
}

CubeFaceCoordinates cubeFaceCoordinates(glm::dvec3 r) {
  const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  CubeFaceCoordinates out;
  double sc = 0.0, tc = 0.0, ma = 1.0;
  if (ax >= ay && ax >= az) {
    out.face = r.x >= 0.0 ? 0 : 1;
    sc = r.x >= 0.0 ? -r.z : r.z;
    tc = -r.y;
    ma = ax;
  } else if (ay >= az) {
    out.face = r.y >= 0.0 ? 2 : 3;
    sc = r.x;
    tc = r.y >= 0.0 ? r.z : -r.z;
    ma = ay;
  } else {
    out.face = r.z >= 0.0 ? 4 : 5;
    sc = r.z >= 0.0 ? r.x : -r.x;
    tc = -r.y;
    ma = az;
  }
  if (ma > 0.0) out.st = {0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0)};
  return out;
}

glm::dvec4 sampleCubemap(const scenes::Cubemap& cubemap, glm::dvec3 direction) {
  const CubeFaceCoordinates c = cubeFaceCoordinates(direction);
  return sampleLevel(cubemap.faces[c.face], scenes::Wrap::ClampToEdge, scenes::Filter::Linear,
                     c.st);
}

}  // namespace truelight::rt
