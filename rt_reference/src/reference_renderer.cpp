#include "truelight/rt_reference/reference_renderer.hpp"

#if defined(__AVX__)
#include <immintrin.h>
#endif
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include "fragment_readings.hpp"
#include "truelight/images/plane_allocator.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/rt_reference/light_rig.hpp"
#include "truelight/rt_reference/packet_tracer.hpp"
#include "truelight/rt_reference/ray_scene.hpp"
#include "truelight/rt_reference/readings.hpp"
#include "truelight/rt_reference/screen_plane.hpp"
#include "truelight/rt_reference/spot_cull.hpp"
#include "truelight/rt_reference/texture_sampler.hpp"
#include "truelight/rt_reference/tile_cover.hpp"
#include "truelight/rt_reference/uniform_neighbourhoods.hpp"
#include "truelight/scenes/shading_material.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::rt {

namespace {

namespace sh = shading;
namespace layers = images::layers;
namespace mask = images::layers::mask;

// One 16-wide packet: TILE_W x TILE_H pixels.
constexpr int kTileW = 4, kTileH = 4;
static_assert(kTileW * kTileH == kPacketSize);
// Measured (bench/rt_visibility_bench, BM_PrimaryVisibility/1280/720/0..2, street night, 1 thread):
// LOW, MEDIUM and HIGH trace the street alike (19.8, 20.2, 20.1 Mrays/s, within noise) and the
// three scenes build in about 1 ms; the frame's time is shading, not traversal.
constexpr RTCBuildQuality kBuildQuality = RTC_BUILD_QUALITY_MEDIUM;
// GL rasterizers snap vertices to 1/256 pixel (8 sub-pixel bits, llvmpipe) or finer: an edge may
// move by about 0.006 px, so a centre closer than this to an edge may be covered either way.
constexpr double kEdgeDistancePixels = 0.01;
constexpr double kDepthSteps = 2.0;            // of a 24-bit depth buffer
constexpr double kConeTolerance = 1e-4;        // on cos gamma (docs/SHADING.md, parity test)
constexpr double kCelTolerance = 1e-4;         // on a sun factor
constexpr double kTerminatorTolerance = 1e-4;  // on N.L
// GL lets an implementation approximate lambda; llvmpipe's stays within 1/16 of the bounds here
// (street, day and night, two cameras: 1/32 leaves 31 stable pixels outside by up to 5.6e-4).
constexpr double kLodSlack = 1.0 / 16.0;
const glm::dvec4 kClearColor(0.0, 0.0, 0.0, 0.0);
const glm::dvec4 kOutlineColor(0.0, 0.0, 0.0, 1.0);

glm::vec3 toFloat(const glm::dvec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

// How one surface is shaded: its material and texture (after the stale-* hypotheses) and the
// matrix that takes its object-space normals to view space.
struct SurfaceLook {
  sh::Material material{};
  const scenes::Texture* texture = nullptr;
  glm::dmat3 normalView{1.0};
  int drawRank = 0;  // glass: position in the back-to-front order
};

// What bounds a LINEAR lookup's move on one level: the greatest minus the least texel, channel
// by channel, and the 4x4 neighbourhood spread tabulated where the level is not too large
// (kMaxTabulatedTexels; larger ones compute it at each lookup, the same value).
struct TexelBounds {
  glm::dvec4 range{0.0};
  std::optional<NeighbourhoodSpreadTable> neighbourhood;
};

// 2^18 texels: 8 MB of table, up to 11 MB for a 512x512 texture's levels; and 64 MB in all, the
// scene's textures in order (the rest computes the spread at each lookup).
constexpr std::size_t kMaxTabulatedTexels = std::size_t{1} << 18;
constexpr std::size_t kTableBudgetBytes = std::size_t{64} << 20;

// The spots a set of points may see, in scene order: all of the rig's, or those whose cone (with
// the cull's margin) may meet the ball around a packet's opaque fragments (spotsNear).
struct SpotCandidates {
  int index[sh::kMaxSpotLights];
  // What holds for the spot at every one of the points (spotsNear; false where not known): they
  // all lie inside its cone, kConeTolerance (plus 1e-6 for the cone's float axis) inside it in
  // cosine (its cull test passes, its cone-edge bit cannot be set); they all lie nearer than
  // kAttenuationEnd less 0.01 (its shared attenuation is not 0: that takes 10 - 3e-4 or more).
  bool inside[sh::kMaxSpotLights];
  bool lit[sh::kMaxSpotLights];
  int count = 0;
};

struct Frame {
  Frame(const scenes::Scene& s, const CameraModel& c, const ReferenceSettings& st,
        const RayScene& o, const RayScene& sh, const RayScene& g)
      : scene(s), camera(c), settings(st), opaque(o), shells(sh), glass(g) {}
  const scenes::Scene& scene;
  const CameraModel& camera;
  const ReferenceSettings& settings;
  const RayScene& opaque;
  const RayScene& shells;
  const RayScene& glass;
  // The packets' tiles where the shells and the glass may be met (the others skip those traces).
  std::optional<TileCover> shellTiles, glassTiles;
  LightRig rig;
  sh::ShadingConfig config{};
  sh::ShadingConfig unbanded{};
  bool bandsMatter = true;  // cel bands on and a sun with diffuse or specular light
  sh::SpotCone spotCones[sh::kMaxSpotLights]{};    // sh::spotCone of each spot of the rig
  double spotCullCosine[sh::kMaxSpotLights]{};     // the cos of its outer cone edge (its model's)
  SpotBallTest spotBalls[sh::kMaxSpotLights];      // its cone less the cull's margin (the cull)
  SpotBallTest spotInteriors[sh::kMaxSpotLights];  // inside its cone-edge band (SpotCandidates)
  SpotCandidates allSpots;                         // every spot of the rig
  // For the mask: whether each spot has specular light; the sun's L, whether it has light at
  // all, diffuse or specular.
  bool spotSpecular[sh::kMaxSpotLights]{};
  glm::vec3 sunToLight{0.0f};
  bool sunOn = false;   // any colour (ambient included) non-zero
  bool sunLit = false;  // diffuse or specular non-zero
  bool sunSpecular = false;
  // A spot-ambient reading under which a spot lights outside its cone: no spot is culled.
  bool spotsEverywhere = false;
  // Whether shading needs each triangle's facing (two-sided lighting, the readings layers).
  bool needFacing = false;
  ReadingLights readingLights;  // where the readings layers are written
  std::vector<SurfaceLook> opaqueLooks;
  std::vector<SurfaceLook> glassLooks;
  // Per texture of the scene, per level: what bounds a LINEAR lookup's move (TexelBounds).
  const std::vector<std::vector<TexelBounds>>* texelBounds = nullptr;
  // Per texture: the scale factor below which the greatest end of a LOD range is <= 0
  // (greatestLevel).
  const std::vector<double>* greatestLevelBelowZero = nullptr;
  glm::dvec3 eye{0.0};
  glm::dmat3 worldFromViewLinear{1.0};
  glm::dmat4 view{1.0};
  // The world-space ray direction through image point (x, y) is x Dx + y Dy + D0.
  glm::dvec3 screenDx{0.0}, screenDy{0.0}, screenD0{0.0};
  // The depth-fight window along a ray is fightWindowScale t^2 / tnear (renderPacket):
  // kDepthSteps depthStep(1) near.
  double fightWindowScale = 0.0;
};

// The index in f.scene.textures of one of its textures.
std::size_t textureIndex(const Frame& f, const scenes::Texture& texture) {
  return static_cast<std::size_t>(&texture - f.scene.textures.data());
}

Hypothesis hypothesisOf(const Frame& f) {
  return f.settings.hypothesis.kind;
}

// ---- Geometry in double precision -----------------------------------------------------------

struct PlaneHit {
  bool ok = false;
  double t = 0.0;
  glm::dvec3 b{0.0};  // barycentrics (1-u-v, u, v), unbounded
};

// Moller-Trumbore without bounds: where the line meets the triangle's plane.
PlaneHit intersectPlane(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& p0,
                        const glm::dvec3& p1, const glm::dvec3& p2) {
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

glm::dvec3 viewPoint(const Frame& f, const glm::dvec3& world) {
  return glm::dvec3(f.view * glm::dvec4(world, 1.0));
}

// The point of a triangle with barycentrics b, in world and in view space: computed once per
// fragment, for the packet's spot cull and for its shading alike.
struct SurfacePoint {
  glm::dvec3 world{0.0}, view{0.0};
};

SurfacePoint surfacePoint(const Frame& f, const TriangleRef& tri, const glm::dvec3& b) {
  SurfacePoint p;
  for (int k = 0; k < 3; ++k) p.world += b[k] * tri.position(k);
  p.view = viewPoint(f, p.world);
  return p;
}

TriangleRef triangleOf(const Frame& f, const RayScene& set, int surfaceIndex, int triangle) {
  TriangleRef ref;
  ref.surface = &set.surfaces()[surfaceIndex];
  ref.mesh = &f.scene.meshes[ref.surface->mesh];
  ref.surfaceIndex = surfaceIndex;
  ref.triangle = triangle;
  for (int k = 0; k < 3; ++k) ref.index[k] = ref.mesh->indices[3 * triangle + k];
  return ref;
}

ScreenPlane screenPlane(const Frame& f, const TriangleRef& tri) {
  return ScreenPlane({f.eye, f.screenDx, f.screenDy, f.screenD0}, tri.position(0), tri.position(1),
                     tri.position(2));
}

// Signed screen-space distances (pixels, positive inside) from (sx, sy) to the lines of the
// triangle's three edges (edge k is opposite vertex k); nullopt where the plane is not in front.
std::optional<std::array<double, 3>> edgeDistances(const ScreenPlane& plane, double sx, double sy) {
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
bool continuous(const TriangleRef& a, const TriangleRef& b) {
  if (a.surface != b.surface) return false;
  if (a.triangle == b.triangle) return true;
  int shared = 0;
  for (std::uint32_t i : a.index) {
    for (std::uint32_t j : b.index) shared += (i == j) ? 1 : 0;
  }
  return shared >= 2;
}

// The view-space depth resolution of a 24-bit depth buffer at view depth d (> 0).
double depthStep(const CameraModel& camera, double d) {
  const double n = camera.near(), fa = camera.far();
  return 0x1p-24 * (fa - n) * d * d / (fa * n);
}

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

glm::dvec2 uvAt(const TriangleData& t, const glm::dvec3& b) {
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
      if (hypothesisOf(f) == Hypothesis::NormalizedPerVertex) {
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

// ---- Texturing ------------------------------------------------------------------------------

struct TextureLookup {
  // nominal, and the per-channel least and greatest over the LOD range
  glm::dvec4 color[3] = {glm::dvec4(1.0), glm::dvec4(1.0), glm::dvec4(1.0)};
  double lambda[3] = {0.0, 0.0, 0.0};  // nominal, least, greatest (see levelsOfDetail)
};

// levelOfDetail where its value matters. A lambda <= 0 only ever selects level 0 (magnification;
// the first level of the NEAREST boundary test), and rho <= 1 with a bias <= 0 gives one
// (log2(rho) <= 0): 0 is returned there without the logarithm. 81% of the night overview's
// textured fragments are magnified.
double levelUnlessMagnified(const scenes::Texture& texture, double rho) {
  if (rho <= 1.0 && texture.sampler.lodBias <= 0.0f) return 0.0;
  return levelOfDetail(texture, rho);
}

// The scale factor below which the texture's LOD ranges end at or below 0 (greatestLevel).
double levelZeroBelow(const Frame& f, const scenes::Texture& texture) {
  return (*f.greatestLevelBelowZero)[textureIndex(f, texture)];
}

// levelOfDetail(rho) + kLodSlack, the greatest end of a LOD range, where it may be above 0; 0
// where rho shows without the logarithm that it is not: below the texture's
// greatestLevelBelowZero, 2^-(kLodSlack + bias) less a relative 2^-20 (far beyond log2's error, an
// ulp or two). A range whose every end is <= 0 reads level 0 alone, whatever their values
// (lookUpTexture, nearNearestBoundary). 75% of the night overview's mipmapped fragments.
double greatestLevel(const Frame& f, const scenes::Texture& texture, double rho) {
  if (rho < levelZeroBelow(f, texture)) return 0.0;
  return levelOfDetail(texture, rho) + kLodSlack;
}

// The range of lambda GL allows: derivatives per 2x2 quad (fine: this row and column; coarse:
// the quad's other row or column), the scale factor anywhere in GL's bounds; the nominal value
// is equation 8.7 with the exact derivatives at the sample. With `quad` (mipmaps), the nominal
// and the least are levelUnlessMagnified (the least then minus the slack), the greatest is
// greatestLevel: below 0 their values matter nowhere. Without, they are the nominal value and it
// -/+ kLodSlack (the greatest sets the NEAREST test's tolerance).
void levelsOfDetail(const Frame& f, TriangleData& t, const scenes::Texture& texture, double sx,
                    double sy, bool quad, double (&lambda)[3]) {
  const scenes::Image& level0 = texture.levels[0];
  const ScreenPlane& plane = t.plane;
  const auto uv = [&](double x, double y) {
    glm::dvec3 b;
    return plane.at(x, y, b) ? uvAt(t, b) : glm::dvec2(0.0);
  };
  UvDerivatives exact;
  {
    glm::dvec3 gx, gy;
    plane.gradient(sx, sy, gx, gy);
    exact.dx = uvAt(t, gx);  // linear in b: the same weights give the derivatives
    exact.dy = uvAt(t, gy);
  }
  const double rho = scaleFactor(level0, exact);
  if (!quad) {
    lambda[0] = levelOfDetail(texture, rho);
    lambda[1] = lambda[0] - kLodSlack;
    lambda[2] = lambda[0] + kLodSlack;
    return;
  }
  lambda[0] = levelUnlessMagnified(texture, rho);

  // Quads are aligned on even window coordinates; window y grows upwards (row 0 is the top).
  const int column = static_cast<int>(std::floor(sx)), row = static_cast<int>(std::floor(sy));
  const int windowY = f.camera.height() - 1 - row;
  TriangleData::QuadBounds& bounds = t.quads[((column >> 1) & 1) + 2 * ((windowY >> 1) & 1)];
  if (bounds.column != (column & ~1) || bounds.windowRow != (windowY & ~1)) {
    // The quad's four centres (its pixels' own and their partners'), as the triangle's plane
    // extends to them (helper invocations): the same four values for each of its pixels.
    const double px = (column % 2 == 0) ? 1.0 : -1.0;   // the quad's other column
    const double py = (windowY % 2 == 0) ? -1.0 : 1.0;  // the quad's other row (image rows)
    const double cx = column + 0.5, cy = row + 0.5;
    const glm::dvec2 c = uv(cx, cy), cxo = uv(cx + px, cy), cyo = uv(cx, cy + py);
    const glm::dvec2 co = uv(cx + px, cy + py);
    const glm::dvec2 dxFine = (cxo - c) * px, dxCoarse = (co - cyo) * px;
    const glm::dvec2 dyFine = (cyo - c) * py, dyCoarse = (co - cxo) * py;
    bounds.low = std::numeric_limits<double>::infinity();
    bounds.high = -bounds.low;
    for (const glm::dvec2& dx : {dxFine, dxCoarse}) {
      for (const glm::dvec2& dy : {dyFine, dyCoarse}) {
        const ScaleFactorBounds candidate = scaleFactorBounds(level0, UvDerivatives{dx, dy});
        bounds.low = std::min(bounds.low, candidate.low);
        bounds.high = std::max(bounds.high, candidate.high);
      }
    }
    bounds.lambdaLow = levelUnlessMagnified(texture, bounds.low);
    bounds.lambdaHigh = greatestLevel(f, texture, bounds.high);
    bounds.column = column & ~1;
    bounds.windowRow = windowY & ~1;
  }
  // The levels of min(exact bound, quad's) and max(exact bound, quad's), std::min and std::max's
  // choices spelt out: the quad's level where the quad's bound is chosen (mostly: the quad's
  // differences straddle the exact derivatives), the exact bound's computed only otherwise.
  const auto [low, high] = scaleFactorBounds(level0, exact);
  lambda[1] =
      (bounds.low < low ? bounds.lambdaLow : levelUnlessMagnified(texture, low)) - kLodSlack;
  lambda[2] = high < bounds.high ? bounds.lambdaHigh : greatestLevel(f, texture, high);
}

// Whether every LOD range of the packet holding image point (sx, sy) has all three ends <= 0
// (so that its lookups read level 0 alone, whatever the ends' values): the scale factor's bound
// over the box of the packet's samples and of their quads' partner centres (half a pixel more
// around it) below greatestLevel's threshold, with a relative 10^-9 to spare. Each end that
// levelsOfDetail would compute is then <= 0: the greatest is greatestLevel of a bound below the
// threshold, the others are below it. Once per packet and triangle; 71% of the night overview's
// mipmapped fragments.
bool magnifiedAcrossPacket(const Frame& f, TriangleData& t, const scenes::Texture& texture,
                           double sx, double sy) {
  const int column = static_cast<int>(std::floor(sx)) & ~(kTileW - 1);
  const int row = static_cast<int>(std::floor(sy)) & ~(kTileH - 1);
  if (t.packetColumn == column && t.packetRow == row) return t.packetMagnified;
  t.packetColumn = column;
  t.packetRow = row;
  const glm::dvec3 attributes[2] = {{t.uv[0].x, t.uv[1].x, t.uv[2].x},
                                    {t.uv[0].y, t.uv[1].y, t.uv[2].y}};
  glm::dvec2 slopes[2];
  const ScreenBox box{column - 0.5, column + kTileW + 0.5, row - 0.5, row + kTileH + 0.5};
  if (!t.plane.slopeBounds(attributes, box, slopes)) {
    return t.packetMagnified = false;
  }
  const scenes::Image& level0 = texture.levels[0];
  const double high = level0.width * std::max(slopes[0].x, slopes[0].y) +
                      level0.height * std::max(slopes[1].x, slopes[1].y);
  return t.packetMagnified = high * (1.0 + 1e-9) < levelZeroBelow(f, texture);
}

// GL interpolates uv / w and 1 / w in float across the triangle and divides: each carries an
// error of a few ulps of its largest value over the vertices, which the division magnifies by w
// at the fragment; the texel coordinate adds a few ulps of its own. Measured on llvmpipe (the
// focused texture_lod strip, 200 m long, v up to 800): v off by 4.4e-4 at v = 159, w = 38.7 and
// by 3.8e-4 at v = 202, w = 96.5, where this bound with 4 ulps gives 1.3e-3 and 1.6e-3.
constexpr double kUvUlps = 4.0 * 0x1p-24;
// Below this, a lookup's move is bounded by the level's whole texel range alone.
constexpr double kNegligibleMove = 1e-6;

// The bound on GL's error in (s, t) at a fragment at view depth `depth`.
glm::dvec2 uvPrecision(const TriangleData& t, glm::dvec2 st, double depth) {
  return kUvUlps * (depth * (glm::abs(st) * t.maxInverseDepth + t.maxUvOverDepth) + glm::abs(st));
}

// Where NEAREST filtering is near a texel boundary at any level it may read (in texels of that
// level: 0.01 px worth of texels plus the float precision of the interpolated coordinate).
bool nearNearestBoundary(const scenes::Texture& texture, glm::dvec2 st, glm::dvec2 error,
                         const double (&lambda)[3]) {
  if (texture.sampler.filter != scenes::Filter::Nearest) return false;
  const int first = nearestLevel(texture, lambda[1]);
  const int last = std::min(static_cast<int>(texture.levels.size()) - 1,
                            nearestLevel(texture, lambda[2]) + (texture.sampler.mipmaps ? 1 : 0));
  for (int level = first; level <= last; ++level) {
    const scenes::Image& image = texture.levels[level];
    const double texelsPerPixel = std::exp2(std::max(lambda[2], 0.0) - level);
    const double precision = std::max(error.x * image.width, error.y * image.height);
    const double tolerance = kEdgeDistancePixels * texelsPerPixel + precision;
    if (nearestTexelBoundaryDistance(image, texture.sampler.wrap, st) < tolerance) return true;
  }
  return false;
}

// The greater, channel by channel, of `moved` and how far a LINEAR lookup on `level` (its
// footprint `l`) may move with GL's coordinates off by `error`: a lookup moved by d < 1 texels
// changes by at most d times the range of the 4x4 texels around its footprint (it may reach into
// the next one, so not just this one's spread); bounded first by the level's whole range, which
// is enough where that is already negligible or within `moved` (the 4x4 block costs 16 more
// reads, or a table read). `kept`, where given, keeps the table's last value. Inlined (Clang kept
// it out of line).
[[gnu::always_inline]] inline glm::dvec4 widerMove(const Frame& f, const scenes::Texture& texture,
                                                   int level, const TextureAt::Level& l,
                                                   glm::dvec2 st, glm::dvec2 error,
                                                   const glm::dvec4& moved,
                                                   NeighbourhoodAt* kept = nullptr) {
  const scenes::Image& image = texture.levels[level];
  const double texels = error.x * image.width + error.y * image.height;
  const TexelBounds& b = (*f.texelBounds)[textureIndex(f, texture)][level];
  const glm::dvec4 bound = texels * b.range;
  if (glm::all(glm::lessThanEqual(bound, moved))) return moved;
  if (texels < 1.0 && std::max({bound.r, bound.g, bound.b, bound.a}) > kNegligibleMove) {
    if (!b.neighbourhood) {
      return glm::max(moved, texels * linearNeighbourhoodSpread(image, texture.sampler.wrap, st));
    }
    return glm::max(moved, texels * (kept ? kept->at(*b.neighbourhood, l.footprint)
                                          : b.neighbourhood->atFootprint(l.footprint)));
  }
  return glm::max(moved, bound);
}

// GL implementations keep filtering weights to a few bits (8 on common GPUs and llvmpipe): with
// each weight off by up to 2^-9, a bilinear lookup moves by up to 2^-8 of its texels' spread, and
// the blend between levels by 2^-9 of theirs. The range's ends widened by that (spread: the
// greatest of the levels read) and by the coordinates' move.
void widen(const glm::dvec4& spread, const glm::dvec4& moved, TextureLookup& tex) {
  const glm::dvec4 slack = spread * (3.0 / 512.0) + moved;
  tex.color[1] -= slack;
  tex.color[2] += slack;
}

// The texture at a fragment: the nominal lookup, and the least and greatest values over the
// LOD range, the filtering slack and the precision of GL's interpolated coordinates; the NEAREST
// texel-boundary bit where `full`.
TextureLookup lookUpTexture(const Frame& f, TriangleData& t, const scenes::Texture& texture,
                            glm::dvec2 st, double depth, double sx, double sy, bool full,
                            unsigned& bits) {
  const glm::dvec2 error = full ? uvPrecision(t, st, depth) : glm::dvec2(0.0);  // full only
  TextureLookup tex;
  // Without mipmaps one filter reads level 0 at every lambda (c = 0): lambda matters only for
  // the NEAREST boundary test's tolerance.
  const bool mipmapped = texture.sampler.mipmaps && texture.levels.size() > 1;
  const bool nearest = texture.sampler.filter == scenes::Filter::Nearest;
  // Where magnifiedAcrossPacket holds, tex.lambda keeps its 0s: the lookup below is then the one
  // that the ends levelsOfDetail would compute give.
  if ((mipmapped && !(!nearest && magnifiedAcrossPacket(f, t, texture, sx, sy))) ||
      (!mipmapped && full && nearest)) {
    levelsOfDetail(f, t, texture, sx, sy, mipmapped, tex.lambda);
  }
  if (!nearest && (!mipmapped || std::max({tex.lambda[0], tex.lambda[1], tex.lambda[2]}) <= 0.0)) {
    // Level 0 alone at every lambda of the range (no mipmaps, or magnified throughout): its one
    // footprint is the nominal value and both ends, and sets the slack; what the general path
    // below computes for such a range, bit for bit.
    const TextureAt::Level l = t.footprints.level(texture.levels[0], texture.sampler.wrap, st);
    tex.color[0] = tex.color[1] = tex.color[2] = l.value;
    const glm::dvec4 none(0.0);
    widen(glm::max(none, l.spread),
          full ? widerMove(f, texture, 0, l, st, error, none, &t.neighbourhood) : none, tex);
    return tex;
  }
  const TextureAt at(texture, st);
  tex.color[0] = tex.color[1] = tex.color[2] = at.sample(tex.lambda[0]);
  const int last = at.levelCount() - 1;
  if (mipmapped) {
    // Trilinear filtering is piecewise linear in lambda, with its kinks at whole levels: the
    // extremes over [lambda min, lambda max] are at the ends or at the whole levels between.
    const auto extend = [&](double lambda) {
      const glm::dvec4 c = at.sample(lambda);
      tex.color[1] = glm::min(tex.color[1], c);
      tex.color[2] = glm::max(tex.color[2], c);
    };
    extend(tex.lambda[1]);
    extend(tex.lambda[2]);
    for (int level = std::max(0, static_cast<int>(std::ceil(tex.lambda[1])));
         level <= std::min(last, static_cast<int>(std::floor(tex.lambda[2]))); ++level) {
      extend(level);
    }
  }
  if (!nearest) {
    // The slack of every level the range reads (widen).
    const int first =
        mipmapped ? std::clamp(static_cast<int>(std::floor(tex.lambda[1])), 0, last) : 0;
    const int final =
        mipmapped ? std::clamp(static_cast<int>(std::ceil(tex.lambda[2])), 0, last) : 0;
    glm::dvec4 spread(0.0), moved(0.0);
    for (int level = first; level <= final; ++level) {
      const TextureAt::Level& l = at.level(level);
      spread = glm::max(spread, l.spread);
      if (full) moved = widerMove(f, texture, level, l, st, error, moved);
    }
    widen(spread, moved, tex);
  }
  if (full && nearest && nearNearestBoundary(texture, st, error, tex.lambda)) {
    bits |= mask::kNearestTexel;
  }
  return tex;
}

// ---- Lighting -------------------------------------------------------------------------------

// The spots that may reach a point, in scene order. A conservative cull, not a formula: a spot
// left out is at least kCullMargin in cosine outside its (outer) cone, where the shared
// functions give all its terms exactly 0, so the sums are unchanged bit for bit.
struct ReachingSpots {
  const sh::SpotLight* spots[sh::kMaxSpotLights];  // the rig's, or one of `moved`
  sh::SpotLight moved[sh::kMaxSpotLights];         // the no-attenuation hypothesis's copies
  int index[sh::kMaxSpotLights];                   // in the rig (its cone: Frame::spotCones)
  bool terminator[sh::kMaxSpotLights];             // where `full`: N.L within the tolerance of 0
  int count = 0;
};

constexpr double kCullMargin = 1e-3;
static_assert(kConeTolerance < kCullMargin,
              "the cone-edge bit is computed for reaching spots only");

bool nearBand(double x, int levels, double tolerance) {
  if (levels <= 0) return false;
  const double scaled = x * levels, k = std::round(scaled);
  return k >= 1.0 && k <= levels && std::abs(scaled - k) < tolerance * levels;
}

// x^s (the specular factor) is ill-conditioned where s is large: float rounding of x (R.O or
// B.N, a few ulps near 1) moves it by about s x^s 2^-22, which GL implementations' pow (exp2 of
// s log2 x, llvmpipe's with an absolute error in log2) magnifies alike (measured: 2e-3 at
// s = 10 000, shared_shading's parity test). Flagged where that, times the light's and the
// material's specular colours, may exceed kPowerTolerance; never below s = 419 for colours <= 1.
constexpr double kPowerTolerance = 1e-4;

// The move of x^s, per unit of the factor, times the colours: no highlight of this light on this
// material can be ill-conditioned where it is not above kPowerTolerance.
double powerBound(const sh::Material& mat, const glm::vec3& lightSpecular) {
  const glm::vec3 colour = lightSpecular * mat.specular;
  return mat.shininess * 0x1p-22 * std::max({colour.r, colour.g, colour.b});
}

// `bound`: powerBound of the light and the material, above kPowerTolerance.
bool powerIllConditioned(const Frame& f, const sh::Material& mat, double bound, const glm::vec3& N,
                         const glm::vec3& L, const glm::vec3& O) {
  return bound * sh::specularFactorUnder(f.config, N, L, O, mat.shininess) > kPowerTolerance;
}

// The spots that may reach any of `points` (view space; a packet's opaque fragments), in scene
// order: each spot left out fails spotMayReach (with the cull's cosine) at every one of them, so
// that spotsAt over the result finds the spots it finds over all, in the same order. Tested once
// for the ball around them: the centre of their bounding box, the greatest distance to it.
void spotsNear(const Frame& f, const glm::dvec3* points, int count, SpotCandidates& out) {
  out.count = 0;
  if (count == 0) return;
  if (f.spotsEverywhere) {
    out = f.allSpots;
    return;
  }
  glm::dvec3 low = points[0], high = points[0];
  bool finite = true;
  for (int i = 0; i < count; ++i) {
    low = glm::min(low, points[i]);
    high = glm::max(high, points[i]);
    finite = finite && std::isfinite(points[i].x + points[i].y + points[i].z);
  }
  if (!finite) {  // glm::min and max would pass over a NaN: every spot, as at the point itself
    out = f.allSpots;
    return;
  }
  const glm::dvec3 centre = 0.5 * (low + high);
  double radius2 = 0.0;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 d = points[i] - centre;
    radius2 = std::max(radius2, glm::dot(d, d));
  }
  const double radius = std::sqrt(radius2);
  for (int i = 0; i < f.rig.spotCount; ++i) {
    if (f.spotBalls[i].mayReach(centre, radius)) {
      const glm::dvec3& apex = f.rig.spotPositionView[i];
      out.inside[out.count] = f.spotInteriors[i].containsBall(centre, radius);
      out.lit[out.count] =
          glm::length(centre - apex) + radius < static_cast<double>(sh::kAttenuationEnd) - 0.01;
      out.index[out.count++] = i;
    }
  }
}

// The spots reaching positionView and, where `full`, their mask bits at that point (the cone
// edge; the terminator and the specular power of a spot with specular light, on the unit N, O). A
// spot that does not reach the point adds exactly 0 however close to its edge or terminator the
// point lies. One whose shared distance attenuation is 0 there (at or beyond its end) adds its
// ambient term only (N takes no part in it), so neither its terminator nor its specular power
// can matter: where float rounding of the distance decides, the attenuation is below 1e-7
// (coordinates up to 10^4).
void spotsAt(const Frame& f, const SpotCandidates& candidates, const sh::Material& mat,
             const glm::dvec3& positionView, const glm::vec3& N, const glm::vec3& O, bool full,
             ReachingSpots& out, unsigned& bits) {
  out.count = 0;
  for (int n = 0; n < candidates.count; ++n) {
    const int i = candidates.index[n];
    const glm::dvec3 toLight = f.rig.spotPositionView[i] - positionView;
    if (!candidates.inside[n] && !f.spotsEverywhere && !f.spotBalls[i].reachesAt(toLight)) {
      continue;
    }
    // The distance d = glm::length(toLight) is the square root of d2, bit for bit; d > 0 exactly
    // where d2 > 0. It and the unit L are computed only where a test needs them (their square
    // root and division were a long wait for every spot of every fragment).
    const double d2 = glm::dot(toLight, toLight);
    out.terminator[out.count] = false;
    if (full && d2 > 0.0) {
      // The shared attenuation at this distance (not under the per-vertex hypothesis: its
      // lighting comes from the vertices, which may lie nearer the spot than the fragment).
      const bool attenuated = !candidates.lit[n] &&
                              sh::distanceAttenuation(static_cast<float>(std::sqrt(d2))) == 0.0f &&
                              hypothesisOf(f) != Hypothesis::NoAttenuation &&
                              hypothesisOf(f) != Hypothesis::Gouraud;
      const bool coneEdge = !candidates.inside[n] && f.config.spotModel == sh::SPOT_OPENGL;
      const bool specular = f.spotSpecular[i] && !attenuated;
      const double bound = specular ? powerBound(mat, f.rig.spots[i].specular) : 0.0;
      const bool power = bound > kPowerTolerance;
      // Where N.toLight is clearly away from 0 (its square above tolerance^2 d2 with a relative
      // 1e-9 to spare, far more than either side's rounding), N.L fails the terminator test.
      const double towards = glm::dot(glm::dvec3(N), toLight);
      const bool nearTerminator =
          specular &&
          towards * towards <= kTerminatorTolerance * kTerminatorTolerance * d2 * (1.0 + 1e-9);
      if (coneEdge || nearTerminator || power) {
        const glm::dvec3 Ld = toLight * (1.0 / std::sqrt(d2));  // glm::normalize, bit for bit
        if (coneEdge && std::abs(glm::dot(Ld, glm::dvec3(f.spotCones[i].axis)) -
                                 f.spotCullCosine[i]) < kConeTolerance) {
          bits |= mask::kSpotCone;
        }
        if (nearTerminator && std::abs(glm::dot(glm::dvec3(N), Ld)) < kTerminatorTolerance) {
          bits |= mask::kTerminator;
          out.terminator[out.count] = true;
        }
        if (power && powerIllConditioned(f, mat, bound, N, toFloat(Ld), O)) {
          bits |= mask::kSpecularPower;
        }
      }
    }
    out.index[out.count] = i;
    out.spots[out.count] = &f.rig.spots[i];
    // no-attenuation: a spot farther than the attenuation start moved along L to distance 1:
    // the same L, cone, Lambert and specular factors, attenuation 1.
    if (hypothesisOf(f) == Hypothesis::NoAttenuation) {
      const double d = std::sqrt(d2);
      if (d > sh::kAttenuationStart) {
        sh::SpotLight& moved = out.moved[out.count];
        moved = f.rig.spots[i];
        moved.position = toFloat(positionView + toLight / d);
        out.spots[out.count] = &moved;
      }
    }
    ++out.count;
  }
}

// The sun's mask bits at a point (cel band thresholds, the terminator), on the unit N and O.
unsigned sunMask(const Frame& f, const sh::Material& mat, const glm::vec3& N, const glm::vec3& O) {
  if (!f.sunLit) return 0;
  unsigned bits = 0;
  const int levels = f.config.celLevels;
  const glm::vec3& L = f.sunToLight;
  if (levels > 0) {
    const double specTolerance = kCelTolerance * (1.0 + 0.01 * mat.shininess);
    const float lambert = sh::lambertFactor(N, L);
    bool nearEdge = false;
    if (f.config.celTerms == sh::CEL_SUN_DIFFUSE_COLOR) {
      // The bands are on the diffuse colour, channel by channel.
      const glm::vec3 colour = lambert * f.rig.sun.diffuse * mat.diffuse;
      for (int c = 0; c < 3; ++c) nearEdge = nearEdge || nearBand(colour[c], levels, kCelTolerance);
    } else {
      nearEdge = nearBand(lambert, levels, kCelTolerance);
    }
    if (nearEdge || (f.config.celTerms == sh::CEL_SUN_DIFFUSE_SPECULAR &&
                     nearBand(sh::specularFactorUnder(f.config, N, L, O, mat.shininess), levels,
                              specTolerance))) {
      bits |= mask::kCelBand;
    }
  }
  if (f.sunSpecular && std::abs(glm::dot(N, L)) < kTerminatorTolerance) bits |= mask::kTerminator;
  const double bound = f.sunSpecular ? powerBound(mat, f.rig.sun.specular) : 0.0;
  if (bound > kPowerTolerance && powerIllConditioned(f, mat, bound, N, L, O)) {
    bits |= mask::kSpecularPower;
  }
  return bits;
}

// The mask bits of the lighting alone at a fragment (on N and O as the shaders compute them),
// for the per-vertex hypothesis, whose lighting is evaluated at the vertices.
unsigned lightingBits(const Frame& f, const sh::Material& mat, const glm::dvec3& positionView,
                      const glm::dvec3& normalView) {
  const glm::vec3 N = sh::surfaceNormal(toFloat(normalView));
  const glm::vec3 O = sh::observerDirection(toFloat(positionView));
  unsigned bits = sunMask(f, mat, N, O);
  ReachingSpots unused;
  spotsAt(f, f.allSpots, mat, positionView, N, O, true, unused, bits);
  return bits;
}

// The banded lighting's range over the sides of the terminators the point lies on (where
// `active`): the least and greatest of each term, channel by channel.
struct TermsRange {
  bool active = false;
  sh::LightTerms low, high;
};

// A light at the terminator (N.L within kTerminatorTolerance of 0) lights the point with its
// specular term on one side and without it on the other: rounding in any implementation may put
// the point on either. Its terms with N tilted a little towards and away from L (twice the
// tolerance, so that N.L takes each sign; N's length kept, as the normal hypotheses shade with
// it) bound what it may add: `range` grows, channel by channel, by the least and the greatest
// difference of the two to the nominal terms (0 included).
template <class Terms>  // sh::LightTerms (const glm::vec3& N)
void widenAtTerminator(const glm::vec3& N, const glm::vec3& L, const sh::LightTerms& nominal,
                       const Terms& terms, TermsRange& range) {
  constexpr float kTilt = static_cast<float>(2.0 * kTerminatorTolerance);
  const float length = glm::length(N);
  const auto tilted = [&](float sign) {
    return terms(sh::safeNormalize(N + sign * kTilt * L, N) * length);
  };
  const sh::LightTerms towards = tilted(1.0f), away = tilted(-1.0f);
  const auto widen = [](glm::vec3 nominalTerm, glm::vec3 a, glm::vec3 b, glm::vec3& low,
                        glm::vec3& high) {
    low += glm::min(glm::min(a - nominalTerm, b - nominalTerm), glm::vec3(0.0f));
    high += glm::max(glm::max(a - nominalTerm, b - nominalTerm), glm::vec3(0.0f));
  };
  widen(nominal.ambient, towards.ambient, away.ambient, range.low.ambient, range.high.ambient);
  widen(nominal.diffuse, towards.diffuse, away.diffuse, range.low.diffuse, range.high.diffuse);
  widen(nominal.specular, towards.specular, away.specular, range.low.specular, range.high.specular);
  range.active = true;
}

// The lighting at one point, banded (the frame's cel levels) and unbanded (for the lighting
// layer), as accumulateLighting sums it: the global ambient, the sun, then each spot in scene
// order, every term from the shared functions. The per-light terms are evaluated once: the cel
// bands change only the sun's. A sun that is off (all colours zero) adds exactly 0 and is
// skipped. Where `full`, the mask bits of the lighting (on N and O as the shaders compute them,
// whatever the hypothesis) and, where a light is at the terminator, the banded terms' range.
// Flattened (everything it calls inlined into it, as into shade below): measured, 3% fewer
// instructions a frame each; the same flag on the edge pass's functions or on renderPacket
// gave more (docs/PERFORMANCE.md, session 8).
[[gnu::flatten]] void lightPoint(const Frame& f, const SpotCandidates& candidates,
                                 const sh::Material& mat, const glm::dvec3& positionView,
                                 const glm::dvec3& positionWorld, const glm::dvec3& normalView,
                                 bool full, sh::LightTerms& banded, sh::LightTerms& unbanded,
                                 unsigned& bits, TermsRange& range) {
  const glm::vec3 p = toFloat(positionView), n = toFloat(normalView);
  const glm::vec3 shaderN = sh::surfaceNormal(n), shaderO = sh::observerDirection(p);
  glm::vec3 N = shaderN, O = shaderO;
  if (hypothesisOf(f) == Hypothesis::ObserverWorldPosition) {
    O = sh::observerDirection(toFloat(positionWorld));
  } else if (hypothesisOf(f) == Hypothesis::NormalizedPerVertex) {
    N = n;  // interpolated unit normals, not renormalized
  }
  ReachingSpots spots;
  spotsAt(f, candidates, mat, positionView, shaderN, shaderO, full, spots, bits);
  const unsigned sunBits = full ? sunMask(f, mat, shaderN, shaderO) : 0u;
  bits |= sunBits;

  sh::LightTerms spotTerms[sh::kMaxSpotLights];
  for (int i = 0; i < spots.count; ++i) {
    spotTerms[i] = sh::spotLightContributionInCone(mat, p, N, O, *spots.spots[i],
                                                   f.spotCones[spots.index[i]], f.config);
  }
  const auto sum = [&](const sh::ShadingConfig& cfg) {
    sh::LightTerms s = sh::noLight();
    s.ambient = f.rig.globalAmbient * mat.ambient;
    if (f.sunOn)
      s = sh::addLightTerms(s, sh::directionalLightContribution(mat, N, O, f.rig.sun, cfg));
    for (int i = 0; i < spots.count; ++i) s = sh::addLightTerms(s, spotTerms[i]);
    return s;
  };
  banded = sum(f.config);
  unbanded = f.bandsMatter ? sum(f.unbanded) : banded;
  if (!full) return;
  range.low = range.high = sh::noLight();
  for (int i = 0; i < spots.count; ++i) {
    if (!spots.terminator[i]) continue;
    const sh::SpotLight& spot = *spots.spots[i];
    const sh::SpotCone& cone = f.spotCones[spots.index[i]];
    const glm::vec3 L = sh::safeNormalize(spot.position - p, glm::vec3(0.0f));
    widenAtTerminator(
        N, L, spotTerms[i],
        [&](const glm::vec3& tilted) {
          return sh::spotLightContributionInCone(mat, p, tilted, O, spot, cone, f.config);
        },
        range);
  }
  if (sunBits & mask::kTerminator) {
    const auto sun = [&](const glm::vec3& tilted) {
      return sh::directionalLightContribution(mat, tilted, O, f.rig.sun, f.config);
    };
    widenAtTerminator(N, f.sunToLight, sun(N), sun, range);
  }
  if (range.active) {
    range.low = sh::addLightTerms(range.low, banded);
    range.high = sh::addLightTerms(range.high, banded);
  }
}

// ---- Fragments ------------------------------------------------------------------------------

struct Shaded {
  glm::dvec4 color[3];  // nominal, least and greatest over the LOD range (per channel)
  ReadingValues* readings = nullptr;  // where the readings layers are written: this one's
  glm::dvec3 lighting{0.0};
  glm::dvec3 positionView{0.0};
  glm::dvec3 normalView{0.0};
  glm::dvec2 uv{0.0};
  unsigned mask = 0;
};

glm::vec4 toFloat(const glm::dvec4& v) {
  return {static_cast<float>(v.r), static_cast<float>(v.g), static_cast<float>(v.b),
          static_cast<float>(v.a)};
}

glm::dvec4 compose(const Frame& f, const sh::Material& mat, const sh::LightTerms& terms,
                   const glm::dvec4& tex) {
  return glm::dvec4(sh::composeColorUnder(mat, terms, toFloat(tex), f.config));
}

sh::LightTerms mixTerms(const sh::LightTerms (&t)[3], const glm::dvec3& b) {
  sh::LightTerms out;
  const auto mix = [&](auto member) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 3; ++k) sum += b[k] * glm::dvec3(t[k].*member);
    return toFloat(sum);
  };
  out.ambient = mix(&sh::LightTerms::ambient);
  out.diffuse = mix(&sh::LightTerms::diffuse);
  out.specular = mix(&sh::LightTerms::specular);
  return out;
}

// The readings layers of a fragment lit with litNormal and the frame's terms.
void readingsOf(const Frame& f, const SurfaceLook& look, const TriangleData& t,
                const SpotCandidates& spots, const glm::dvec3& positionView,
                const glm::dvec3& litNormal, const TextureLookup& tex, const sh::LightTerms& terms,
                Shaded& out) {
  const glm::vec3 p = toFloat(positionView), n = toFloat(litNormal);
  ReachingSpots reaching;
  unsigned ignored = 0;
  spotsAt(f, spots, look.material, positionView, sh::surfaceNormal(n), sh::observerDirection(p),
          false, reaching, ignored);
  ShadedFragment fragment;
  fragment.material = &look.material;
  fragment.position = p;
  fragment.normal = n;
  fragment.frontFacing = t.frontFacing;
  fragment.texel = toFloat(tex.color[0]);
  fragment.reaching = reaching.index;
  fragment.reachingCount = reaching.count;
  fragment.terms = terms;
  fragment.color = compose(f, look.material, terms, tex.color[0]);
  fragmentReadings(f.readingLights, f.config, fragment, *out.readings);
}

// The fragment of t.tri with barycentrics b at `point` (surfacePoint); `spots`: those that may
// reach that point.
[[gnu::flatten]] void shade(const Frame& f, const SurfaceLook& look, TriangleData& t,
                            const glm::dvec3& b, const SurfacePoint& point, double sx, double sy,
                            bool full, const SpotCandidates& spots, Shaded& out) {
  const Hypothesis h = hypothesisOf(f);
  const glm::dvec3& positionWorld = point.world;
  const glm::dvec3& positionView = point.view;
  glm::dvec3 normalView(0.0);
  for (int k = 0; k < 3; ++k) normalView += b[k] * t.normalViewVertex[k];
  out.positionView = positionView;
  out.normalView = normalView;
  out.uv = uvAt(t, b);

  const scenes::Texture* texture = h == Hypothesis::NoTexture ? nullptr : look.texture;
  const TextureLookup tex =
      texture ? lookUpTexture(f, t, *texture, out.uv, -positionView.z, sx, sy, full, out.mask)
              : TextureLookup{};

  sh::LightTerms terms, unbanded;
  TermsRange range;
  if (h == Hypothesis::Gouraud) {
    sh::LightTerms vertexTerms[3], vertexUnbanded[3];
    unsigned ignored = 0;
    TermsRange unused;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 pv = viewPoint(f, t.tri.position(k));
      lightPoint(f, f.allSpots, look.material, pv, t.tri.position(k), t.normalViewVertex[k], false,
                 vertexTerms[k], vertexUnbanded[k], ignored, unused);
    }
    terms = mixTerms(vertexTerms, b);
    unbanded = mixTerms(vertexUnbanded, b);
    if (full) out.mask |= lightingBits(f, look.material, positionView, normalView);
  } else {
    // Two-sided lighting (a reading): a back face lit with its normal reversed.
    const glm::dvec3 litNormal =
        f.config.twoSided != 0 && !t.frontFacing ? -normalView : normalView;
    lightPoint(f, spots, look.material, positionView, positionWorld, litNormal, full, terms,
               unbanded, out.mask, range);
    if (out.readings) readingsOf(f, look, t, spots, positionView, litNormal, tex, terms, out);
  }
  // The same inputs give the same colour: composed once where the LOD range's ends are the
  // nominal texel (bit for bit; untextured fragments, levels that agree).
  out.color[0] = compose(f, look.material, terms, tex.color[0]);
  for (int i = 1; i < 3; ++i) {
    out.color[i] = std::memcmp(&tex.color[i], &tex.color[0], sizeof(glm::dvec4)) == 0
                       ? out.color[0]
                       : compose(f, look.material, terms, tex.color[i]);
  }
  if (range.active) {
    // Either side of a terminator, anywhere in the LOD range: composeColor is linear in the
    // terms and in the texture, so the extremes are among the four corners (exactly so for a
    // texture range >= 0; its least value can be below 0 by the filtering slack, 3/512 of a
    // footprint's spread, where a corner mixing the terms' ends would reach that much further).
    for (const sh::LightTerms* lighting : {&range.low, &range.high}) {
      for (const glm::dvec4* texel : {&tex.color[1], &tex.color[2]}) {
        const glm::dvec4 c = compose(f, look.material, *lighting, *texel);
        out.color[1] = glm::min(out.color[1], c);
        out.color[2] = glm::max(out.color[2], c);
      }
    }
  }
  // Without bands that matter the unbanded terms are the banded ones (lightPoint copies them,
  // per fragment or per vertex), and so is their colour.
  out.lighting =
      glm::dvec3(f.bandsMatter ? compose(f, look.material, unbanded, tex.color[0]) : out.color[0]);
}

glm::dvec4 blend(const glm::dvec4& src, const glm::dvec4& dst) {
  // SRC_ALPHA, ONE_MINUS_SRC_ALPHA on every channel, alpha included; GL's blend inputs are the
  // float fragment colour (an RGBA32F target: no clamping).
  const double a = src.a;
  return a * src + (1.0 - a) * dst;
}

// ---- One packet of samples ------------------------------------------------------------------

// For the edge pass: the nearest opaque, the drawn shell and the nearest drawn glass triangle.
struct EdgeIds {
  std::int32_t opaqueSurface = -1, opaqueTriangle = -1;
  std::int32_t shellSurface = -1, shellTriangle = -1;
  std::int32_t glassSurface = -1, glassTriangle = -1;
};
// One per pixel (22 MB at 1280x720): in huge pages where the kernel gives them.
using EdgeIdPlane = std::vector<EdgeIds, images::PlaneAllocator<EdgeIds>>;

// The opaque fragment is shaded into the pixel's own Shaded part (a copy of it from a Shaded of
// its own was a measurable store-to-load stall).
struct PixelResult : Shaded {
  glm::dvec4 glassSorted{0.0};
  int object = -1;
  bool zeroNormal = false;  // written as 0 (outline shells), not normalized
  EdgeIds ids;
};

// What every pixel starts from; the surface values (position, normal, lighting, uv) are set
// wherever something is drawn and read nowhere else, so they are not cleared (a packet's 16
// results are 4 KB: clearing them all was a measurable part of the frame).
void reset(PixelResult& r) {
  r.color[0] = r.color[1] = r.color[2] = r.glassSorted = glm::dvec4(0.0);
  r.object = -1;
  r.zeroNormal = false;
  r.mask = 0;
  r.ids = EdgeIds{};
}

struct GlassFragment {
  TriangleRef tri;
  glm::dvec3 b{0.0};
  double t = 0.0;
  int rank = 0;
  Shaded shaded;
};

glm::dvec4 skyColor(const Frame& f, const glm::dvec3& direction, unsigned& bits, bool full) {
  if (f.scene.skybox == scenes::kNoIndex) return kClearColor;
  const scenes::Cubemap& cube = f.scene.cubemaps[f.scene.skybox];
  const CubeFaceCoordinates c = cubeFaceCoordinates(direction);
  if (full) {
    const double texel = 1.0 / cube.faces[c.face].width;
    if (std::min({c.st.x, c.st.y, 1.0 - c.st.x, 1.0 - c.st.y}) < texel) bits |= mask::kCubeSeam;
  }
  return sampleCubemap(cube, c);
}

glm::dvec3 rgbOf(const glm::dvec4& c) {
  return {c.r, c.g, c.b};
}

// `glassReadings`: room for the fragments' readings layers (kMaxCollectedHits), or none.
void shadeGlass(const Frame& f, TriangleCache& cache, const RaySegment& ray, const HitList& hits,
                double depth, double sx, double sy, bool full, ReadingValues* glassReadings,
                PixelResult& r) {
  std::array<GlassFragment, kMaxCollectedHits> fragments;
  int count = 0;
  for (int k = 0; k < hits.count; ++k) {
    GlassFragment& g = fragments[count];
    g.tri = triangleOf(f, f.glass, hits.hits[k].surface, hits.hits[k].triangle);
    const PlaneHit hit = intersectPlane(ray.origin, ray.direction, g.tri.position(0),
                                        g.tri.position(1), g.tri.position(2));
    if (!hit.ok) continue;
    g.b = hit.b;
    g.t = hit.t;
    if (!(g.t < depth) || g.t < ray.tnear) continue;
    // A ray along an edge shared by two triangles of one object meets it twice at one point;
    // the rasterizer makes one fragment there (and the pixel is on an edge).
    const bool duplicate =
        std::any_of(fragments.begin(), fragments.begin() + count, [&](const GlassFragment& other) {
          return other.tri.surface == g.tri.surface && std::abs(other.t - g.t) <= 1e-9 * g.t;
        });
    if (duplicate) {
      r.mask |= mask::kEdge;
      continue;
    }
    g.rank = f.glassLooks[g.tri.surfaceIndex].drawRank;
    g.shaded.readings = glassReadings ? &glassReadings[count] : nullptr;
    if (glassReadings) glassReadings[count].active = false;
    const SurfaceLook& look = f.glassLooks[g.tri.surfaceIndex];
    shade(f, look, cache.get(f, f.glass, g.tri.surfaceIndex, g.tri.triangle, look), g.b,
          surfacePoint(f, g.tri, g.b), sx, sy, full, f.allSpots, g.shaded);
    if (full && std::abs(g.t - depth) < kDepthSteps * depthStep(f.camera, g.t) * 2.0) {
      r.mask |= mask::kDepth;
    }
    ++count;
  }
  if (count == 0) return;
  r.mask |= mask::kGlass;
  for (int k = 0; k < count; ++k) r.mask |= fragments[k].shaded.mask;

  // Per pixel, back to front by depth: what sorting cannot get wrong.
  std::array<int, kMaxCollectedHits> order;
  for (int k = 0; k < count; ++k) order[k] = k;
  std::sort(order.begin(), order.begin() + count,
            [&](int a, int b) { return fragments[a].t > fragments[b].t; });
  r.glassSorted = r.color[0];
  for (int k = 0; k < count; ++k)
    r.glassSorted = blend(fragments[order[k]].shaded.color[0], r.glassSorted);

  // As drawn: objects in rank order, each object's triangles in index order, depth test LESS.
  std::sort(order.begin(), order.begin() + count, [&](int a, int b) {
    const GlassFragment &x = fragments[a], &y = fragments[b];
    return x.rank < y.rank || (x.rank == y.rank && x.tri.triangle < y.tri.triangle);
  });
  double current = depth;
  double nearestDrawn = std::numeric_limits<double>::infinity();
  // The readings layers, and what an 8-bit framebuffer holds: each fragment clamped on its way in,
  // the blend of clamped values.
  const glm::dvec3 kBlack(0.0), kWhite(1.0);
  glm::dvec3 clampedBlend = glm::clamp(rgbOf(r.color[0]), kBlack, kWhite);
  bool blended = false;
  for (int k = 0; k < count; ++k) {
    const GlassFragment& g = fragments[order[k]];
    if (!(g.t < current)) continue;
    if (r.readings) {
      const glm::dvec4& src = g.shaded.color[0];
      blendReadings(*g.shaded.readings, rgbOf(src), src.a, rgbOf(r.color[0]), *r.readings);
      clampedBlend = src.a * glm::clamp(rgbOf(src), kBlack, kWhite) + (1.0 - src.a) * clampedBlend;
      blended = true;
    }
    for (int i = 0; i < 3; ++i) r.color[i] = blend(g.shaded.color[i], r.color[i]);
    if (f.settings.glassDepthWrites) current = g.t;
    // Blending is on for the colour target only: the auxiliary targets take the fragment as is.
    r.positionView = g.shaded.positionView;
    r.normalView = g.shaded.normalView;
    r.lighting = g.shaded.lighting;
    r.uv = g.shaded.uv;
    r.object = g.tri.surface->object;
    r.zeroNormal = false;
    if (g.t < nearestDrawn) {
      nearestDrawn = g.t;
      r.ids.glassSurface = g.tri.surfaceIndex;
      r.ids.glassTriangle = g.tri.triangle;
    }
  }
  if (blended) {
    ReadingValues& v = *r.readings;
    v.local[static_cast<int>(LocalReading::ClampedBlend)] = clampedBlend - rgbOf(r.color[0]);
    v.low = glm::min(v.low, clampedBlend);
    v.high = glm::max(v.high, clampedBlend);
  }
}

// Whether the shells may be drawn in front of the opaque hit `opaque` (surface -1: none): the
// stencil is 1 where an outlined object's fragment was drawn, and the shells only draw elsewhere.
bool stencilLetsShells(const Frame& f, const SurfaceHit& opaque) {
  return opaque.surface < 0 || !f.opaque.surfaces()[opaque.surface].outlined;
}

// A box around some packets' windows on one triangle that no other triangle meets
// (othersNear): a box inside it meets none either.
struct ClearBox {
  int surface = -1, triangle = -1;
  glm::dvec3 low{0.0}, high{0.0};
};

// The windows' box is first looked up in the worker's last clear box; where it is not inside,
// othersNear is asked about the box widened by twice its size on every side (kClearBoxReach),
// which covers the next packets' boxes on the same triangle, and about the box itself only
// where that wider one is not clear.
constexpr double kClearBoxReach = 2.0;

// Whether a packet's depth-fight windows can be seen to meet nothing but their own triangle
// without tracing them: all on one triangle (95% of the street's packets), and no other
// triangle meets the box around the windows, widened by 1e-5 of the rays' extent
// (far above Embree's float rounding of the rays, 6e-8 of it). traceAny could then report only
// hits on that triangle, which it excludes: its answer is false for every lane.
bool fightWindowsClear(const Frame& f, const SegmentPacket& fightRays, ClearBox& known) {
  int surface = -1, triangle = -1;
  glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-low);
  double scale = 0.0;
  for (const RaySegment& r : fightRays) {
    if (!r.active) continue;
    if (surface < 0) {
      surface = r.excludeSurface;
      triangle = r.excludeTriangle;
    } else if (r.excludeSurface != surface || r.excludeTriangle != triangle) {
      return false;
    }
    for (const double t : {r.tnear, r.tfar}) {
      const glm::dvec3 p = r.origin + t * r.direction;
      if (!std::isfinite(p.x + p.y + p.z)) return false;
      low = glm::min(low, p);
      high = glm::max(high, p);
    }
    scale = std::max(scale,
                     largestMagnitude(r.origin) + std::abs(r.tfar) * largestMagnitude(r.direction));
  }
  if (surface < 0) return true;  // no window
  const glm::dvec3 margin(1e-5 * scale);
  const glm::dvec3 boxLow = low - margin, boxHigh = high + margin;
  if (known.surface == surface && known.triangle == triangle &&
      glm::all(glm::greaterThanEqual(boxLow, known.low)) &&
      glm::all(glm::lessThanEqual(boxHigh, known.high))) {
    return true;
  }
  const glm::dvec3 reach = kClearBoxReach * (boxHigh - boxLow);
  if (!othersNear(f.opaque, boxLow - reach, boxHigh + reach, surface, triangle)) {
    known = {surface, triangle, boxLow - reach, boxHigh + reach};
    return true;
  }
  return !othersNear(f.opaque, boxLow, boxHigh, surface, triangle);
}

// A worker's state, kept from packet to packet: the triangles it shaded last, and room for the
// glass hits (12 KB), the primary and the depth-fight segments (1.4 KB each) of a packet, not to
// be initialized again for every packet (each is filled before it is read).
struct Worker {
  TriangleCache cache;
  ClearBox clearBox;  // fightWindowsClear's last
  // The readings layers of a packet's pixels and of one pixel's glass fragments (empty where the
  // frame writes none).
  std::vector<ReadingValues> readings, glassReadings;
  std::array<HitList, kPacketSize> glassHits;
  SegmentPacket rays;
  SegmentPacket fightRays;
};

void renderPacket(const Frame& f, Worker& worker, int x0, int y0, glm::dvec2 offset, bool full,
                  std::array<PixelResult, kPacketSize>& out) {
  TriangleCache& cache = worker.cache;
  const CameraModel& camera = f.camera;
  SegmentPacket& rays = worker.rays;
  std::array<double, kPacketSize> sampleX{}, sampleY{};
  for (int i = 0; i < kPacketSize; ++i) {
    const int x = x0 + i % kTileW, y = y0 + i / kTileW;
    sampleX[i] = x + offset.x;
    sampleY[i] = y + offset.y;
    rays[i] = segmentOf(f.camera.rayThrough(sampleX[i], sampleY[i]));
    rays[i].active = x < camera.width() && y < camera.height();
  }
  for (PixelResult& r : out) reset(r);
  if (full && !worker.readings.empty()) {
    for (int i = 0; i < kPacketSize; ++i) {
      out[i].readings = &worker.readings[i];
      out[i].readings->active = false;
    }
  }

  std::array<SurfaceHit, kPacketSize> opaqueHits, shellHits;
  std::array<bool, kPacketSize> fights{};
  traceNearest(f.opaque, rays, opaqueHits);

  // Exact distances and barycentrics in double; the depth-fight windows. (The packets below are
  // 1.4 KB each: copied only where traced.)
  std::array<PlaneHit, kPacketSize> exact;
  std::array<TriangleRef, kPacketSize> opaqueTri;
  SegmentPacket& fightRays = worker.fightRays;
  if (full) fightRays = rays;
  for (int i = 0; i < kPacketSize; ++i) {
    if (full) fightRays[i].active = false;
    if (!rays[i].active || opaqueHits[i].surface < 0) continue;
    opaqueTri[i] = triangleOf(f, f.opaque, opaqueHits[i].surface, opaqueHits[i].triangle);
    exact[i] = intersectPlane(rays[i].origin, rays[i].direction, opaqueTri[i].position(0),
                              opaqueTri[i].position(1), opaqueTri[i].position(2));
    if (!exact[i].ok) {
      const double u = opaqueHits[i].u, v = opaqueHits[i].v;
      exact[i] = {true, opaqueHits[i].t, {1.0 - u - v, u, v}};
    }
    if (!full) continue;
    // kDepthSteps depth steps at the hit's view depth t / k as a distance along the ray (k =
    // tnear / near, the ray's length per unit of view depth): depthStep is quadratic in the
    // depth, so that is fightWindowScale t^2 / tnear, one division.
    const double window = f.fightWindowScale * exact[i].t * exact[i].t / rays[i].tnear;
    fightRays[i].active = true;
    fightRays[i].tnear = std::max(rays[i].tnear, exact[i].t - window);
    fightRays[i].tfar = exact[i].t + window;
    // The hit triangle itself is left out, not its surface: a thin object's far side within
    // the window fights with its near side (no face culling), as in the street's lamp posts
    // seen with a near plane of 1e-3 m.
    fightRays[i].excludeSurface = opaqueHits[i].surface;
    fightRays[i].excludeTriangle = opaqueHits[i].triangle;
    fightRays[i].excludeAt = opaqueHits[i].t;
  }
  // The shells where the stencil lets them, in front of the opaque surface; none where no shell
  // projects. An inactive ray has no hit.
  if (f.shells.surfaces().empty() || !f.shellTiles->covers(x0 / kTileW, y0 / kTileH)) {
    for (SurfaceHit& hit : shellHits) hit = SurfaceHit{};
  } else {
    SegmentPacket shellRays = rays;
    for (int i = 0; i < kPacketSize; ++i) {
      if (!rays[i].active || opaqueHits[i].surface < 0) continue;
      shellRays[i].active = stencilLetsShells(f, opaqueHits[i]);
      shellRays[i].tfar = opaqueHits[i].t;
    }
    traceNearest(f.shells, shellRays, shellHits);
  }
  if (full && !fightWindowsClear(f, fightRays, worker.clearBox)) {
    traceAny(f.opaque, fightRays, fights);
  }

  // The opaque fragments' points, and the spots that may reach them, tested once for all
  // (spotsNear).
  std::array<SurfacePoint, kPacketSize> opaquePoint;
  SpotCandidates spots;
  {
    glm::dvec3 views[kPacketSize];
    int count = 0;
    for (int i = 0; i < kPacketSize; ++i) {
      if (!rays[i].active || opaqueHits[i].surface < 0) continue;
      opaquePoint[i] = surfacePoint(f, opaqueTri[i], exact[i].b);
      views[count++] = opaquePoint[i].view;
    }
    spotsNear(f, views, count, spots);
  }

  std::array<double, kPacketSize> depth{};
  // The last opaque triangle's entry: neighbouring fragments mostly share it (and nothing else
  // asks the cache for an entry in this loop, so it stays in place).
  TriangleData* last = nullptr;
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active) continue;
    PixelResult& r = out[i];
    const double sx = sampleX[i], sy = sampleY[i];
    depth[i] = std::numeric_limits<double>::infinity();
    bool drawn = false;
    if (opaqueHits[i].surface >= 0) {
      const SurfaceLook& look = f.opaqueLooks[opaqueHits[i].surface];
      if (!last || last->surface != opaqueHits[i].surface ||
          last->triangle != opaqueHits[i].triangle) {
        last = &cache.get(f, f.opaque, opaqueHits[i].surface, opaqueHits[i].triangle, look);
      }
      // r.mask is 0 (reset).
      shade(f, look, *last, exact[i].b, opaquePoint[i], sx, sy, full, spots, r);
      r.object = opaqueTri[i].surface->object;
      r.ids.opaqueSurface = opaqueHits[i].surface;
      r.ids.opaqueTriangle = opaqueHits[i].triangle;
      depth[i] = exact[i].t;
      drawn = true;
      if (full && fights[i]) r.mask |= mask::kDepth;
    }
    if (shellHits[i].surface >= 0) {
      const TriangleRef shell =
          triangleOf(f, f.shells, shellHits[i].surface, shellHits[i].triangle);
      const PlaneHit hit = intersectPlane(rays[i].origin, rays[i].direction, shell.position(0),
                                          shell.position(1), shell.position(2));
      const double t = hit.ok ? hit.t : shellHits[i].t;
      if (t < depth[i]) {
        if (full && std::abs(t - depth[i]) < 2.0 * kDepthSteps * depthStep(camera, t)) {
          r.mask |= mask::kDepth;
        }
        for (glm::dvec4& c : r.color) c = kOutlineColor;
        if (r.readings) r.readings->active = false;
        // The edge shader writes the outlined object's id and zero surface values.
        r.object = shell.surface->object;
        r.positionView = r.normalView = r.lighting = glm::dvec3(0.0);
        r.uv = glm::dvec2(0.0);
        r.zeroNormal = true;
        depth[i] = t;
        drawn = true;
        r.ids.shellSurface = shellHits[i].surface;
        r.ids.shellTriangle = shellHits[i].triangle;
      }
    }
    if (!drawn) {
      const glm::dvec4 sky = skyColor(f, rays[i].direction, r.mask, full);
      for (glm::dvec4& c : r.color) c = sky;
    }
    r.glassSorted = r.color[0];
  }

  if (f.glass.surfaces().empty() || !f.glassTiles->covers(x0 / kTileW, y0 / kTileH)) return;
  SegmentPacket glassRays = rays;
  for (int i = 0; i < kPacketSize; ++i) glassRays[i].tfar = std::min(rays[i].tfar, depth[i]);
  std::array<HitList, kPacketSize>& glassHits = worker.glassHits;
  traceAll(f.glass, glassRays, glassHits);
  for (int i = 0; i < kPacketSize; ++i) {
    if (!rays[i].active || glassHits[i].count == 0) continue;
    if (glassHits[i].overflow) {
      throw UnsupportedScene("more than " + std::to_string(kMaxCollectedHits) +
                             " glass surfaces along one ray: not modelled");
    }
    shadeGlass(f, cache, rays[i], glassHits[i], depth[i], sampleX[i], sampleY[i], full,
               out[i].readings ? worker.glassReadings.data() : nullptr, out[i]);
  }
}

