// Runs a sweep: every chart's methods at every value of its parameter, each point timed (the
// median of repeated frames of an already set-up renderer) and compared with the reference.
// DIR/results.json ("truelight-sweep/1") is rewritten atomically after every point, so an
// interrupted run leaves the points measured so far readable; then sweeps/charts.py draws the
// charts and DIR/index.html.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "truelight/sweeps/config.hpp"

namespace truelight::sweeps {

struct RunOptions {
  std::filesystem::path out;
  bool progress = true;                     // progress on stderr (progress.hpp: a bar or lines)
  const std::atomic<bool>* stop = nullptr;  // set (by SIGINT, say): stop after this point
};

struct RunSummary {
  int points = 0;   // measured
  int planned = 0;  // in the configuration
  int failed = 0;   // points whose render failed (their error message is in results.json)
  bool interrupted = false;
  double seconds = 0.0;
};

// Throws EnvironmentError (no EGL) when a chart needs the rasterizer and none can be made;
// std::runtime_error when DIR cannot be written. A point that fails to render (a value the scene
// loader or a renderer refuses) is recorded with its message and the sweep goes on.
RunSummary runSweep(const SweepConfig& config, const RunOptions& options);

// Writes `results` to `file` under a temporary name and renames it into place.
void writeJsonAtomically(const std::filesystem::path& file, const nlohmann::json& results);

// Runs sweeps/charts.py on DIR/results.json: DIR/NAME.svg and .png per chart, and DIR/index.html.
// Returns the script's exit status (0: every chart written).
int writeCharts(const std::filesystem::path& dir);

// The folder of charts.py and configs/: sweeps/ in the data folder (data_dir.hpp).
std::filesystem::path sweepsSourceDir();

}  // namespace truelight::sweeps
