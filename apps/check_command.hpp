// `truelight check SCENE [--variant V] [--camera C] [--shaders DIR] [--size WxH] [--sweep SWEEP]
// --out DIR`: renders one view with the rasterizer and the reference, compares them, diagnoses a
// failure and writes the report (with a finished sweep's charts where --sweep names one). Exit 0
// pass, 1 lighting wrong. checkView is what the gate runs per view.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "render_gl.hpp"
#include "render_rt.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/sweeps/report_section.hpp"

namespace truelight::apps {

struct CheckSettings {
  GlRenderSettings gl;
  int width = 640, height = 360;
  reports::Thresholds thresholds;
  bool diagnose = true;  // render the hypotheses when the view fails
  // Where every reference render comes from (empty: renderReferenceUnder); `grade` hands its
  // cache here.
  std::function<images::LayeredImage(const RenderRequest&, const rt::ReferenceSettings&)> reference;
};

// The view's names (scene, variant, camera, its file stem) and its objects', nothing judged yet.
reports::ViewResult viewOf(const scenes::Scene& scene, int camera);

// Renders, compares and (on failure) diagnoses one view; its name is its file stem
// (reports::viewStem). Writes nothing: reports::ReportFolder::writeView does.
reports::ViewResult checkView(const scenes::Scene& scene, int camera,
                              const CheckSettings& settings);

// The report's sweep section for --sweep DIR: none for an empty DIR; throws BadInput when DIR
// holds no readable sweep (checked before anything is rendered or written).
struct ReportSweep {
  std::filesystem::path dir;
  reports::SweepSection section;
};
ReportSweep readReportSweep(const std::string& dir);

// Copies the sweep's files into the report folder (a no-op without one); the section to write.
reports::SweepSection copyReportSweep(const ReportSweep& sweep,
                                      const std::filesystem::path& reportDir);

void addCheckCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