// ---- Setting up -----------------------------------------------------------------------------

// The material and texture each object is drawn with: its own, or under stale-material /
// stale-texture the previous mesh object's in scene order (the first keeps its own).
struct ObjectLook {
  int material = scenes::kNoIndex;
  int texture = scenes::kNoIndex;
};

std::vector<ObjectLook> objectLooks(const scenes::Scene& scene, Hypothesis h) {
  std::vector<ObjectLook> looks(scene.objects.size());
  int previous = scenes::kNoIndex;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const scenes::Object& o = scene.objects[i];
    looks[i] = {o.material, o.texture};
    if (o.mesh == scenes::kNoIndex || !o.visible) continue;
    if (previous != scenes::kNoIndex) {
      if (h == Hypothesis::StaleMaterial) looks[i].material = scene.objects[previous].material;
      if (h == Hypothesis::StaleTexture) looks[i].texture = scene.objects[previous].texture;
    }
    previous = i;
  }
  return looks;
}

std::vector<SurfaceLook> surfaceLooks(const Frame& f, const RayScene& set,
                                      const std::vector<ObjectLook>& objects) {
  std::vector<SurfaceLook> looks;
  const glm::dmat3 viewLinear(f.view);
  for (const Surface& s : set.surfaces()) {
    SurfaceLook look;
    const ObjectLook& o = objects[s.object];
    look.material = scenes::toShadingMaterial(f.scene.materials[o.material]);
    look.texture = o.texture == scenes::kNoIndex ? nullptr : &f.scene.textures[o.texture];
    // The inverse transpose of mat3(modelView); view's linear part is a rotation, so that is
    // mat3(view) * inverse transpose of mat3(model).
    look.normalView = hypothesisOf(f) == Hypothesis::NoNormalMatrix
                          ? viewLinear * glm::dmat3(s.worldFromObject)
                          : viewLinear * s.normalFromObject;
    looks.push_back(look);
  }
  return looks;
}

