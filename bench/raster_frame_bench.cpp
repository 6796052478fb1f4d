// The rasterizer's whole street frame, day and night, at 1280x720, against one full-screen quad
// shaded by the same fragment shader (phong.fs.glsl) with the same lights (the night's): the
// frame's overdraw, outlines, glass, sky and state changes cost (frame / pass - 1) screens of
// shading. Issue 3's target: night frame <= 1.5x the full-screen pass. Each iteration ends with
// glFinish, so the time is the GPU's (here llvmpipe's), not just the submission.
//
// LP_NUM_THREADS (llvmpipe's rasterizer threads) is set to 2 unless given.
#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_support.hpp"
#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/scene_renderer.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace {

using namespace truelight;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
// Fixed counts, so that every run of a benchmark is one of its repetitions (no estimation run)
// and the ratio below is of the same medians Google Benchmark prints.
constexpr int kIterations = 5;
constexpr int kRepetitions = 5;

using bench::streetScene;

// The night scene's lights, materials and camera, and one plane filling the screen 2 units in
// front of the camera (placed by the camera's inverse view, as transform steps).
scenes::Scene fullScreenQuadScene() {
  const scenes::Scene& night = streetScene("night");
  scenes::Scene scene;
  scene.name = "full-screen quad";
  scene.lights = night.lights;
  scene.materials = night.materials;
  scene.cameras = {night.cameras.at(0)};
  scene.meshes.push_back(scenes::makePlane({40.0f, 40.0f}));
  const scenes::Camera& camera = scene.cameras[0];
  scenes::Object quad;
  quad.name = "quad";
  quad.mesh = 0;
  quad.material = 0;
  using Kind = scenes::TransformStep::Kind;
  quad.transform = {{Kind::Rotate, {1, 0, 0}, 90.0},
                    {Kind::Translate, {0, 0, -2}, 0.0},
                    {Kind::Rotate, {1, 0, 0}, camera.pitchDegrees},
                    {Kind::Rotate, {0, 1, 0}, camera.yawDegrees},
                    {Kind::Translate, camera.position, 0.0}};
  scene.objects.push_back(quad);
  return scene;
}

std::map<std::string, std::vector<double>> gSeconds;  // per benchmark, per repetition

void runFrames(benchmark::State& state, const scenes::Scene& scene, const std::string& name) {
  raster_gl::EglContext context;
  raster_gl::SceneRenderer renderer(scene, {});
  raster_gl::Framebuffer target(kWidth, kHeight, false, "bench target");
  const auto pose = raster_gl::CameraPose::from(scene.cameras.at(0));
  renderer.draw(target, pose);  // warm up: shader variants, first-use allocations
  glFinish();
  raster_gl::FrameStats stats;
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state) {
    stats = renderer.draw(target, pose);
    glFinish();
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  gSeconds[name].push_back(elapsed.count() / static_cast<double>(state.iterations()));
  state.counters["draws"] = stats.drawCalls;
  state.counters["stateChanges"] = stats.counters.total();
}

void BM_StreetFrameDay(benchmark::State& state) {
  runFrames(state, streetScene("default"), "day");
}
void BM_StreetFrameNight(benchmark::State& state) {
  runFrames(state, streetScene("night"), "night");
}
void BM_FullScreenPass(benchmark::State& state) {
  static const scenes::Scene quad = fullScreenQuadScene();
  runFrames(state, quad, "quad");
}

BENCHMARK(BM_StreetFrameDay)
    ->Iterations(kIterations)
    ->Repetitions(kRepetitions)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreetFrameNight)
    ->Iterations(kIterations)
    ->Repetitions(kRepetitions)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullScreenPass)
    ->Iterations(kIterations)
    ->Repetitions(kRepetitions)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the process: llvmpipe allocates per frame, and glibc returning it to
  // the OS every frame makes it much slower.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  setenv("LP_NUM_THREADS", "2", 0);
  benchmark::Initialize(&argc, argv);
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::cerr << "raster_frame_bench: " << e.what() << "\n";
    return 3;
  }
  benchmark::Shutdown();
  const double quad = median(gSeconds["quad"]);
  std::cout << "LP_NUM_THREADS=" << std::getenv("LP_NUM_THREADS") << "\n";
  for (const char* name : {"day", "night"}) {
    const double frame = median(gSeconds[name]);
    if (quad > 0 && frame > 0) {
      std::cout << name << " frame " << frame * 1e3 << " ms, full-screen pass " << quad * 1e3
                << " ms (medians): ratio " << frame / quad << "\n";
    }
  }
  return 0;
}
