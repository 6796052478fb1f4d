#include "gate_command.hpp"

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <tuple>

#include "check_command.hpp"
#include "exit_codes.hpp"
#include "memory_budget.hpp"
#include "provenance.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/reports/report_folder.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "view_stop.hpp"

namespace truelight::apps {

namespace {

struct GateOptions {
  std::string suite, shard = "1/1", size, out, thresholds, sweep;
  GlRenderSettings gl;
  bool noDiagnosis = false;
  int diagnoseLimit = -1;
};

struct View {
  std::filesystem::path scene;
  std::string variant, camera;
};

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  const auto parse = [](std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && !s.empty();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !parse(all.substr(0, slash), k) ||
      !parse(all.substr(slash + 1), n) || n < 1 || k < 1 || k > n) {
    throw BadInput("--shard '" + text + "': expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  return {k, n};
}

// Every view of the suite, in suite order; cameras listed by the scene where the suite says all.
// A view listed twice is refused: it would be judged twice and count twice.
std::vector<View> expand(const reports::Suite& suite) {
  std::vector<View> views;
  std::map<std::tuple<std::string, std::string, std::string>, std::string> seen;
  for (std::size_t i = 0; i < suite.entries.size(); ++i) {
    const reports::SuiteEntry& e = suite.entries[i];
    const std::string at = suite.file.string() + ": /views/" + std::to_string(i);
    for (const std::string& variant : e.variants) {
      const scenes::Scene scene = scenes::loadScene(e.scene, variant);
      std::vector<std::string> cameras = e.cameras;
      if (cameras.empty()) {
        for (const scenes::Camera& c : scene.cameras) cameras.push_back(c.name);
      }
      for (std::size_t c = 0; c < cameras.size(); ++c) {
        const std::string& camera = cameras[c];
        if (scene.findCamera(camera) < 0) {
          throw BadInput(at + "/cameras/" + std::to_string(c) + ": " + e.scene.string() +
                         " has no camera '" + camera + "'");
        }
        const auto [first, isNew] = seen.emplace(
            std::make_tuple(std::filesystem::weakly_canonical(e.scene).string(), variant, camera),
            "/views/" + std::to_string(i));
        if (!isNew) {
          throw BadInput(at + ": " + e.scene.filename().string() + " " + variant + "/" + camera +
                         " is checked by " + first->second + " already");
        }
        views.push_back({e.scene, variant, camera});
      }
    }
  }
  return views;
}

// Whether a view that could not run is a verdict on the shaders under test (exit 1) rather than
// bad input (exit 2): they do not compile or link, or cannot hold the view's spots
// (docs/GRADING.md, "Interfaces"). A missing shader file or an unresolved #include stays bad
// input: the folder is not a shader set.
bool failsTheShaders(const reports::ViewResult& view) {
  return view.errorType == "shader-compile" || view.errorType == "shader-link" ||
         view.errorType == "spot-slots";
}

int runGate(const GateOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  reports::Suite suite;
  try {
    suite = reports::loadSuite(o.suite.empty() ? reports::defaultSuiteFile()
                                               : std::filesystem::path(o.suite));
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  const auto [k, n] = parseShard(o.shard);
  CheckSettings settings;
  settings.gl = o.gl;
  const std::string size = o.size.empty() ? suite.size : o.size;
  std::tie(settings.width, settings.height) = parseImageSize(size);
  checkMemoryBudget("gate --size " + size, MemoryWork::kCheck, settings.width, settings.height,
                    {o.gl.msaa, false});
  const std::filesystem::path thresholds =
      o.thresholds.empty() ? suite.thresholds : std::filesystem::path(o.thresholds);
  try {
    settings.thresholds = reports::loadThresholds(thresholds);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  settings.diagnose = !o.noDiagnosis;
  const ReportSweep sweep = readReportSweep(o.sweep);
  const std::vector<View> all = expand(suite);
  if (static_cast<std::size_t>(k) > all.size()) {
    throw BadInput("--shard " + o.shard + ": " + suite.file.string() + " has " +
                   std::to_string(all.size()) + " views, so shard " + std::to_string(k) +
                   " would check none (K must be at most " + std::to_string(all.size()) + ")");
  }
  // Made only once the first view is rendered: a failure before leaves no folder behind.
  reports::ReportFolder folder(o.out.empty() ? std::filesystem::path("truelight-gate")
                                             : std::filesystem::path(o.out));
  folder.setProvenance(runProvenance({thresholds, settings.thresholds, o.gl.shaders, suite.file}));

  std::vector<reports::ViewResult> results;
  int failures = 0, diagnosed = 0;
  // The first view that could not run (view_stop.hpp): the command ends with its error (exit 2
  // or 3) once the report is written. Where it stops every view alike (the shader set, the
  // machine), the views after it are reported with the same error, unrendered.
  std::exception_ptr stopped;
  std::optional<std::size_t> stopsAll;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % n) != k - 1) continue;
    const scenes::Scene scene = scenes::loadScene(all[i].scene, all[i].variant);
    const int camera = scene.findCamera(all[i].camera);
    settings.diagnose = !o.noDiagnosis && (o.diagnoseLimit < 0 || diagnosed < o.diagnoseLimit);
    reports::ViewResult view = viewOf(scene, camera);
    if (stopsAll) {
      const reports::ViewResult& first = results[*stopsAll];
      view.error = first.error;
      view.errorType = first.errorType;
      view.errorFile = first.errorFile;
      view.errorLog = first.errorLog;
      view.diagnosis.summary = "not run: " + view.error;
    } else {
      const std::exception_ptr error =
          runView([&] { view = checkView(scene, camera, settings); }, view);
      if (error && !stopped && !failsTheShaders(view)) stopped = error;
      if (view.errorType == "spot-slots") {
        view.error = "cannot judge: " + view.error;
        view.diagnosis.summary = view.error;
      }
    }
    addSceneProvenance(view, scene);
    folder.writeView(view);
    if (!view.error.empty()) {
      ++failures;
      std::cout << (failsTheShaders(view) ? "FAIL " : "ERROR ") << files::forTerminal(view.scene)
                << "/" << files::forTerminal(view.variant) << "/" << files::forTerminal(view.camera)
                << "  " << view.errorType << ": " << files::forTerminal(view.error) << "\n";
      // The compiler's log once, where the run goes on past it (no error message ends the run).
      if (!stopsAll && failsTheShaders(view) && !view.errorLog.empty()) {
        std::istringstream log(view.errorLog);
        for (std::string line; std::getline(log, line);) {
          std::cout << "  " << files::forTerminal(line) << "\n";
        }
      }
      if (!stopsAll && stopsEveryView(view)) stopsAll = results.size();
      results.push_back(std::move(view));
      continue;
    }
    std::cout << reports::summaryLine(view, settings.thresholds) << "\n";
    std::cout << "  reading: " << view.diagnosis.reading << "\n";
    if (!view.comparison.pass) {
      ++failures;
      diagnosed += view.diagnosis.ran ? 1 : 0;
      if (view.diagnosis.ran) std::cout << "  diagnosis: " << view.diagnosis.summary << "\n";
    }
    std::cout.flush();
    results.push_back(std::move(view));
  }
  folder.make();
  const reports::SweepSection section = copyReportSweep(sweep, folder.path());
  folder.writeReport(results, settings.thresholds,
                     "truelight gate " + suite.file.filename().string(), section);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << (failures == 0 ? "gate: PASS " : "gate: FAIL ") << results.size() - failures << "/"
            << results.size() << " views pass (shard " << k << "/" << n << ", " << seconds
            << " s); report: " << files::forTerminal((folder.path() / "index.html").string())
            << "\n";
  if (stopped) std::rethrow_exception(stopped);
  return failures == 0 ? kExitSuccess : kExitComparisonFailed;
}

}  // namespace

void addGateCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<GateOptions>();
  CLI::App* c = app.add_subcommand(
      "gate",
      "Check every scene, variant and camera of a suite (exit 0 all pass, 1 lighting wrong or "
      "the shaders fail to compile or hold a view's spots, 2 bad input, 3 cannot render)");
  c->footer(
      exitCodesFooter({kExitSuccess, kExitComparisonFailed, kExitBadInput, kExitEnvironment}));
  c->add_option("--suite", o->suite,
                "The suite file (default: tests/suite/suite.json in truelight's data folder)");
  c->add_option("--shard", o->shard, "Run the views i with i mod N == K-1 only")
      ->capture_default_str();
  c->add_option("--size", o->size, "The image size, WIDTHxHEIGHT (default: the suite's)");
  c->add_option("--out", o->out, "The folder to write the report into (default: truelight-gate)");
  c->add_option("--thresholds", o->thresholds, "The thresholds file (default: the suite's)");
  c->add_option("--sweep", o->sweep,
                "A finished `truelight sweep` folder whose charts the report shows (copied in)");
  c->add_flag("--no-diagnosis", o->noDiagnosis, "Do not render the hypotheses on failure");
  c->add_option("--diagnose-limit", o->diagnoseLimit,
                "Diagnose at most N failed views (the others are only compared; -1: all)")
      ->capture_default_str();
  addGlRenderOptions(*c, o->gl);
  c->callback([o, &run] { run = [o] { return runGate(*o); }; });
}

}  // namespace truelight::apps
