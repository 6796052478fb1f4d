// The comparison of one 1280x720 view (read both EXRs, compare, write the error EXR, three PNG
// previews and report.json/junit.xml/index.html) against OpenImageIO's `idiff a.exr b.exr -o
// d.exr -abs` on the same pair, timed as a subprocess in the same run. The pair: the street at
// night by the reference, and the reference with Blinn's specular standing for the raster (real
// differences on the highlights), the raster one with the raster's layers only.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include "bench_support.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/reports/compare.hpp"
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
    // Removed at exit (destroyed after `p`, whose construction completes later).
    static const struct Cleanup {
      fs::path dir;
      ~Cleanup() {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
      }
    } cleanup{out.dir};
    const scenes::Scene& scene = bench::streetScene("night");
    const int camera = scene.findCamera("close");
    rt::ReferenceSettings settings;
    const images::LayeredImage reference = rt::renderReference(scene, camera, 1280, 720, settings);
    settings.hypothesis = rt::parseHypothesis("blinn");
    const images::LayeredImage blinn = rt::renderReference(scene, camera, 1280, 720, settings);
    images::LayeredImage raster = images::layers::makeRenderImage(1280, 720);
    for (const std::string& name : raster.channelNames())
      raster.channel(name) = blinn.channel(name);
    out.raster = out.dir / "raster.exr";
    out.reference = out.dir / "reference.exr";
    images::writeExr(out.raster, raster);
    images::writeExr(out.reference, reference);
    return out;
  }();
  return p;
}

// Compares the pair and writes the error EXR, the previews and the report into `out`.
void compareAndWrite(const images::LayeredImage& raster, const images::LayeredImage& reference,
                     const fs::path& out) {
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

// Every benchmark here reports wall milliseconds and the whole process's CPU time, with fixed
// iteration counts (each run one of the repetitions Google Benchmark aggregates).
void timedRuns(benchmark::internal::Benchmark* b, int iterations) {
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->Iterations(iterations);
}
// The ratios of docs/PERFORMANCE.md: medians of 3 repetitions of 10 runs.
void medianOfTens(benchmark::internal::Benchmark* b) {
  timedRuns(b, 10);
  b->Repetitions(3)->ReportAggregatesOnly(true);
}
void fiveRuns(benchmark::internal::Benchmark* b) {
  timedRuns(b, 5);
}
void threeRuns(benchmark::internal::Benchmark* b) {
  timedRuns(b, 3);
}

void BM_TruelightCompare(benchmark::State& state) {
  const Pair& p = pair();
  for (auto _ : state) {
    const auto [raster, reference] = images::readImages(p.raster, p.reference);
    compareAndWrite(raster, reference, p.dir / "ours");
  }
}
BENCHMARK(BM_TruelightCompare)->Apply(medianOfTens);

// What `truelight check` and `gate` do after rendering: the two images are in memory (no EXR to
// read), compared, and the error EXR, the previews and the report written.
void BM_CompareAndWriteInMemory(benchmark::State& state) {
  const Pair& p = pair();
  const images::LayeredImage raster = images::readImage(p.raster);
  const images::LayeredImage reference = images::readImage(p.reference);
  for (auto _ : state) compareAndWrite(raster, reference, p.dir / "in-memory");
}
BENCHMARK(BM_CompareAndWriteInMemory)->Apply(medianOfTens);

void BM_CompareOnly(benchmark::State& state) {
  const Pair& p = pair();
  const images::LayeredImage raster = images::readImage(p.raster);
  const images::LayeredImage reference = images::readImage(p.reference);
  // The argument: TBB's threads (0: as many as it chooses).
  std::optional<tbb::global_control> limit;
  if (state.range(0) > 0) {
    limit.emplace(tbb::global_control::max_allowed_parallelism,
                  static_cast<std::size_t>(state.range(0)));
  }
  for (auto _ : state) {
    const auto c = reports::compareViews(raster, reference, reports::Thresholds{});
    benchmark::DoNotOptimize(c.stable.max);
  }
}
BENCHMARK(BM_CompareOnly)->Arg(0)->Arg(1)->Apply(medianOfTens);

void BM_WriteFilesOnly(benchmark::State& state) {
  const Pair& p = pair();
  reports::ViewResult view;
  view.name = "street-night-close";
  view.comparison = reports::compareViews(images::readImage(p.raster),
                                          images::readImage(p.reference), reports::Thresholds{});
  for (auto _ : state) {
    reports::writeViewFiles(p.dir, view);
    reports::writeReport(p.dir, {view}, reports::Thresholds{}, "bench");
  }
}
BENCHMARK(BM_WriteFilesOnly)->Apply(fiveRuns);

void BM_ReadPairOnly(benchmark::State& state) {
  const Pair& p = pair();
  for (auto _ : state) {
    const auto [raster, reference] = images::readImages(p.raster, p.reference);
    benchmark::DoNotOptimize(raster.width() + reference.width());
  }
}
BENCHMARK(BM_ReadPairOnly)->Apply(fiveRuns);

// The lossless codecs on the two kinds of EXR the tool writes: a view's error layers (24
// channels) and a reference render (29 channels), written, then read back.
const images::ExrCompression kCodecs[] = {
    images::ExrCompression::kPiz, images::ExrCompression::kZip, images::ExrCompression::kZips,
    images::ExrCompression::kRle, images::ExrCompression::kNone};
const char* const kCodecNames[] = {"piz", "zip", "zips", "rle", "none"};

const images::LayeredImage& codecImage(int which) {
  static const images::LayeredImage errors =
      reports::compareViews(images::readImage(pair().raster), images::readImage(pair().reference),
                            reports::Thresholds{})
          .layers;
  static const images::LayeredImage reference = images::readImage(pair().reference);
  return which == 0 ? errors : reference;
}

void BM_WriteExr(benchmark::State& state) {
  const auto codec = kCodecs[state.range(0)];
  const images::LayeredImage& image = codecImage(static_cast<int>(state.range(1)));
  const fs::path file = pair().dir / (std::string("codec-") + kCodecNames[state.range(0)] + ".exr");
  for (auto _ : state) images::writeExr(file, image, codec);
  state.SetLabel(std::string(kCodecNames[state.range(0)]) +
                 (state.range(1) == 0 ? " error layers " : " reference render ") +
                 std::to_string(fs::file_size(file) / 1000000) + " MB");
}
BENCHMARK(BM_WriteExr)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})->Apply(threeRuns);

