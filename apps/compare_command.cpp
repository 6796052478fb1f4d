#include "compare_command.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

#include "compare_inputs.hpp"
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
  std::string layer, rasterLayer, referenceLayer, encoding = "linear";
};

int runCompare(const CompareOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path thresholdsFile =
      o.thresholds.empty() ? reports::defaultSuiteFile().parent_path() / "thresholds.json"
                           : std::filesystem::path(o.thresholds);
  reports::Thresholds thresholds = reports::loadThresholds(thresholdsFile);
  reports::ReportFolder folder(o.out);  // checked now, made once the comparison is done
  // No render here: no Embree, GL or shaders to name; the inputs are the two files.
  reports::Provenance run = toolProvenance();
  addThresholdsProvenance(run, thresholdsFile, thresholds);
  const InputEncoding encoding =
      o.encoding == "srgb" ? InputEncoding::kSrgb : InputEncoding::kLinear;
  const CompareInput rasterInput =
      readCompareInput(o.raster, o.rasterLayer.empty() ? o.layer : o.rasterLayer, encoding);
  const CompareInput referenceInput = readCompareInput(
      o.reference, o.referenceLayer.empty() ? o.layer : o.referenceLayer, encoding);
  const images::LayeredImage& raster = rasterInput.image;
  const images::LayeredImage& reference = referenceInput.image;
  // An integer file cannot hold the colour closer than half its step: that much more is allowed
  // (8 bits: 1.96e-3, more than the stable threshold itself).
  const double quantization = rasterInput.quantization + referenceInput.quantization;
  if (quantization > 0.0) {
    thresholds.stableMaxError += quantization;
    thresholds.unstableTolerance += quantization;
    std::cerr << "truelight: note: the thresholds allow " << quantization
              << " more for the integer channels of the inputs (half a step of each)\n";
    std::ostringstream text;
    text << std::setprecision(17) << quantization;
    run.set("thresholds.quantization", text.str());
  }
  folder.setProvenance(std::move(run));
  reports::ViewResult view;
  // No scene here: the view is named after the two files.
  view.scene = "compare";
  view.variant = std::filesystem::path(o.raster).stem().string();
  view.camera = std::filesystem::path(o.reference).stem().string();
  view.name = files::slug(view.variant) + "-vs-" + files::slug(view.camera);
  addImageProvenance(view, "raster", o.raster, raster);
  addImageProvenance(view, "reference", o.reference, reference);
  view.provenance.set("raster.read", rasterInput.description);
  view.provenance.set("reference.read", referenceInput.description);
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
  c->add_option("RASTER", o->raster,
                "The rasterizer's image: truelight's render (EXR), any EXR, or a PNG, JPEG or BMP "
                "(a screenshot of your own program at the same camera and size)")
      ->required();
  c->add_option("REFERENCE", o->reference,
                "The reference (`truelight render --renderer rt`: its mask and colour range are "
                "used), or any image as above")
      ->required();
  c->add_option("--layer", o->layer,
                "The EXR layer to compare in both (default: color where there is one, else the "
                "default layer)");
  c->add_option("--raster-layer", o->rasterLayer, "The layer of RASTER (overrides --layer)");
  c->add_option("--reference-layer", o->referenceLayer,
                "The layer of REFERENCE (overrides --layer)");
  c->add_option("--encoding", o->encoding,
                "How PNG, JPEG and BMP values are read: linear (as stored: the course's "
                "framebuffer) or srgb (decoded)")
      ->check(CLI::IsMember({"linear", "srgb"}))
      ->capture_default_str();
  c->add_option("--out", o->out, "The folder to write into")->required();
  c->add_option("--thresholds", o->thresholds, "The thresholds file (default: the project's)");
  c->callback([o, &run] { run = [o] { return runCompare(*o); }; });
}

}  // namespace truelight::apps
