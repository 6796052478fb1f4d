// The frame being rendered, as every pass of the reference reads it: the scene, the camera,
// the settings, the three ray scenes, the light rig and what the frame derives from them once;
// and the tolerances the passes share.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "fragment_readings.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/hypothesis.hpp"
#include "truelight/rt_reference/light_rig.hpp"
#include "truelight/rt_reference/packet_tracer.hpp"
#include "truelight/rt_reference/ray_scene.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/rt_reference/spot_cull.hpp"
#include "truelight/rt_reference/texture_sampler.hpp"
#include "truelight/rt_reference/tile_cover.hpp"
#include "truelight/scenes/scene.hpp"
#include "truelight/shading/lighting.hpp"

namespace truelight::rt::detail {

namespace sh = shading;
namespace layers = images::layers;
namespace mask = images::layers::mask;

// One 16-wide packet: TILE_W x TILE_H pixels.
constexpr int kTileW = 4, kTileH = 4;
static_assert(kTileW * kTileH == kPacketSize);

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

inline glm::vec3 toFloat(const glm::dvec3& v) {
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

// What the hypothesis (a deliberate mistake) changes on the fragment path, fixed at set-up
// (frame_setup.cpp, recipeOf) so that the path reads these and never the hypothesis itself. The
// defaults are the correct frame. What a hypothesis changes before the trace (the normal matrix,
// the lights' rig, the shading configuration, stale looks) is applied at set-up.
struct ShadingRecipe {
  bool textured = true;            // false: no-texture
  bool perVertexLighting = false;  // gouraud: lit at the vertices, the terms interpolated
  bool observerFromWorld = false;  // observer-world: O from the world-space position
  bool unitVertexNormals = false;  // normalized-per-vertex: unit vertex normals, N not renormalized
  bool spotsMovedToUnitDistance = false;  // no-attenuation: spots beyond its start at distance 1
  // Whether a spot's zero attenuation at the fragment means that it adds no specular term there
  // (not where the lighting comes from the vertices, nor without attenuation).
  bool attenuationAtFragment = true;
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
  ShadingRecipe recipe;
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
inline std::size_t textureIndex(const Frame& f, const scenes::Texture& texture) {
  return static_cast<std::size_t>(&texture - f.scene.textures.data());
}

}  // namespace truelight::rt::detail
