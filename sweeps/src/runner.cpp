#include "truelight/sweeps/runner.hpp"

#include <epoxy/gl.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "truelight/data_dir/data_dir.hpp"
#include "truelight/files/atomic_file.hpp"
#include "truelight/files/interrupt_cleanup.hpp"
#include "truelight/files/strict_json.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/scene_renderer.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "truelight/reports/compare.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "truelight/sweeps/image_error.hpp"

#include "progress.hpp"

namespace truelight::sweeps {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Timed {
  images::LayeredImage image{1, 1};
  std::vector<double> ms;
};

json timeStats(std::vector<double> ms, const char* what) {
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  const double median = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
  return {{"median_ms", median}, {"min_ms", ms.front()}, {"max_ms", ms.back()},
          {"repeats", n},        {"timed", what},        {"samples_ms", ms}};
}

// The headless context, made at the first rasterizer point only (a sweep of the reference alone
// runs without EGL).
class GlSession {
 public:
  raster_gl::EglContext& context() {
    if (!context_) {
      // llvmpipe allocates per frame; glibc handing that memory back each time is slow.
      mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
      context_ = std::make_unique<raster_gl::EglContext>();
    }
    return *context_;
  }
  std::string description() { return context_ ? context_->description() : std::string(); }

 private:
  std::unique_ptr<raster_gl::EglContext> context_;
};

// The frame of a set-up renderer: draw, then glFinish so that the GPU's work is inside the time;
// one frame first, untimed (shader compilation and first-use allocations are not the frame).
Timed renderGl(const scenes::Scene& scene, int camera, int width, int height, const Method& method,
               bool cel, int repeats, GlSession& session) {
  session.context();
  raster_gl::RendererOptions options;
  if (!method.shaders.empty()) options.shaderDir = method.shaders;
  options.cel = cel;
  options.fault = method.fault;
  raster_gl::SceneRenderer renderer(scene, options);
  raster_gl::Framebuffer target(width, height, method.msaa, "sweep target");
  const raster_gl::CameraPose pose = raster_gl::CameraPose::from(scene.cameras[camera]);
  renderer.draw(target, pose);
  glFinish();
  Timed timed;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    renderer.draw(target, pose);
    glFinish();
    timed.ms.push_back(millisecondsSince(start));
  }
  timed.image = raster_gl::readRenderLayers(target);
  return timed;
}

rt::ReferenceSettings referenceSettings(int samplesPerAxis, const std::string& hypothesis,
                                        bool cel) {
  rt::ReferenceSettings settings;
  settings.samplesPerAxis = samplesPerAxis;
  settings.hypothesis = rt::parseHypothesis(hypothesis);
  if (!cel) settings.celLevels = 0;
  return settings;
}

// The reference's frame, as the rasterizer's: its Embree scenes built and one frame rendered
// first, untimed; the timed frames are rendered into that frame's image, as GL's into its
// framebuffer.
Timed renderRt(const scenes::Scene& scene, int camera, int width, int height,
               const rt::ReferenceSettings& settings, int repeats) {
  const rt::ReferenceRenderer renderer(scene, settings);
  Timed timed;
  timed.image = renderer.render(camera, width, height);
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    renderer.render(camera, width, height, timed.image);
    timed.ms.push_back(millisecondsSince(start));
  }
  return timed;
}

long long triangleCount(const scenes::Scene& scene) {
  long long count = 0;
  for (const scenes::Object& object : scene.objects) {
    if (object.mesh != scenes::kNoIndex) {
      count += static_cast<long long>(scene.meshes[object.mesh].triangleCount());
    }
  }
  return count;
}

json readJsonFile(const std::filesystem::path& file) {
  try {
    return files::parseStrictJson(files::readBoundedFile(file, std::size_t{64} << 20, "the scene"),
                                  file.string());
  } catch (const files::InputFileError& e) {
    throw ConfigError(e.what());
  }
}

