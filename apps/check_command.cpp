#include "check_command.hpp"

#include <malloc.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <optional>

#include "exit_codes.hpp"
#include "memory_budget.hpp"
#include "provenance.hpp"
#include "reading_search.hpp"
#include "render_rt.hpp"
#include "soak.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/raster_gl/render_time_limit.hpp"
#include "truelight/reports/report_folder.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"
#include "truelight/rt_reference/hypothesis.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "view_stop.hpp"

namespace truelight::apps {

namespace {

// The hypotheses worth rendering for a scene: every one rt_reference knows, with cel-levels-N
// written for the neighbouring band counts. Not blinn: Blinn is a reading (the search renders it).
std::vector<std::string> hypothesesToTry() {
  std::vector<std::string> out;
  for (const std::string& name : rt::hypothesisNames()) {
    if (name == "none" || name == "blinn") continue;
    if (name.find("-N") != std::string::npos) {
      for (const int n : {2, 3, 5, 8})
        out.push_back(name.substr(0, name.size() - 1) + std::to_string(n));
      continue;
    }
    out.push_back(name);
  }
  return out;
}

struct CheckOptions {
  std::string scene, variant = "default", camera, size = "640x360", out, thresholds, sweep;
  GlRenderSettings gl;
  bool noDiagnosis = false;
  int soak = 0;  // --soak N: the view checked N times in one process (soak.hpp)
};

int findCamera(const scenes::Scene& scene, const std::string& name, const std::string& file) {
  if (name.empty()) return 0;
  const int index = scene.findCamera(name);
  if (index < 0) {
    std::string names;
    for (const scenes::Camera& c : scene.cameras) names += " " + c.name;
    throw BadInput(file + ": no camera '" + name + "' (cameras:" + names + ")");
  }
  return index;
}

int runCheck(const CheckOptions& o) {
  CheckSettings settings;
  settings.gl = o.gl;
  std::tie(settings.width, settings.height) = parseImageSize(o.size);
  checkMemoryBudget("check --size " + o.size, MemoryWork::kCheck, settings.width, settings.height,
                    {o.gl.msaa, false});
  const std::filesystem::path thresholds =
      o.thresholds.empty() ? reports::defaultSuiteFile().parent_path() / "thresholds.json"
                           : std::filesystem::path(o.thresholds);
  settings.thresholds = reports::loadThresholds(thresholds);
  settings.diagnose = !o.noDiagnosis;
  const ReportSweep sweep = readReportSweep(o.sweep);
  const scenes::Scene scene = scenes::loadScene(o.scene, o.variant);
  const int camera = findCamera(scene, o.camera, o.scene);
  const reports::Provenance provenance =
      runProvenance({thresholds, settings.thresholds, o.gl.shaders, {}});
  // Made only once the view is rendered: a failure before leaves no folder behind. A view whose
  // shaders do not compile, or that this machine cannot render, is still reported (view_stop.hpp)
  // before its error ends the command (exit 2 or 3).
  const auto checkOnce = [&] {
    reports::ReportFolder folder(o.out);
    folder.setProvenance(provenance);
    reports::ViewResult view = viewOf(scene, camera);
    const std::exception_ptr stopped =
        runView([&] { view = checkView(scene, camera, settings); }, view);
    addSceneProvenance(view, scene);
    folder.writeView(view);
    folder.writeReport({view}, settings.thresholds, "truelight check " + scene.name,
                       copyReportSweep(sweep, folder.path()));
    if (stopped) std::rethrow_exception(stopped);
    return view;
  };
  if (o.soak > 0) return runSoak(o.soak, [&] { checkOnce(); });
  const reports::ViewResult view = checkOnce();
  std::cout << reports::summaryLine(view, settings.thresholds) << "\n";
  std::cout << "  reading: " << view.diagnosis.reading << "\n";
  if (!view.comparison.pass) std::cout << "  diagnosis: " << view.diagnosis.summary << "\n";
  std::cout << "report: "
            << files::forTerminal((std::filesystem::path(o.out) / "index.html").string()) << "\n";
  return view.comparison.pass ? kExitSuccess : kExitComparisonFailed;
}

}  // namespace

ReportSweep readReportSweep(const std::string& dir) {
  if (dir.empty()) return {};
  try {
    return {dir, sweeps::readSweepSection(dir)};
  } catch (const sweeps::SweepDirError& e) {
    throw BadInput("--sweep: " + std::string(e.what()));
  }
}

reports::SweepSection copyReportSweep(const ReportSweep& sweep,
                                      const std::filesystem::path& reportDir) {
  if (sweep.section.charts.empty()) return {};
  return sweeps::copySweepSection(sweep.section, sweep.dir, reportDir);
}

reports::ViewResult viewOf(const scenes::Scene& scene, int camera) {
  reports::ViewResult view;
  view.scene = scene.name;
  view.variant = scene.variant;
  view.camera = scene.cameras[camera].name;
  view.name = reports::viewStem(view.scene, view.variant, view.camera);
  for (const auto& object : scene.objects) view.objectNames.push_back(object.name);
  return view;
}

reports::ViewResult checkView(const scenes::Scene& scene, int camera,
                              const CheckSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  // A view's planes (about 200 of 0.9 MB at 640x360, the readings layers included: below the
  // size PlaneAllocator maps itself) taken from the heap again for the next view. renderWithGl's
  // M_TRIM_THRESHOLD turns glibc's dynamic mmap threshold off, and at its default (128 KB) every
  // plane was mapped, zeroed by the kernel and unmapped again.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  RenderRequest request;
  request.scene = scene;
  request.camera = camera;
  request.width = settings.width;
  request.height = settings.height;
  const ReferenceSource renderReference = [&](const rt::ReferenceSettings& rt) {
    return settings.reference ? settings.reference(request, rt) : renderReferenceUnder(request, rt);
  };
  reports::ViewResult view = viewOf(scene, camera);
  std::optional<images::LayeredImage> rendered;
  try {
    rendered.emplace(renderWithGl(request, settings.gl));
  } catch (const raster_gl::RenderFailed& e) {
    // The shaders never finished (or crashed the driver): the view fails, a gate goes on.
    view.error = e.what();
    view.diagnosis.summary = e.what();
    std::cerr << "truelight: " << view.name << ": " << e.what() << "\n";
    view.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return view;
  }
  const images::LayeredImage& raster = *rendered;
  for (const auto& [name, value] : raster.attributes()) view.provenance.set(name, value);
  // Every accepted reading of the statement's open points passes (docs/READINGS.md): judged
  // under the one the raster follows, or, where none matches, under the nearest family.
  ReadingSearch search = searchReadings(raster, renderReference, settings.thresholds);
  view.comparison =
      reports::compareViews(raster, search.reference, settings.thresholds, search.view);
  if (!view.comparison.pass && settings.diagnose) {
    // The known mistakes, each under the nearest reading (reading_search.hpp).
    view.diagnosis = diagnoseUnderReadings(raster, renderReference, settings.thresholds,
                                           hypothesesToTry(), search, view.comparison);
  }
  view.diagnosis.specularModel = search.specularModel;
  view.diagnosis.reading = search.description;
  if (view.comparison.pass) {
    view.diagnosis.summary = "passes under the accepted reading: " + search.description;
  } else if (view.diagnosis.ran) {
    view.diagnosis.summary += " Reading: " + search.description + ".";
  }
  view.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return view;
}

void addCheckCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* c = app.add_subcommand(
      "check",
      "Render one view with the rasterizer and the reference, compare them and diagnose a "
      "failure (exit 0 pass, 1 lighting wrong)");
  c->footer(
      exitCodesFooter({kExitSuccess, kExitComparisonFailed, kExitBadInput, kExitEnvironment}));
  c->add_option("SCENE", o->scene, "The scene file (JSON)")->required();
  c->add_option("--variant", o->variant, "The variant (default, night, ...)")
      ->capture_default_str();
  c->add_option("--camera", o->camera, "A camera of the scene (default: its first)");
  c->add_option("--size", o->size, "The image size, WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--out", o->out, "The folder to write the report into")->required();
  c->add_option("--thresholds", o->thresholds, "The thresholds file (default: the project's)");
  c->add_option("--sweep", o->sweep,
                "A finished `truelight sweep` folder whose charts the report shows (copied in)");
  c->add_flag("--no-diagnosis", o->noDiagnosis, "Do not render the hypotheses on failure");
  c->add_option("--soak", o->soak,
                "For tests: check the view N times in one process and report the growth of its "
                "memory per iteration")
      ->check(CLI::Range(1, 100000))
      ->group("");
  addGlRenderOptions(*c, o->gl);
  c->callback([o, &run] { run = [o] { return runCheck(*o); }; });
}

}  // namespace truelight::apps
