// The full shaded reference frame (street, night, overview camera, 1280x720: opaque, outline
// shells, glass, sky, the conditioning mask and the colour range), fresh and into a used image,
// and the build of its Embree scenes. Target (issue 4): the frame at most 3x Embree's `viewer`
// frame time on the same geometry (scripts/bench-rt-vs-viewer.sh runs the viewer, the visibility
// pass of bench/rt_visibility_bench and this in one command). Threads: TRUELIGHT_THREADS
// (default 2).
#include <malloc.h>

#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "bench_support.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace {

using namespace truelight;

const scenes::Scene& streetScene() {
  return bench::streetScene("night");
}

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
  images::LayeredImage image(1, 1);
  renderer.render(camera, 1280, 720, image);
  for (auto _ : state) {
    renderer.render(camera, 1280, 720, image);
    benchmark::DoNotOptimize(image.channelNames().data());
  }
}
BENCHMARK(BM_ReferenceFrameReused)->UseRealTime()->Unit(benchmark::kMillisecond);

// The reused frame with the readings layers (rt_reference/readings.hpp), as check and gate
// render each family of accepted readings.
void BM_ReferenceFrameReadings(benchmark::State& state) {
  const scenes::Scene& scene = streetScene();
  const int camera = scene.findCamera("overview");
  rt::ReferenceSettings settings;
  settings.readingLayers = true;
  const rt::ReferenceRenderer renderer(scene, settings);
  images::LayeredImage image(1, 1);
  renderer.render(camera, 1280, 720, image);
  for (auto _ : state) {
    renderer.render(camera, 1280, 720, image);
    benchmark::DoNotOptimize(image.channelNames().data());
  }
}
BENCHMARK(BM_ReferenceFrameReadings)->UseRealTime()->Unit(benchmark::kMillisecond);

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
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, bench::threadCount());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