// Back to front by the view-space distance of each glass object's centre (its mesh's
// bounding-box centre through its model matrix); ties keep scene order.
void rankGlass(const Frame& f, std::vector<SurfaceLook>& looks) {
  const auto& surfaces = f.glass.surfaces();
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < static_cast<int>(surfaces.size()); ++i) {
    const scenes::Mesh& mesh = f.scene.meshes[surfaces[i].mesh];
    glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-low);
    for (const scenes::Vertex& v : mesh.vertices) {
      low = glm::min(low, glm::dvec3(v.position));
      high = glm::max(high, glm::dvec3(v.position));
    }
    const glm::dvec4 centre = surfaces[i].worldFromObject * glm::dvec4(0.5 * (low + high), 1.0);
    const double distance = glm::length(glm::dvec3(f.view * centre));
    order.emplace_back(-distance, surfaces[i].object);
  }
  std::vector<int> index(surfaces.size());
  for (int i = 0; i < static_cast<int>(index.size()); ++i) index[i] = i;
  std::stable_sort(index.begin(), index.end(), [&](int a, int b) { return order[a] < order[b]; });
  for (int rank = 0; rank < static_cast<int>(index.size()); ++rank)
    looks[index[rank]].drawRank = rank;
}

void validate(const scenes::Scene& scene, int camera, const ReferenceSettings& settings) {
  if (camera < 0 || camera >= static_cast<int>(std::max<std::size_t>(scene.cameras.size(), 1))) {
    throw std::invalid_argument("camera index " + std::to_string(camera) + " is not one of the " +
                                std::to_string(scene.cameras.size()) + " cameras of the scene");
  }
  const auto inRange = [](int value, int last) { return value >= 0 && value <= last; };
  if (!inRange(settings.specularGate, 2) || !inRange(settings.celTerms, 2) ||
      !inRange(settings.clampTerms, 2) ||
      !inRange(settings.spotAmbient, kSpotAmbientReadings - 1) ||
      !inRange(settings.textureTint, kTextureTintReadings - 1)) {
    throw std::invalid_argument("a reading out of range (specular gate " +
                                std::to_string(settings.specularGate) + ", clamped terms " +
                                std::to_string(settings.clampTerms) + ", cel terms " +
                                std::to_string(settings.celTerms) + ", spot ambient " +
                                std::to_string(settings.spotAmbient) + ", texture tint " +
                                std::to_string(settings.textureTint) + ")");
  }
  if (settings.readingLayers && settings.hypothesis.kind != Hypothesis::None) {
    throw std::invalid_argument(
        "the readings layers are of the correct frame: not with --hypothesis " +
        hypothesisName(settings.hypothesis));
  }
  if (settings.samplesPerAxis < 1 || settings.samplesPerAxis > kMaxSamplesPerAxis) {
    throw std::invalid_argument("--spp " + std::to_string(settings.samplesPerAxis) +
                                ": samples per axis must be in 1.." +
                                std::to_string(kMaxSamplesPerAxis));
  }
  for (const scenes::Object& o : scene.objects) {
    if (o.visible && o.mesh != scenes::kNoIndex && o.glass && o.outlined) {
      throw UnsupportedScene("object '" + o.name +
                             "' is both glass and outlined: blending under the stencil outline "
                             "is not a state the reference models");
    }
  }
  for (const scenes::Texture& t : scene.textures) {
    if (t.levels.empty() || t.levels[0].width < 1 || t.levels[0].height < 1) {
      throw UnsupportedScene("texture '" + t.name + "' has no image");
    }
  }
}