int findCamera(const scenes::Scene& scene, const Chart& chart) {
  if (chart.camera.empty()) return 0;
  const int index = scene.findCamera(chart.camera);
  if (index < 0) {
    throw ConfigError(chart.scene.string() + ": no camera '" + chart.camera + "' (chart " +
                      chart.name + ")");
  }
  return index;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  std::ostringstream text;
  text << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return text.str();
}

// The point judged as the gate judges a view (reports::compareViews against the plain
// reference: its colour, mask and LOD range), with the measured image's best colour in place of
// its colour (a supersampled reference method is judged by what it would hand in).
json gateStats(const images::LayeredImage& measured, const images::LayeredImage& reference,
               const reports::Thresholds& thresholds) {
  const std::string layer = bestColorLayer(measured);
  const images::LayeredImage* judged = &measured;
  images::LayeredImage copy{1, 1};
  if (layer != images::layers::kColor) {
    copy = measured;
    for (const char* c : {".R", ".G", ".B", ".A"}) {
      copy.channel(std::string(images::layers::kColor) + c) = measured.channel(layer + c);
    }
    judged = &copy;
  }
  const reports::ViewComparison c = reports::compareViews(*judged, reference, thresholds);
  return {{"pass", c.pass},
          {"stableMax", c.stable.max},
          {"stableMaxPixel", {c.stable.maxX, c.stable.maxY}},
          {"stablePixels", c.stable.pixels},
          {"unstableFraction", c.unstable.fractionOver},
          {"unstablePixels", c.unstable.pixels},
          {"unstableMax", c.unstable.max}};
}

json describeThreshold(const Chart& chart, const reports::Thresholds& t) {
  if (chart.metric != "gate") return {{"metric", chart.metric}, {"value", chart.threshold}};
  return {{"metric", "gate"},
          {"value", nullptr},
          {"stableMaxError", t.stableMaxError},
          {"unstableTolerance", t.unstableTolerance},
          {"unstableMaxFraction", t.unstableMaxFraction}};
}

json describeChart(const Chart& chart, const reports::Thresholds& thresholds) {
  json methods = json::array();
  for (const Method& m : chart.methods) {
    json method = {{"name", m.name}, {"renderer", m.renderer}};
    if (m.renderer == "gl") {
      method["shaders"] = m.shaders.empty() ? "raster_gl/shaders" : m.shaders.string();
      method["msaa"] = m.msaa;
      method["fault"] = m.fault;
    } else {
      method["spp"] = m.samplesPerAxis;
      method["hypothesis"] = m.hypothesis;
    }
    methods.push_back(method);
  }
  json parameter = nullptr;
  if (!chart.parameter.name.empty()) {
    parameter = {{"name", chart.parameter.name},
                 {"unit", chart.parameter.unit},
                 {"values", chart.parameter.values},
                 {"log", chart.parameter.log},
                 {"size", chart.parameter.size}};
    if (chart.parameter.referenceAt) parameter["referenceAt"] = *chart.parameter.referenceAt;
  }
  return {{"name", chart.name},
          {"kind", chartKindName(chart.kind)},
          {"title", chart.title},
          {"sentence", chart.sentence},
          {"scene", chart.scene.string()},
          {"variant", chart.variant},
          {"camera", chart.camera},
          {"size", {chart.width, chart.height}},
          {"cel", chart.cel},
          {"patch", chart.patch},
          {"reference", {{"spp", chart.referenceSamplesPerAxis}}},
          {"threshold", describeThreshold(chart, thresholds)},
          {"parameter", parameter},
          {"methods", methods}};
}

struct ChartRun {
  const Chart& chart;
  json document;  // the scene file, unpatched
  std::map<std::string, Timed> references;
};

// The index of referenceAt among the values (0 with a template patch: any index will do).
std::size_t referenceIndex(const Parameter& parameter) {
  const auto at =
      std::find(parameter.values.begin(), parameter.values.end(), *parameter.referenceAt);
  if (at != parameter.values.end()) return static_cast<std::size_t>(at - parameter.values.begin());
  if (!parameter.patches.empty()) {
    throw ConfigError("parameter " + parameter.name + ": referenceAt must be one of the values");
  }
  return 0;
}

