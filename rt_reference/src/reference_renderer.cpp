#include "truelight/rt_reference/reference_renderer.hpp"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <array>
#include <cstdlib>
#include <memory>
#include <string>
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

// Where a frame's packets go: the image's planes, the readings layers' planes (none without
// them), and each pixel's ids for the edge pass.
struct FrameOutput {
  const Planes& planes;
  const std::vector<float*>& readingPlanes;
  EdgeIdPlane& ids;
};

// The --spp samples of the packet at (x0, y0), averaged into the supersampled planes.
void supersamplePacket(const Frame& f, Worker& worker, int x0, int y0, const Planes& planes,
                       std::array<PixelResult, kPacketSize>& samples) {
  const int n = f.settings.samplesPerAxis;
  std::array<glm::dvec4, kPacketSize> sum;
  sum.fill(glm::dvec4(0.0));
  for (int sy = 0; sy < n; ++sy) {
    for (int sx = 0; sx < n; ++sx) {
      renderPacket(f, worker, x0, y0, {(sx + 0.5) / n, (sy + 0.5) / n}, false, samples);
      for (int i = 0; i < kPacketSize; ++i) sum[i] += samples[i].color[0];
    }
  }
  forEachPixelOf(x0, y0, f.camera.width(), f.camera.height(), [&](int i, std::size_t index) {
    for (int c = 0; c < 4; ++c) {
      planes.supersampled[c][index] = static_cast<float>(sum[i][c] / (n * n));
    }
  });
}

// The packets of tile rows [first, last), on one worker, left to right along each row (the
// strip writers' order).
void tracePacketRows(const Frame& f, const FrameOutput& out, int first, int last) {
  _mm_setcsr(_mm_getcsr() | 0x8040);  // flush to zero, denormals are zero
  const int width = f.camera.width(), height = f.camera.height();
  std::array<PixelResult, kPacketSize> results, samples;
  Worker worker;
  if (f.settings.readingLayers) {
    worker.readings.resize(kPacketSize);
    worker.glassReadings.resize(kCollectedHitsReserved);
  }
  StripWriter strip(out.planes, width, height);
  ReadingStripWriter readingStrip(out.readingPlanes, width, height);
  const int tilesX = (width + kTileW - 1) / kTileW;
  for (int ty = first; ty != last; ++ty) {
    const int y0 = ty * kTileH;
    for (int tx = 0; tx < tilesX; ++tx) {
      const int x0 = tx * kTileW;
      renderPacket(f, worker, x0, y0, {0.5, 0.5}, true, results);
      strip.collect(x0, y0, results);
      if (!out.readingPlanes.empty()) readingStrip.collect(x0, y0, results);
      forEachPixelOf(x0, y0, width, height,
                     [&](int i, std::size_t index) { out.ids[index] = results[i].ids; });
      if (f.settings.samplesPerAxis > 1) supersamplePacket(f, worker, x0, y0, out.planes, samples);
    }
  }
  _mm_sfence();  // the strips' streaming stores are visible before the task ends
}

}  // namespace

struct ReferenceRenderer::Geometry {
  Geometry(const scenes::Scene& scene, const std::string& embreeConfig, RTCBuildQuality quality)
      : device(embreeConfig),
        opaque(device, scene, quality, SurfaceSet::Opaque),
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

std::string embreeConfigFromEnvironment() {
  const char* config = std::getenv("TRUELIGHT_EMBREE_CONFIG");
  return config ? config : "";
}

ReferenceRenderer::ReferenceRenderer(const scenes::Scene& scene, const ReferenceSettings& settings,
                                     const std::string& embreeConfig)
    : scene_(&scene), settings_(settings) {
  validate(scene, 0, settings);
  geometry_ = std::make_unique<Geometry>(scene, embreeConfig, kBuildQuality);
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
  Frame f(scene, camera, settings, geometry_->opaque, geometry_->shells, geometry_->glass);
  setUpFrame(f, geometry_->texelBounds, geometry_->greatestLevelBelowZero);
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

  tbb::parallel_for(tbb::blocked_range<int>(0, (height + kTileH - 1) / kTileH),
                    [&](const tbb::blocked_range<int>& rows) {
                      tracePacketRows(f, {planes, readingPlanes, pixels}, rows.begin(), rows.end());
                    });
  markEdges(f, pixels, planes.channel[kPlaneCount - 1]);
}

}  // namespace truelight::rt