void BM_ReadExr(benchmark::State& state) {
  const fs::path file = pair().dir / (std::string("codec-") + kCodecNames[state.range(0)] + ".exr");
  images::writeExr(file, codecImage(static_cast<int>(state.range(1))), kCodecs[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(images::readImage(file).width());
  state.SetLabel(std::string(kCodecNames[state.range(0)]) +
                 (state.range(1) == 0 ? " error layers" : " reference render"));
}
BENCHMARK(BM_ReadExr)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})->Apply(threeRuns);

void BM_WritePng(benchmark::State& state) {
  const images::LayeredImage& image = codecImage(0);
  for (auto _ : state) images::writePngPreview(pair().dir / "preview.png", image, "raster");
  state.SetLabel(std::to_string(fs::file_size(pair().dir / "preview.png") / 1000) + " kB");
}
BENCHMARK(BM_WritePng)->Apply(fiveRuns);

// The previous I/O path, for a ratio in the same run: OpenImageIO reading every channel
// interleaved, then copied into planes; planes copied into one interleaved buffer, then written
// by OpenImageIO with PIZ.
images::LayeredImage readThroughOiio(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  const OIIO::ImageSpec& spec = in->spec();
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<float> interleaved(pixels * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, interleaved.data());
  images::LayeredImage image(spec.width, spec.height);
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[c];
    const auto dot = name.rfind('.');
    image.addLayer(name.substr(0, dot), {name.substr(dot + 1)});
    images::Plane& plane = image.channel(name);
    for (std::size_t p = 0; p < pixels; ++p) plane[p] = interleaved[p * spec.nchannels + c];
  }
  return image;
}

void BM_ReadPairThroughOiio(benchmark::State& state) {
  const Pair& p = pair();
  for (auto _ : state) {
    benchmark::DoNotOptimize(readThroughOiio(p.raster).width() +
                             readThroughOiio(p.reference).width());
  }
}
BENCHMARK(BM_ReadPairThroughOiio)->Apply(fiveRuns);

void BM_WriteExrThroughOiio(benchmark::State& state) {
  const images::LayeredImage& image = codecImage(0);
  const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
  const std::size_t channels = image.channelNames().size();
  for (auto _ : state) {
    std::vector<float> interleaved(pixels * channels);
    for (std::size_t c = 0; c < channels; ++c) {
      const images::Plane& plane = image.channel(image.channelNames()[c]);
      for (std::size_t q = 0; q < pixels; ++q) interleaved[q * channels + c] = plane[q];
    }
    OIIO::ImageSpec spec(image.width(), image.height(), static_cast<int>(channels),
                         OIIO::TypeDesc::FLOAT);
    spec.channelnames = image.channelNames();
    spec.attribute("compression", "piz");
    auto out = OIIO::ImageOutput::create("exr");
    out->open((pair().dir / "oiio.exr").string(), spec);
    out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data());
    out->close();
  }
}
BENCHMARK(BM_WriteExrThroughOiio)->Apply(threeRuns);

void BM_Idiff(benchmark::State& state) {
  const Pair& p = pair();
  const std::string command = "idiff " + p.raster.string() + " " + p.reference.string() + " -o " +
                              (p.dir / "idiff.exr").string() + " -abs > /dev/null 2>&1";
  const auto childSeconds = [] {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
           1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  };
  const double before = childSeconds();
  for (auto _ : state) {
    // idiff exits 2 ("FAILURE") when the images differ: any exit status is a finished run.
    benchmark::DoNotOptimize(std::system(command.c_str()));
  }
  // The CPU column counts this process only: idiff's own CPU time, per run, in ms.
  state.counters["idiff_cpu_ms"] =
      1e3 * (childSeconds() - before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Idiff)->Apply(medianOfTens);

}  // namespace

int main(int argc, char** argv) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, bench::threadCount());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
