// The comparison of one 1280x720 view (read both EXRs, compare, write the error EXR, three PNG
// previews and report.json/junit.xml/index.html) against OpenImageIO's `idiff a.exr b.exr -o
// d.exr -abs` on the same pair, timed as a subprocess in the same run. The pair: the street at
// night by the reference, and the reference with Blinn's specular standing for the raster (real
// differences on the highlights), the raster one with the raster's layers only.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "truelight/reports/compare.hpp"
#include "truelight/reports/render_layers.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace truelight;

struct Pair {
  fs::path dir, raster, reference;
};

const Pair& pair() {
  static const Pair p = [] {
    Pair out;
    out.dir = fs::temp_directory_path() / ("truelight-compare-bench-" + std::to_string(::getpid()));
    fs::create_directories(out.dir);
    const scenes::Scene scene = scenes::loadScene(
        std::string(TRUELIGHT_SOURCE_DIR) + "/scenes/street/street.json", "night");
    const int camera = scene.findCamera("close");
    rt::ReferenceSettings settings;
    const reports::LayeredImage reference = rt::renderReference(scene, camera, 1280, 720, settings);
    settings.hypothesis = rt::parseHypothesis("blinn");
    const reports::LayeredImage blinn = rt::renderReference(scene, camera, 1280, 720, settings);
    reports::LayeredImage raster = reports::layers::makeRenderImage(1280, 720);
    for (const std::string& name : raster.channelNames())
      raster.channel(name) = blinn.channel(name);
    out.raster = out.dir / "raster.exr";
    out.reference = out.dir / "reference.exr";
    reports::writeExr(out.raster, raster);
    reports::writeExr(out.reference, reference);
    return out;
  }();
  return p;
}

void BM_TruelightCompare(benchmark::State& state) {
  const Pair& p = pair();
  const fs::path out = p.dir / "ours";
  for (auto _ : state) {
    const reports::LayeredImage raster = reports::readImage(p.raster);
    const reports::LayeredImage reference = reports::readImage(p.reference);
    reports::ViewResult view;
    view.scene = "street";
    view.variant = "night";
    view.camera = "close";
    view.name = "street-night-close";
    view.comparison = reports::compareViews(raster, reference, reports::Thresholds{});
    reports::prepareOutputDir(out);
    reports::writeViewFiles(out, view);
    reports::writeReport(out, {view}, reports::Thresholds{}, "bench");
    benchmark::DoNotOptimize(view.comparison.stable.max);
  }
}
BENCHMARK(BM_TruelightCompare)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

void BM_CompareOnly(benchmark::State& state) {
  const Pair& p = pair();
  const reports::LayeredImage raster = reports::readImage(p.raster);
  const reports::LayeredImage reference = reports::readImage(p.reference);
  for (auto _ : state) {
    const auto c = reports::compareViews(raster, reference, reports::Thresholds{});
    benchmark::DoNotOptimize(c.stable.max);
  }
}
BENCHMARK(BM_CompareOnly)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

void BM_WriteFilesOnly(benchmark::State& state) {
  const Pair& p = pair();
  reports::ViewResult view;
  view.name = "street-night-close";
  view.comparison = reports::compareViews(reports::readImage(p.raster),
                                          reports::readImage(p.reference), reports::Thresholds{});
  for (auto _ : state) {
    reports::writeViewFiles(p.dir, view);
    reports::writeReport(p.dir, {view}, reports::Thresholds{}, "bench");
  }
}
BENCHMARK(BM_WriteFilesOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_ReadPairOnly(benchmark::State& state) {
  const Pair& p = pair();
  for (auto _ : state) {
    benchmark::DoNotOptimize(reports::readImage(p.raster).width() +
                             reports::readImage(p.reference).width());
  }
}
BENCHMARK(BM_ReadPairOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

void BM_Idiff(benchmark::State& state) {
  const Pair& p = pair();
  const std::string command = "idiff " + p.raster.string() + " " + p.reference.string() + " -o " +
                              (p.dir / "idiff.exr").string() + " -abs > /dev/null 2>&1";
  for (auto _ : state) {
    // idiff exits 2 ("FAILURE") when the images differ: any exit status is a finished run.
    benchmark::DoNotOptimize(std::system(command.c_str()));
  }
}
BENCHMARK(BM_Idiff)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