std::string formatValue(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

}  // namespace

std::filesystem::path sweepsSourceDir() {
  return data_dir::dataDir() / "sweeps";
}

void writeJsonAtomically(const std::filesystem::path& file, const json& results) {
  files::writeFileAtomically(file,
                             results.dump(1, ' ', false, json::error_handler_t::replace) + "\n");
}

RunSummary runSweep(const SweepConfig& config, const RunOptions& options) {
  const auto started = Clock::now();
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) throw std::runtime_error(options.out.string() + ": cannot create: " + ec.message());
  const std::filesystem::path resultsFile = options.out / "results.json";

  RunSummary summary;
  for (const Chart& chart : config.charts) {
    const std::size_t values = chart.parameter.name.empty() ? 1 : chart.parameter.values.size();
    summary.planned += static_cast<int>(values * chart.methods.size());
  }

  json results = {{"format", kResultsFormat},
                  {"config", config.file.string()},
                  {"started", utcNow()},
                  {"complete", false},
                  {"gl", ""},
                  {"thresholds",
                   {{"file", config.thresholdsFile.string()},
                    {"stableMaxError", config.thresholds.stableMaxError},
                    {"unstableTolerance", config.thresholds.unstableTolerance},
                    {"unstableMaxFraction", config.thresholds.unstableMaxFraction}}},
                  {"charts", json::array()},
                  {"points", json::array()}};
  for (const Chart& chart : config.charts)
    results["charts"].push_back(describeChart(chart, config.thresholds));
  writeJsonAtomically(resultsFile, results);

  GlSession gl;
  Progress progress(summary.planned, Progress::styleForStderr(options.progress), std::cerr);
  const auto stopping = [&] { return options.stop && options.stop->load(); };

  for (const Chart& chart : config.charts) {
    ChartRun run{chart, readJsonFile(chart.scene), {}};
    const Parameter& parameter = chart.parameter;
    const std::size_t values = parameter.name.empty() ? 1 : parameter.values.size();
    for (std::size_t vi = 0; vi < values && !stopping(); ++vi) {
      const double value = parameter.name.empty() ? 0.0 : parameter.values[vi];
      int width = chart.width, height = chart.height;
      if (parameter.size) {
        width = static_cast<int>(value);
        height = std::max(1, static_cast<int>(std::lround(value * chart.height / chart.width)));
      }
      const json valuePatch = parameter.name.empty() ? json() : patchFor(parameter, vi, value);
      // The reference's value: referenceAt's where given (its own patch), else this point's.
      json referencePatch = valuePatch;
      std::string referenceKey = std::to_string(vi);
      if (parameter.referenceAt && !parameter.size) {
        referencePatch = patchFor(parameter, referenceIndex(parameter), *parameter.referenceAt);
        referenceKey = "at";
      } else {
        run.references.clear();  // each value has its own references
      }
      for (const Method& method : chart.methods) {
        if (stopping()) break;
        const std::string label =
            chart.name + ": " + method.name +
            (parameter.name.empty() ? "" : " @ " + parameter.name + " " + formatValue(value));
        progress.show(summary.points + summary.failed, label);
        json point = {{"chart", chart.name},
                      {"method", method.name},
                      {"renderer", method.renderer},
                      {"parameter", parameter.name.empty() ? json() : json(value)},
                      {"size", {width, height}}};
        try {
          const scenes::Scene scene = scenes::loadSceneFromString(
              applyPatches(run.document, {chart.patch, valuePatch, method.patch}).dump(),
              chart.scene, chart.variant);
          const int camera = findCamera(scene, chart);
          point["triangles"] = triangleCount(scene);

          const std::string key = referenceKey + "|" + method.patch.dump();
          auto reference = run.references.find(key);
          if (reference == run.references.end()) {
            const scenes::Scene referenceScene =
                referenceKey == std::to_string(vi)
                    ? scene
                    : scenes::loadSceneFromString(
                          applyPatches(run.document, {chart.patch, referencePatch, method.patch})
                              .dump(),
                          chart.scene, chart.variant);
            Timed timed =
                renderRt(referenceScene, findCamera(referenceScene, chart), width, height,
                         referenceSettings(chart.referenceSamplesPerAxis, "none", chart.cel),
                         0);  // its image only: no timed frame
            reference = run.references.emplace(key, std::move(timed)).first;
          }

          const int repeats = method.repeats > 0 ? method.repeats : chart.repeats;
          Timed measured =
              method.renderer == "gl"
                  ? renderGl(scene, camera, width, height, method, chart.cel, repeats, gl)
                  : renderRt(scene, camera, width, height,
                             referenceSettings(method.samplesPerAxis, method.hypothesis, chart.cel),
                             repeats);
          const ImageError error =
              imageError(measured.image, bestColorLayer(measured.image), reference->second.image,
                         bestColorLayer(reference->second.image));
          point["time"] = timeStats(measured.ms, "frame");
          point["error"] = {
              {"rms", error.rms}, {"p99", error.p99}, {"max", error.max}, {"pixels", error.pixels}};
          point["gate"] = gateStats(measured.image, reference->second.image, config.thresholds);
          ++summary.points;
        } catch (const EnvironmentError&) {
          progress.abandon();
          throw;
        } catch (const ConfigError&) {
          // The configuration itself is wrong (a camera the scene lacks): exit 2, not a point.
          progress.abandon();
          throw;
        } catch (const raster_gl::ShaderError& e) {
          // A method's shaders do not compile or link: bad input, exit 2 (the sweep's folder is
          // left as it was), not a point that failed.
          progress.abandon();
          throw ConfigError(config.file.string() + ": chart " + chart.name + ", method " +
                            method.name + ": " + e.what());
        } catch (const raster_gl::BlockLayoutError& e) {
          progress.abandon();
          throw ConfigError(config.file.string() + ": chart " + chart.name + ", method " +
                            method.name + ": " + e.what());
        } catch (const std::exception& e) {
          point["failure"] = e.what();
          ++summary.failed;
        }
        if (results["gl"].get<std::string>().empty()) results["gl"] = gl.description();
        results["points"].push_back(point);
        writeJsonAtomically(resultsFile, results);
      }
    }
    if (stopping()) break;
  }
  progress.finish(summary.points + summary.failed, stopping() ? "interrupted" : "done");
  summary.interrupted = stopping();
  summary.seconds = millisecondsSince(started) / 1000.0;
  results["complete"] = !summary.interrupted;
  results["seconds"] = summary.seconds;
  writeJsonAtomically(resultsFile, results);
  return summary;
}

