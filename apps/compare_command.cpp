#include "compare_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <utility>

#include "exit_codes.hpp"
#include "provenance.hpp"
#include "truelight/files/safe_names.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/reports/report_folder.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"

namespace truelight::apps {

namespace {

struct CompareOptions {
  std::string raster, reference, out, thresholds;
};

int runCompare(const CompareOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path thresholdsFile =
      o.thresholds.empty() ? reports::defaultSuiteFile().parent_path() / "thresholds.json"
                           : std::filesystem::path(o.thresholds);
  const reports::Thresholds thresholds = reports::loadThresholds(thresholdsFile);
  reports::ReportFolder folder(o.out);  // checked now, made once the comparison is done
  // No render here: no Embree, GL or shaders to name; the inputs are the two files.
  reports::Provenance run = toolProvenance();
  addThresholdsProvenance(run, thresholdsFile, thresholds);
  folder.setProvenance(std::move(run));
  const auto [raster, reference] = images::readImages(o.raster, o.reference);
  reports::ViewResult view;
  // No scene here: the view is named after the two files.
  view.scene = "compare";
  view.variant = std::filesystem::path(o.raster).stem().string();
  view.camera = std::filesystem::path(o.reference).stem().string();
  view.name = files::slug(view.variant) + "-vs-" + files::slug(view.camera);
  addImageProvenance(view, "raster", o.raster, raster);
  addImageProvenance(view, "reference", o.reference, reference);
  try {
    view.comparison = reports::compareViews(raster, reference, thresholds);
  } catch (const reports::BadImages& e) {
    throw images::ImageIoError(o.raster + " and " + o.reference + ": " + e.what());
  }
  view.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  folder.writeView(view);
  folder.writeReport({view}, thresholds, "truelight compare");
  std::cout << reports::summaryLine(view, thresholds) << "\n"
            << "report: "
            << files::forTerminal((std::filesystem::path(o.out) / "index.html").string()) << "\n";
  return view.comparison.pass ? kExitSuccess : kExitComparisonFailed;
}

}  // namespace

void addCompareCommand(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Compare two existing renders (raster first, reference second): error EXR, previews and "
      "the report");
  c->footer(
      exitCodesFooter({kExitSuccess, kExitComparisonFailed, kExitBadInput, kExitEnvironment}));
  c->add_option("RASTER", o->raster, "The rasterizer's render (EXR)")->required();
  c->add_option("REFERENCE", o->reference, "The reference render (EXR)")->required();
  c->add_option("--out", o->out, "The folder to write into")->required();
  c->add_option("--thresholds", o->thresholds, "The thresholds file (default: the project's)");
  c->callback([o, &run] { run = [o] { return runCompare(*o); }; });
}

}  // namespace truelight::apps