// ---- The edge pass --------------------------------------------------------------------------

struct IdPlane {
  const EdgeIdPlane* pixels;
  std::int32_t EdgeIds::*surface;
  std::int32_t EdgeIds::*triangle;
  const RayScene* set;
};

// The triangles an edge pass task looked at last and their screen planes: neighbouring edge
// pixels look at the same few (a triangle's plane was built for each of its up to 8 neighbours).
class EdgePlaneCache {
 public:
  struct Entry {
    const RayScene* set = nullptr;
    int surface = -1, triangle = -1;
    TriangleRef tri;
    ScreenPlane plane;
  };

  const Entry& get(const Frame& f, const RayScene& set, int surface, int triangle) {
    return slots_.get(set, surface, triangle, [&](Entry& e) {
      e.tri = triangleOf(f, set, surface, triangle);
      e.plane = screenPlane(f, e.tri);
    });
  }

 private:
  TriangleSlots<Entry, 32> slots_;
};

// Pixel p is near an edge that changes what this layer shows when its centre is within
// kEdgeDistancePixels of the boundary of its own triangle on the side of a neighbour q showing
// something discontinuous, or within that distance outside q's triangle.
bool nearLayerEdge(const Frame& f, const IdPlane& plane, int x, int y, EdgePlaneCache& cache) {
  const int w = f.camera.width(), hgt = f.camera.height();
  const EdgeIds& p = (*plane.pixels)[static_cast<std::size_t>(y) * w + x];
  if (x > 0 && y > 0 && x + 1 < w && y + 1 < hgt) {
    // Away from the border, a layer that shows the same triangle (or nothing) at all nine pixels
    // has no edge here: the loop below would skip every neighbour. Tested branch-free first (at
    // a pixel whose neighbourhood differs in another layer, mostly so).
    bool same = true;
    for (int dy = -1; dy <= 1; ++dy) {
      const EdgeIds* row = &p + static_cast<std::ptrdiff_t>(dy) * w;
      for (int dx = -1; dx <= 1; ++dx) {
        same &= (row[dx].*plane.surface == p.*plane.surface) &
                (row[dx].*plane.triangle == p.*plane.triangle);
      }
    }
    if (same) return false;
  }
  const double cx = x + 0.5, cy = y + 0.5;
  // A copy: the cache may replace its entry while the neighbours are looked at.
  std::optional<EdgePlaneCache::Entry> own;
  std::optional<std::array<double, 3>> ownDistances;
  if (p.*plane.surface >= 0) {
    own = cache.get(f, *plane.set, p.*plane.surface, p.*plane.triangle);
    ownDistances = edgeDistances(own->plane, cx, cy);
  }
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if ((dx == 0 && dy == 0) || qx < 0 || qy < 0 || qx >= w || qy >= hgt) continue;
      const EdgeIds& q = (*plane.pixels)[static_cast<std::size_t>(qy) * w + qx];
      if (q.*plane.surface == p.*plane.surface && q.*plane.triangle == p.*plane.triangle) continue;
      if (q.*plane.surface >= 0) {
        const EdgePlaneCache::Entry& other =
            cache.get(f, *plane.set, q.*plane.surface, q.*plane.triangle);
        if (own && continuous(own->tri, other.tri)) continue;
        const auto d = edgeDistances(other.plane, cx, cy);
        if (d && std::min({(*d)[0], (*d)[1], (*d)[2]}) > -kEdgeDistancePixels) return true;
      }
      if (own && ownDistances) {
        const auto dq = edgeDistances(own->plane, qx + 0.5, qy + 0.5);
        for (int k = 0; k < 3; ++k) {
          const bool towardsQ = !dq || (*dq)[k] < 0.0;
          if (towardsQ && (*ownDistances)[k] < kEdgeDistancePixels) return true;
        }
      }
    }
  }
  return false;
}