int writeCharts(const std::filesystem::path& dir) {
  const std::filesystem::path script = sweepsSourceDir() / "charts.py";
  // Debian's python3-matplotlib is installed for the system's interpreter, which a pyenv or a
  // virtual environment earlier on PATH may hide; TRUELIGHT_PYTHON chooses another.
  const char* chosen = std::getenv("TRUELIGHT_PYTHON");
  std::string python = chosen && *chosen ? chosen : "/usr/bin/python3";
  if (python.find('/') == std::string::npos || !std::filesystem::exists(python)) {
    // A bare name (or no /usr/bin/python3): looked up on PATH, as a shell would.
    const std::string name = python.find('/') == std::string::npos ? python : "python3";
    python.clear();
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string d; std::getline(dirs, d, ':');) {
      if (!d.empty() && access((std::filesystem::path(d) / name).c_str(), X_OK) == 0) {
        python = (std::filesystem::path(d) / name).string();
        break;
      }
    }
    if (python.empty()) return 127;
  }
  // Started without a shell, its signals unblocked, and ended by the interrupt cleanup.
  const pid_t child = files::startChildProcess(
      {python, script.string(), (dir / "results.json").string(), dir.string()});
  const int status = files::waitChildProcess(child);
  return WIFEXITED(status) ? WEXITSTATUS(status)
                           : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace truelight::sweeps
