// The full shaded reference frame (street, night, overview camera, 1280x720: opaque, outline
// shells, glass, sky, the conditioning mask and the LOD range) next to the primary visibility
// pass alone, in one run. Target (issue 4): the frame at most 3x Embree's `viewer` frame time on
// the same geometry (scripts/bench-rt-vs-viewer.sh measures the viewer). Threads: TRUELIGHT_THREADS
// (default 2).
#include <malloc.h>

#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "truelight/rt_reference/primary_visibility.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace {

using namespace truelight;

const scenes::Scene& streetScene() {
  static const scenes::Scene scene =
      scenes::loadScene(std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "night");
  return scene;
}

// Argument: the BVH build quality (0 LOW, 1 MEDIUM, 2 HIGH), to choose it by measurement.
void BM_PrimaryVisibility(benchmark::State& state) {
  const scenes::Scene& scene = streetScene();
  const rt::EmbreeDevice device;
  const rt::RayScene rayScene(device, scene, static_cast<RTCBuildQuality>(state.range(0)));
  const rt::CameraModel camera(scene.cameras[scene.findCamera("overview")], 1280, 720);
  for (auto _ : state) {
    auto hits = rt::tracePrimaryVisibility(rayScene, camera);
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["Mrays/s"] =
      benchmark::Counter(1280.0 * 720.0 * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_PrimaryVisibility)
    ->Arg(RTC_BUILD_QUALITY_LOW)
    ->Arg(RTC_BUILD_QUALITY_MEDIUM)
    ->Arg(RTC_BUILD_QUALITY_HIGH)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The whole frame as `truelight render --renderer rt` computes it, the BVHs built beforehand
// (as the viewer's frame time excludes its build).
void BM_ReferenceFrame(benchmark::State& state) {
  const scenes::Scene& scene = streetScene();
  const int camera = scene.findCamera("overview");
  const rt::ReferenceRenderer renderer(scene, {});
  for (auto _ : state) {
    auto image = renderer.render(camera, 1280, 720);
    benchmark::DoNotOptimize(image.channelNames().data());
  }
}
BENCHMARK(BM_ReferenceFrame)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same frame rendered again into one image, as a viewer renders into its framebuffer (the
// viewer's frame time excludes allocating one): no page faults on 114 MB of fresh layers.
void BM_ReferenceFrameReused(benchmark::State& state) {
  const scenes::Scene& scene = streetScene();
  const int camera = scene.findCamera("overview");
  const rt::ReferenceRenderer renderer(scene, {});
  reports::LayeredImage image(1, 1);
  renderer.render(camera, 1280, 720, image);
  for (auto _ : state) {
    renderer.render(camera, 1280, 720, image);
    benchmark::DoNotOptimize(image.channelNames().data());
  }
}
BENCHMARK(BM_ReferenceFrameReused)->UseRealTime()->Unit(benchmark::kMillisecond);

// The three Embree scenes (opaque, shells, glass) of the frame.
void BM_ReferenceBuild(benchmark::State& state) {
  const scenes::Scene& scene = streetScene();
  for (auto _ : state) {
    const rt::ReferenceRenderer renderer(scene, {});
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_ReferenceBuild)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the process: returning it to the OS every frame costs time here.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  const char* threads = std::getenv("TRUELIGHT_THREADS");
  const int count = threads ? std::atoi(threads) : 2;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, count);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