// The nearest hit of one ray through (sx, sy) (CameraModel::rayThrough, ending at tfar at the
// latest).
SurfaceHit nearestAt(const Frame& f, const RayScene& set, double sx, double sy, double tfar) {
  RaySegment ray = segmentOf(f.camera.rayThrough(sx, sy));
  ray.tfar = std::min(tfar, ray.tfar);
  return traceNearest(set, ray);
}

bool sameOrContinuous(const Frame& f, const RayScene& set, int surfaceA, int triangleA,
                      int surfaceB, int triangleB) {
  if (surfaceA == surfaceB && triangleA == triangleB) return true;
  if (surfaceA < 0 || surfaceB < 0) return false;
  return continuous(triangleOf(f, set, surfaceA, triangleA),
                    triangleOf(f, set, surfaceB, triangleB));
}

// Triangles smaller than a pixel can lie within kEdgeDistancePixels of a centre without showing
// in any neighbour: where the neighbourhood shows an edge, four rays at that distance around the
// centre look for them (the nearest opaque surface, and the outline drawn over it). Up to four
// pixels of one row at a time, their sixteen rays one packet: the rays nearestAt would trace one
// by one. (Embree's packet and single-ray kernels need not pick the same triangle where a ray
// meets two exactly on their shared edge; such a probe finds an edge either way.)
constexpr int kProbesPerPixel = 4;
constexpr int kProbedPixels = kPacketSize / kProbesPerPixel;

