// The reference's primary visibility pass (one coherent 16-wide packet per 4x4 tile, over TBB)
// on the street scene at 1280x720, in Mrays/s. scripts/bench-rt-vs-viewer.sh runs it side by
// side with Embree's own `viewer` on the same geometry and camera.
#include <malloc.h>

#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "bench_support.hpp"
#include "truelight/rt_reference/primary_visibility.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace {

using namespace truelight;

const scenes::Scene& streetScene() {
  return bench::streetScene("night");
}

// Arguments: the image size and the BVH build quality (0 LOW, 1 MEDIUM, 2 HIGH: the reference
// uses MEDIUM; the three, to choose it by measurement).
void BM_PrimaryVisibility(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = static_cast<int>(state.range(1));
  const scenes::Scene& scene = streetScene();
  const rt::EmbreeDevice device;
  const rt::RayScene rayScene(device, scene, static_cast<RTCBuildQuality>(state.range(2)));
  const rt::CameraModel camera(scene.cameras[scene.findCamera("overview")], width, height);
  // Into the previous frame's buffer, as the viewer renders into its framebuffer (a new buffer
  // per frame measured the kernel's page faults: 61 against 11 ms a frame on 2 threads here).
  std::vector<rt::PrimaryHit> hits;
  for (auto _ : state) {
    rt::tracePrimaryVisibility(rayScene, camera, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  const double rays = static_cast<double>(width) * height;
  state.counters["Mrays/s"] =
      benchmark::Counter(rays * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = static_cast<double>(rayScene.triangleCount());
}
BENCHMARK(BM_PrimaryVisibility)
    ->Args({1280, 720, RTC_BUILD_QUALITY_LOW})
    ->Args({1280, 720, RTC_BUILD_QUALITY_MEDIUM})
    ->Args({1280, 720, RTC_BUILD_QUALITY_HIGH})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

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
