// `truelight check SCENE [--variant V] [--camera C] [--shaders DIR] [--size WxH] --out DIR`:
// renders one view with the rasterizer and the reference, compares them, diagnoses a failure and
// writes the report. Exit 0 pass, 1 lighting wrong. checkView is what the gate runs per view.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "render_gl.hpp"
#include "truelight/reports/report.hpp"

namespace truelight::apps {

struct CheckSettings {
  GlRenderSettings gl;
  int width = 640, height = 360;
  reports::Thresholds thresholds;
  bool diagnose = true;  // render the hypotheses when the view fails
};

// Renders, compares and (on failure) diagnoses one view, and writes its files into outDir.
reports::ViewResult checkView(const scenes::Scene& scene, int camera, const CheckSettings& settings,
                              const std::filesystem::path& outDir);

void addCheckCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