void probeAround(const Frame& f, const EdgeIdPlane& pixels, int y, std::span<const int> xs,
                 std::span<unsigned> bits) {
  const int count = static_cast<int>(xs.size());
  const double d = kEdgeDistancePixels;
  const double offsets[kProbesPerPixel][2] = {{d, 0.0}, {-d, 0.0}, {0.0, d}, {0.0, -d}};
  SegmentPacket rays;
  for (int i = 0; i < kPacketSize; ++i) {
    const int p = i / kProbesPerPixel;
    if (p >= count) continue;  // inactive
    const double* o = offsets[i % kProbesPerPixel];
    rays[i] = segmentOf(f.camera.rayThrough(xs[p] + 0.5 + o[0], y + 0.5 + o[1]));
  }
  std::array<SurfaceHit, kPacketSize> opaque, shell;
  traceNearest(f.opaque, rays, opaque);
  SegmentPacket shellRays = rays;
  for (int i = 0; i < kPacketSize; ++i) {
    shellRays[i].active =
        rays[i].active && !f.shells.surfaces().empty() && stencilLetsShells(f, opaque[i]);
    if (opaque[i].surface >= 0) shellRays[i].tfar = std::min(opaque[i].t, rays[i].tfar);
  }
  if (std::any_of(shellRays.begin(), shellRays.end(),
                  [](const RaySegment& r) { return r.active; })) {
    traceNearest(f.shells, shellRays, shell);
  } else {
    shell.fill(SurfaceHit{});
  }
  for (int i = 0; i < kPacketSize && i / kProbesPerPixel < count; ++i) {
    const int p = i / kProbesPerPixel;
    const EdgeIds& centre = pixels[static_cast<std::size_t>(y) * f.camera.width() + xs[p]];
    if (!sameOrContinuous(f, f.opaque, opaque[i].surface, opaque[i].triangle, centre.opaqueSurface,
                          centre.opaqueTriangle)) {
      bits[p] |= mask::kEdge;
    }
    if (!sameOrContinuous(f, f.shells, shell[i].surface, shell[i].triangle, centre.shellSurface,
                          centre.shellTriangle)) {
      bits[p] |= mask::kOutline;
    }
  }
}

// A triangle that passes within kEdgeDistancePixels of a pixel centre without covering any centre
// of that pixel's 3x3 neighbourhood (a sub-pixel triangle, a sliver between rows of centres) shows
// in no id the passes above compare: a rasterizer's vertex snapping may still cover the centre.
// Each triangle, clipped at the near plane as GL clips it, has its edges walked in screen space;
// each centre within that distance outside it, where no neighbour shows it, is flagged (`bit`)
// if the triangle is what a ray meets just inside it, next to that centre, as the frame draws it
// (the shells only where the stencil lets them, the shells and the glass in front of the opaque
// surface, the glass in front of the shells too).
struct NearMissLayer {
  const IdPlane* plane;
  unsigned bit;
};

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

