#include "truelight/rt_reference/reference_renderer.hpp"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <array>
#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "edge_pass.hpp"
#include "frame.hpp"
#include "frame_setup.hpp"
#include "output_strips.hpp"
#include "packet_pass.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/rt_reference/ray_scene.hpp"

namespace truelight::rt {

using namespace detail;

namespace {

// Measured (bench/rt_visibility_bench, BM_PrimaryVisibility/1280/720/0..2, street night, 1 thread):
// LOW, MEDIUM and HIGH trace the street alike (19.8, 20.2, 20.1 Mrays/s, within noise) and the
// three scenes build in about 1 ms; the frame's time is shading, not traversal.
constexpr RTCBuildQuality kBuildQuality = RTC_BUILD_QUALITY_MEDIUM;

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
