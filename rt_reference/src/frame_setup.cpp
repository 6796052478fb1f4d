#include "frame_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "exact_geometry.hpp"
#include "lighting_mask.hpp"
#include "truelight/rt_reference/readings.hpp"
#include "truelight/scenes/shading_material.hpp"

namespace truelight::rt::detail {

namespace {

// 2^18 texels: 8 MB of table, up to 11 MB for a 512x512 texture's levels; and 64 MB in all, the
// scene's textures in order (the rest computes the spread at each lookup).
constexpr std::size_t kMaxTabulatedTexels = std::size_t{1} << 18;
constexpr std::size_t kTableBudgetBytes = std::size_t{64} << 20;

}  // namespace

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
    look.normalView = f.settings.hypothesis.kind == Hypothesis::NoNormalMatrix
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

namespace {

// Where the camera looks from and how image points map to world-space directions.
void setUpScreen(Frame& f) {
  const CameraModel& camera = f.camera;
  f.view = camera.viewFromWorld();
  f.eye = glm::dvec3(camera.worldFromView()[3]);
  f.worldFromViewLinear = glm::dmat3(camera.worldFromView());
  f.fightWindowScale = kDepthSteps * depthStep(camera, 1.0) * camera.near();
  f.screenD0 = f.worldFromViewLinear * camera.viewDirectionThrough(0.0, 0.0);
  f.screenDx = f.worldFromViewLinear * camera.viewDirectionThrough(1.0, 0.0) - f.screenD0;
  f.screenDy = f.worldFromViewLinear * camera.viewDirectionThrough(0.0, 1.0) - f.screenD0;
}

// The shading configuration the shaders run under: the settings' reading, after the hypothesis.
void setUpShading(Frame& f) {
  const ReferenceSettings& settings = f.settings;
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
}

// The rig in view space, and what the mask and the spot cull need of each light.
void setUpLights(Frame& f) {
  f.rig = makeLightRig(f.scene, f.view, f.settings.hypothesis);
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
  f.readingLights = {&f.rig.sun,  f.sunOn,         f.rig.spots,
                     f.spotCones, f.rig.spotCount, f.rig.globalAmbient};
}

// Each surface's look, the glass's draw order, and the tiles the shells and the glass may cover.
void setUpSurfaces(Frame& f) {
  const std::vector<ObjectLook> objects = objectLooks(f.scene, f.settings.hypothesis.kind);
  f.opaqueLooks = surfaceLooks(f, f.opaque, objects);
  f.glassLooks = surfaceLooks(f, f.glass, objects);
  rankGlass(f, f.glassLooks);
  f.shellTiles.emplace(f.shells, f.camera, kTileW, kTileH);
  f.glassTiles.emplace(f.glass, f.camera, kTileW, kTileH);
}

}  // namespace

ShadingRecipe recipeOf(Hypothesis h) {
  ShadingRecipe r;
  r.textured = h != Hypothesis::NoTexture;
  r.perVertexLighting = h == Hypothesis::Gouraud;
  r.observerFromWorld = h == Hypothesis::ObserverWorldPosition;
  r.unitVertexNormals = h == Hypothesis::NormalizedPerVertex;
  r.spotsMovedToUnitDistance = h == Hypothesis::NoAttenuation;
  r.attenuationAtFragment = h != Hypothesis::NoAttenuation && h != Hypothesis::Gouraud;
  return r;
}

void setUpFrame(Frame& f, const std::vector<std::vector<TexelBounds>>& texelBounds,
                const std::vector<double>& greatestLevelBelowZero) {
  f.texelBounds = &texelBounds;
  f.greatestLevelBelowZero = &greatestLevelBelowZero;
  f.recipe = recipeOf(f.settings.hypothesis.kind);
  setUpScreen(f);
  setUpShading(f);
  setUpLights(f);
  setUpSurfaces(f);
}

}  // namespace truelight::rt::detail