// ORs bits into a value of the mask plane (bits as a float).
void addBits(float& mask, unsigned bits) {
  mask = static_cast<float>(static_cast<unsigned>(mask) | bits);
}

void markEdges(const Frame& f, const EdgeIdPlane& pixels, float* maskPlane) {
  const int w = f.camera.width(), h = f.camera.height();
  const IdPlane opaque{&pixels, &EdgeIds::opaqueSurface, &EdgeIds::opaqueTriangle, &f.opaque};
  const IdPlane shells{&pixels, &EdgeIds::shellSurface, &EdgeIds::shellTriangle, &f.shells};
  const IdPlane glass{&pixels, &EdgeIds::glassSurface, &EdgeIds::glassTriangle, &f.glass};
  // Each pixel's bits are added by the one task that owns its row; the ids it reads are final.
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    _mm_setcsr(_mm_getcsr() | 0x8040);  // flush to zero, denormals are zero
    int xs[kProbedPixels];
    unsigned bits[kProbedPixels];
    int count = 0;
    const auto flush = [&](int y) {
      probeAround(f, pixels, y, std::span<const int>(xs, count), std::span<unsigned>(bits, count));
      for (int p = 0; p < count; ++p) {
        const std::size_t i = static_cast<std::size_t>(y) * w + xs[p];
        if (bits[p] != 0) {
          addBits(maskPlane[i], bits[p]);
        }
      }
      count = 0;
    };
    UniformNeighbourhoods<EdgeIds> neighbourhoods(pixels.data(), w, h, rows.begin());
    EdgePlaneCache cache;
    for (int y = rows.begin(); y != rows.end(); ++y) {
      if (y != rows.begin()) neighbourhoods.nextRow();
      neighbourhoods.forEachMixed([&](int x) {
        unsigned b = 0;
        if (nearLayerEdge(f, opaque, x, y, cache) || nearLayerEdge(f, glass, x, y, cache)) {
          b |= mask::kEdge;
        }
        if (nearLayerEdge(f, shells, x, y, cache)) b |= mask::kOutline;
        // The probes add kEdge and kOutline, nothing else; kOutline only where a shell may be met
        // in the pixel (TileCover: through any point of it). Where they could add nothing, the
        // pixel is not probed.
        const bool outlinePossible =
            !f.shells.surfaces().empty() && f.shellTiles->covers(x / kTileW, y / kTileH);
        if ((b & mask::kEdge) != 0 && ((b & mask::kOutline) != 0 || !outlinePossible)) {
          addBits(maskPlane[static_cast<std::size_t>(y) * w + x], b);
          return;
        }
        xs[count] = x;
        bits[count++] = b;
        if (count == kProbedPixels) flush(y);
      });
      if (count > 0) flush(y);
    }
  });
  // The near misses of every layer's triangles, in chunks of a surface's triangles on TBB; the
  // bits are ORed in afterwards, so neither the split nor the order matters.
  const NearMissLayer missLayers[3] = {
      {&opaque, mask::kEdge}, {&glass, mask::kEdge}, {&shells, mask::kOutline}};
  struct Chunk {
    int layer, surface, first, last;
  };
  constexpr int kChunkTriangles = 256;
  std::vector<Chunk> chunks;
  for (int l = 0; l < 3; ++l) {
    const auto& surfaces = missLayers[l].plane->set->surfaces();
    for (int s = 0; s < static_cast<int>(surfaces.size()); ++s) {
      const int count = static_cast<int>(f.scene.meshes[surfaces[s].mesh].indices.size() / 3);
      for (int t = 0; t < count; t += kChunkTriangles) {
        chunks.push_back({l, s, t, std::min(count, t + kChunkTriangles)});
      }
    }
  }
  std::vector<std::vector<std::pair<std::size_t, unsigned>>> misses(chunks.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks.size()),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      _mm_setcsr(_mm_getcsr() | 0x8040);
                      for (std::size_t c = r.begin(); c != r.end(); ++c) {
                        const Chunk& k = chunks[c];
                        nearMissesOf(f, missLayers[k.layer], k.surface, k.first, k.last, misses[c]);
                      }
                    });
  for (const auto& list : misses) {
    for (const auto& [i, bit] : list) {
      addBits(maskPlane[i], bit);
    }
  }
}

// ---- Output ---------------------------------------------------------------------------------

// The frame's output channels, in the order colours() and auxiliaryValues() give them; the mask
// is the last.
constexpr int kPlaneCount = 29;

struct Planes {
  float* channel[kPlaneCount];
  float* supersampled[4];
};

float* plane(images::LayeredImage& image, const char* layer, const char* channel) {
  return image.channel(std::string(layer) + "." + channel).data();
}

Planes planesOf(images::LayeredImage& image, bool supersampled) {
  Planes p{};
  const char* rgba[4] = {"R", "G", "B", "A"};
  const char* xyz[3] = {"X", "Y", "Z"};
  int k = 0;
  for (const char* layer :
       {layers::kColor, layers::kColorLodMin, layers::kColorLodMax, layers::kGlassSorted}) {
    for (const char* c : rgba) p.channel[k++] = plane(image, layer, c);
  }
  for (const char* layer : {layers::kPosition, layers::kNormal}) {
    for (const char* c : xyz) p.channel[k++] = plane(image, layer, c);
  }
  for (int c = 0; c < 3; ++c) p.channel[k++] = plane(image, layers::kLighting, rgba[c]);
  p.channel[k++] = plane(image, layers::kUv, "U");
  p.channel[k++] = plane(image, layers::kUv, "V");
  p.channel[k++] = plane(image, layers::kObject, "id");
  p.channel[k++] = plane(image, layers::kMask, "bits");
  for (int c = 0; c < 4; ++c) {
    p.supersampled[c] = supersampled ? plane(image, layers::kColorSupersampled, rgba[c]) : nullptr;
  }
  return p;
}

// One pixel's output in the order of Planes::channel: first the four RGBA colours (channels 0 ..
// kColourChannels - 1, each colour's R, G, B, A), then, through put(k, value), the others (k =
// kColourChannels .. kPlaneCount - 1).
constexpr int kColours = 4, kColourChannels = 4 * kColours;

std::array<const glm::dvec4*, kColours> colours(const PixelResult& r) {
  return {&r.color[0], &r.color[1], &r.color[2], &r.glassSorted};
}

template <class Put>
void auxiliaryValues(const PixelResult& r, const Put& put) {
  int k = kColourChannels;
  // Where nothing was drawn the auxiliary layers keep their clear value, 0.
  const bool drawn = r.object >= 0;
  glm::dvec3 n(0.0);
  if (drawn && !r.zeroNormal) {
    const double length = glm::length(r.normalView);
    n = length > 0.0 ? r.normalView / length : glm::dvec3(0.0, 1.0, 0.0);
  }
  for (int i = 0; i < 3; ++i) put(k++, drawn ? static_cast<float>(r.positionView[i]) : 0.0f);
  for (int i = 0; i < 3; ++i) put(k++, static_cast<float>(n[i]));
  for (int i = 0; i < 3; ++i) put(k++, drawn ? static_cast<float>(r.lighting[i]) : 0.0f);
  put(k++, drawn ? static_cast<float>(r.uv.x) : 0.0f);
  put(k++, drawn ? static_cast<float>(r.uv.y) : 0.0f);
  put(k++, static_cast<float>(r.object));
  put(k++, static_cast<float>(r.mask));
  assert(k == kPlaneCount);
}

// The packets' values, gathered strip by strip (kStripPackets packets side by side: each plane's
// row of a strip is four 64-byte cache lines) and written from there straight into the planes.
// A whole aligned strip row goes with streaming stores (the planes are not read back by the
// frame, and an ordinary store would read each line before writing it); the caller fences. Other
// rows (a plane not 64-byte aligned, the image's right-hand edge) take ordinary stores. Four
// lines a row rather than one: the 116 rows of a flush are written as runs of 256 bytes, which
// the streaming stores reach memory faster with (2 threads: the frame 2 to 3.5% faster; 8 lines
// were slower again, their 59 KB strip beyond the first-level cache).
class StripWriter {
 public:
  StripWriter(const Planes& planes, int width, int height)
      : planes_(planes), width_(width), height_(height) {}

  // Packet (x0, y0); packets come left to right along each row of packets. The colours of a
  // row's four pixels go as one 4x4 transpose each: a channel's four values, one store.
  void collect(int x0, int y0, const std::array<PixelResult, kPacketSize>& results) {
    static_assert(kTileW == 4, "a packet's row is one transpose of four pixels");
    const int slot = (x0 / kTileW) % kStripPackets;
    for (int y = 0; y < kTileH; ++y) {
      const PixelResult* row = &results[static_cast<std::size_t>(y) * kTileW];
      for (int g = 0; g < kColours; ++g) {
        __m128 v[kTileW];  // pixel p's RGBA as floats, rounded as static_cast<float> rounds
        for (int p = 0; p < kTileW; ++p) {
          const double* d = &(*colours(row[p])[g])[0];
          v[p] = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(d)), _mm_cvtpd_ps(_mm_loadu_pd(d + 2)));
        }
        _MM_TRANSPOSE4_PS(v[0], v[1], v[2], v[3]);  // v[i]: channel i of the four pixels
        for (int i = 0; i < 4; ++i) _mm_store_ps(&strip_[4 * g + i][y][slot * kTileW], v[i]);
      }
      for (int p = 0; p < kTileW; ++p) {
        auxiliaryValues(row[p], [&](int k, float v) { strip_[k][y][slot * kTileW + p] = v; });
      }
    }
    if (slot == kStripPackets - 1 || x0 + kTileW >= width_) flush(x0 - slot * kTileW, y0);
  }

 private:
  static constexpr int kStripPackets = 16;
  static constexpr int kStripWidth = kStripPackets * kTileW;
  static_assert(kStripWidth * sizeof(float) % 64 == 0, "a strip's row is whole cache lines");

  void flush(int x0, int y0) {
    const int columns = std::min(kStripWidth, width_ - x0), rows = std::min(kTileH, height_ - y0);
    for (int y = 0; y < rows; ++y) {
      const std::size_t offset = static_cast<std::size_t>(y0 + y) * width_ + x0;
      for (int k = 0; k < kPlaneCount; ++k) {
        const float* from = strip_[k][y];
        float* to = planes_.channel[k] + offset;
        if (columns == kStripWidth && reinterpret_cast<std::uintptr_t>(to) % 64 == 0) {
#if defined(__AVX__)
          for (int i = 0; i < kStripWidth; i += 8) {
            _mm256_stream_ps(to + i, _mm256_load_ps(from + i));
          }
#else
          for (int i = 0; i < kStripWidth; i += 4) _mm_stream_ps(to + i, _mm_load_ps(from + i));
#endif
        } else {
          std::copy_n(from, columns, to);
        }
      }
    }
  }

  const Planes& planes_;
  int width_, height_;
  alignas(64) float strip_[kPlaneCount][kTileH][kStripWidth];
};

// Calls put(i, index) for each sample i of the packet at (x0, y0) that lies in the image, with
// the index of its pixel in a row-major plane `width` wide: row by row, no test per pixel.
template <class Put>
void forEachPixelOf(int x0, int y0, int width, int height, const Put& put) {
  const int columns = std::min(kTileW, width - x0), rows = std::min(kTileH, height - y0);
  for (int y = 0; y < rows; ++y) {
    const std::size_t row = static_cast<std::size_t>(y0 + y) * width + x0;
    for (int x = 0; x < columns; ++x) put(y * kTileW + x, row + x);
  }
}

// The frame's layers: the reference's (render_layers.hpp), and the readings layers where asked.
images::LayeredImage referenceImage(int width, int height, const ReferenceSettings& settings) {
  images::LayeredImage image =
      layers::makeReferenceImage(width, height, settings.samplesPerAxis > 1);
  if (settings.readingLayers) {
    for (const std::string& layer : readingLayerNames()) image.addLayer(layer, {"R", "G", "B"});
  }
  return image;
}

// The readings layers' planes in readingLayerNames' order, R, G, B each (none without them).
std::vector<float*> readingPlanesOf(images::LayeredImage& image,
                                    const ReferenceSettings& settings) {
  std::vector<float*> planes;
  if (!settings.readingLayers) return planes;
  for (const std::string& layer : readingLayerNames()) {
    for (const char* c : {"R", "G", "B"}) planes.push_back(plane(image, layer.c_str(), c));
  }
  return planes;
}

// A pixel's readings layers through put(k, value), k in readingPlanesOf's order; one that no
// reading changes has zero deltas and the bounds its colour.
template <class Put>
void readingValues(const PixelResult& r, const Put& put) {
  const ReadingValues& v = *r.readings;
  std::size_t k = 0;
  const auto rgb = [&](const glm::dvec3& c) {
    for (int channel = 0; channel < 3; ++channel) put(k++, static_cast<float>(c[channel]));
  };
  if (!v.active) {
    for (int i = 0; i < 3 * (kLinearReadingCount + kLocalReadingCount); ++i) put(k++, 0.0f);
    rgb(rgbOf(r.color[0]));
    rgb(rgbOf(r.color[0]));
    return;
  }
  for (const glm::dvec3& d : v.delta) rgb(d);
  for (const glm::dvec3& d : v.local) rgb(d);
  rgb(v.low);
  rgb(v.high);
}

// The readings layers' values gathered strip by strip, as StripWriter gathers the others, and
// written into their planes row by row: stored pixel by pixel, each into 63 planes, they took
// longer than the rest of the frame.
class ReadingStripWriter {
 public:
  ReadingStripWriter(const std::vector<float*>& planes, int width, int height)
      : planes_(planes),
        width_(width),
        height_(height),
        strip_(planes.size() * kTileH * kRowStride) {}

  void collect(int x0, int y0, const std::array<PixelResult, kPacketSize>& results) {
    const int slot = (x0 / kTileW) % kStripPackets;
    for (int i = 0; i < kPacketSize; ++i) {
      const std::size_t row = static_cast<std::size_t>(i / kTileW);
      const std::size_t column = static_cast<std::size_t>(slot * kTileW + i % kTileW);
      readingValues(results[i], [&](std::size_t k, float v) {
        strip_[(k * kTileH + row) * kRowStride + column] = v;
      });
    }
    if (slot == kStripPackets - 1 || x0 + kTileW >= width_) flush(x0 - slot * kTileW, y0);
  }

 private:
  static constexpr int kStripPackets = 16;
  static constexpr int kStripWidth = kStripPackets * kTileW;
  // A row of the strip is 4 floats longer than its pixels: planes 1 KB apart would map a
  // pixel's 63 values onto 4 of the first-level cache's 64 sets (measured: the frame 3.2x the
  // frame without the readings layers, 2.3x with the padding).
  static constexpr std::size_t kRowStride = kStripWidth + 4;

  void flush(int x0, int y0) {
    const int columns = std::min(kStripWidth, width_ - x0), rows = std::min(kTileH, height_ - y0);
    for (std::size_t k = 0; k < planes_.size(); ++k) {
      for (int y = 0; y < rows; ++y) {
        std::copy_n(&strip_[(k * kTileH + static_cast<std::size_t>(y)) * kRowStride], columns,
                    planes_[k] + static_cast<std::size_t>(y0 + y) * width_ + x0);
      }
    }
  }

  const std::vector<float*>& planes_;
  int width_, height_;
  std::vector<float> strip_;
};

// Per texture, per level: the greatest minus the least texel, channel by channel, and under
// LINEAR filtering the neighbourhood spread table of the levels small enough.
std::vector<std::vector<TexelBounds>> texelBoundsOf(const scenes::Scene& scene) {
  std::vector<std::vector<TexelBounds>> out;
  std::size_t tableBytes = 0;
  for (const scenes::Texture& texture : scene.textures) {
    std::vector<TexelBounds>& levels = out.emplace_back();
    for (const scenes::Image& image : texture.levels) {
      TexelBounds& bounds = levels.emplace_back();
      glm::vec4 low(std::numeric_limits<float>::infinity()), high(-low);
      for (std::size_t i = 0; i + 3 < image.texels.size(); i += 4) {
        const glm::vec4 t(image.texels[i], image.texels[i + 1], image.texels[i + 2],
                          image.texels[i + 3]);
        low = glm::min(low, t);
        high = glm::max(high, t);
      }
      bounds.range = image.texels.empty() ? glm::dvec4(0.0) : glm::dvec4(high - low);
      if (texture.sampler.filter == scenes::Filter::Linear && !image.texels.empty() &&
          static_cast<std::size_t>(image.width) * image.height <= kMaxTabulatedTexels &&
          tableBytes + NeighbourhoodSpreadTable::bytesFor(image, texture.sampler.wrap) <=
              kTableBudgetBytes) {
        tableBytes += bounds.neighbourhood.emplace(image, texture.sampler.wrap).bytes();
      }
    }
  }
  return out;
}

// Per texture, Frame::greatestLevelBelowZero: rho below it gives log2(rho) + bias + kLodSlack
// < -2^-20 / ln 2 (none where the power is not finite: an absurd bias).
std::vector<double> greatestLevelThresholds(const scenes::Scene& scene) {
  std::vector<double> out;
  for (const scenes::Texture& texture : scene.textures) {
    const double below = std::exp2(-(kLodSlack + texture.sampler.lodBias)) * (1.0 - 0x1p-20);
    out.push_back(std::isfinite(below) ? below : 0.0);
  }
  return out;
}

}  // namespace

struct ReferenceRenderer::Geometry {
  Geometry(const scenes::Scene& scene, RTCBuildQuality quality)
      : opaque(device, scene, quality, SurfaceSet::Opaque),
        shells(device, scene, quality, SurfaceSet::OutlineShells),
        glass(device, scene, quality, SurfaceSet::Glass),
        texelBounds(texelBoundsOf(scene)),
        greatestLevelBelowZero(greatestLevelThresholds(scene)) {}
  EmbreeDevice device;
  RayScene opaque;
  RayScene shells;
  RayScene glass;
  std::vector<std::vector<TexelBounds>> texelBounds;
  std::vector<double> greatestLevelBelowZero;
};

ReferenceRenderer::ReferenceRenderer(const scenes::Scene& scene, const ReferenceSettings& settings)
    : scene_(&scene), settings_(settings) {
  validate(scene, 0, settings);
  geometry_ = std::make_unique<Geometry>(scene, kBuildQuality);
}

ReferenceRenderer::~ReferenceRenderer() = default;

images::LayeredImage renderReference(const scenes::Scene& scene, int camera, int width, int height,
                                     const ReferenceSettings& settings) {
  validate(scene, camera, settings);
  const CameraModel checked(scene.cameras[camera], width, height);  // refuse before building
  return ReferenceRenderer(scene, settings).render(camera, width, height);
}

images::LayeredImage ReferenceRenderer::render(int camera, int width, int height) const {
  images::LayeredImage image(1, 1);
  render(camera, width, height, image);
  return image;
}

void ReferenceRenderer::render(int cameraIndex, int width, int height,
                               images::LayeredImage& image) const {
  const scenes::Scene& scene = *scene_;
  const ReferenceSettings& settings = settings_;
  validate(scene, cameraIndex, settings);
  const CameraModel camera(scene.cameras[cameraIndex], width, height);
  const RayScene& opaque = geometry_->opaque;
  const RayScene& shells = geometry_->shells;
  const RayScene& glass = geometry_->glass;

  Frame f(scene, camera, settings, opaque, shells, glass);
  f.texelBounds = &geometry_->texelBounds;
  f.greatestLevelBelowZero = &geometry_->greatestLevelBelowZero;
  f.view = camera.viewFromWorld();
  f.eye = glm::dvec3(camera.worldFromView()[3]);
  f.worldFromViewLinear = glm::dmat3(camera.worldFromView());
  f.fightWindowScale = kDepthSteps * depthStep(camera, 1.0) * camera.near();
  f.screenD0 = f.worldFromViewLinear * camera.viewDirectionThrough(0.0, 0.0);
  f.screenDx = f.worldFromViewLinear * camera.viewDirectionThrough(1.0, 0.0) - f.screenD0;
  f.screenDy = f.worldFromViewLinear * camera.viewDirectionThrough(0.0, 1.0) - f.screenD0;
  f.rig = makeLightRig(scene, f.view, settings.hypothesis);
  f.config.specularModel =
      settings.hypothesis.kind == Hypothesis::Blinn ? sh::SPECULAR_BLINN : settings.specularModel;
  f.config.spotModel = settings.spotModel;
  f.config.celLevels = settings.celLevels;
  if (settings.hypothesis.kind == Hypothesis::NoCel) f.config.celLevels = 0;
  if (settings.hypothesis.kind == Hypothesis::CelLevels) {
    f.config.celLevels = settings.hypothesis.celLevels;
  }
  f.config.specularGate = settings.specularGate;
  f.config.celTerms = settings.celTerms;
  f.config.spotAmbient = settings.spotAmbient;
  f.config.textureTint = settings.textureTint;
  f.config.clampTerms = settings.clampTerms;
  f.config.twoSided = settings.twoSided ? 1 : 0;
  f.spotsEverywhere = settings.spotAmbient == sh::SPOT_AMBIENT_UNSCALED ||
                      settings.spotAmbient == sh::SPOT_AMBIENT_ATTENUATED;
  f.needFacing = settings.twoSided || settings.readingLayers;
  f.unbanded = f.config;
  f.unbanded.celLevels = 0;
  const sh::DirectionalLight& sun = f.rig.sun;
  f.bandsMatter = f.config.celLevels > 0 &&
                  (glm::length(sun.diffuse) > 0.0f || glm::length(sun.specular) > 0.0f);
  f.sunToLight = sh::safeNormalize(-sun.direction, glm::vec3(0.0f));
  f.sunLit = glm::length(sun.diffuse) > 0.0f || glm::length(sun.specular) > 0.0f;
  f.sunSpecular = glm::length(sun.specular) > 0.0f;
  f.sunOn = f.sunLit || glm::length(sun.ambient) > 0.0f;
  for (int i = 0; i < f.rig.spotCount; ++i) {
    const sh::SpotLight& spot = f.rig.spots[i];
    // The cone at every point (the no-attenuation hypothesis moves a spot's position only).
    const sh::SpotCone& cone = f.spotCones[i] = sh::spotCone(spot);
    f.spotSpecular[i] = glm::length(spot.specular) > 0.0f;
    f.spotCullCosine[i] = f.config.spotModel == sh::SPOT_DIRECT3D
                              ? sh::direct3DOuterCosine(cone.cosDelta, spot.exponent)
                              : cone.cosDelta;
    f.spotBalls[i] = SpotBallTest(f.rig.spotPositionView[i], f.rig.spotDirectionView[i],
                                  f.spotCullCosine[i] - kCullMargin);
    f.spotInteriors[i] = SpotBallTest(f.rig.spotPositionView[i], f.rig.spotDirectionView[i],
                                      f.spotCullCosine[i] + kConeTolerance + 1e-6);
    f.allSpots.inside[f.allSpots.count] = f.allSpots.lit[f.allSpots.count] = false;
    f.allSpots.index[f.allSpots.count++] = i;
  }
  const std::vector<ObjectLook> objects = objectLooks(scene, settings.hypothesis.kind);
  f.opaqueLooks = surfaceLooks(f, opaque, objects);
  f.glassLooks = surfaceLooks(f, glass, objects);
  rankGlass(f, f.glassLooks);
  f.shellTiles.emplace(shells, camera, kTileW, kTileH);
  f.glassTiles.emplace(glass, camera, kTileW, kTileH);
  f.readingLights = {&f.rig.sun,  f.sunOn,         f.rig.spots,
                     f.spotCones, f.rig.spotCount, f.rig.globalAmbient};

  const bool supersampled = settings.samplesPerAxis > 1;
  if (image.width() != width || image.height() != height ||
      image.channelNames() != referenceImage(1, 1, settings).channelNames()) {
    image = referenceImage(width, height, settings);
  }
  const Planes planes = planesOf(image, supersampled);
  const std::vector<float*> readingPlanes = readingPlanesOf(image, settings);
  // Every pixel's ids are written below: a thread's buffer is kept from frame to frame (22 MB at
  // 1280x720, whose page faults were a measurable part of the frame).
  // (A reference: inside the tasks below the name of a thread_local is the worker's own.)
  thread_local EdgeIdPlane keptIds;
  EdgeIdPlane& pixels = keptIds;
  pixels.resize(static_cast<std::size_t>(width) * height);

  const int tilesX = (width + kTileW - 1) / kTileW, tilesY = (height + kTileH - 1) / kTileH;
  const int n = settings.samplesPerAxis;
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesY), [&](const tbb::blocked_range<int>& r) {
    _mm_setcsr(_mm_getcsr() | 0x8040);  // flush to zero, denormals are zero
    std::array<PixelResult, kPacketSize> results, samples;
    Worker worker;
    if (settings.readingLayers) {
      worker.readings.resize(kPacketSize);
      worker.glassReadings.resize(kMaxCollectedHits);
    }
    StripWriter strip(planes, width, height);
    ReadingStripWriter readingStrip(readingPlanes, width, height);
    std::array<glm::dvec4, kPacketSize> sum;
    for (int ty = r.begin(); ty != r.end(); ++ty) {
      const int y0 = ty * kTileH;
      for (int tx = 0; tx < tilesX; ++tx) {
        const int x0 = tx * kTileW;
        renderPacket(f, worker, x0, y0, {0.5, 0.5}, true, results);
        strip.collect(x0, y0, results);
        if (!readingPlanes.empty()) readingStrip.collect(x0, y0, results);
        forEachPixelOf(x0, y0, width, height,
                       [&](int i, std::size_t index) { pixels[index] = results[i].ids; });
        if (!supersampled) continue;
        sum.fill(glm::dvec4(0.0));
        for (int sy = 0; sy < n; ++sy) {
          for (int sx = 0; sx < n; ++sx) {
            renderPacket(f, worker, x0, y0, {(sx + 0.5) / n, (sy + 0.5) / n}, false, samples);
            for (int i = 0; i < kPacketSize; ++i) sum[i] += samples[i].color[0];
          }
        }
        forEachPixelOf(x0, y0, width, height, [&](int i, std::size_t index) {
          for (int c = 0; c < 4; ++c) {
            planes.supersampled[c][index] = static_cast<float>(sum[i][c] / (n * n));
          }
        });
      }
    }
    _mm_sfence();  // the strips' streaming stores are visible before the task ends
  });
  markEdges(f, pixels, planes.channel[kPlaneCount - 1]);
}

}  // namespace truelight::rt
