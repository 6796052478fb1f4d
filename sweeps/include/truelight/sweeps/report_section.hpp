// A finished sweep shown in the check/gate report (`truelight check|gate --sweep DIR`): its
// charts and their sentences, read from DIR/charts.json (written last by charts.py) and
// DIR/results.json, then copied into the report folder so that index.html stays self-contained.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "truelight/reports/report.hpp"

namespace truelight::sweeps {

inline constexpr const char* kChartsFormat = "truelight-sweep-charts/1";

// DIR holds no readable sweep; the message names the file and the problem.
class SweepDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads and checks DIR: results.json ("truelight-sweep/1"), charts.json naming the same charts
// and points, and every chart's PNG and SVG. The section's paths are relative to DIR. Throws
// SweepDirError.
reports::SweepSection readSweepSection(const std::filesystem::path& dir);

// Copies results.json and every chart of `section` (read from `dir`) into reportDir/subdir, each
// under a temporary name then renamed, and returns the section with paths relative to reportDir.
// Throws std::runtime_error naming the file that cannot be copied.
reports::SweepSection copySweepSection(const reports::SweepSection& section,
                                       const std::filesystem::path& dir,
                                       const std::filesystem::path& reportDir,
                                       const std::string& subdir = "sweep");

}  // namespace truelight::sweeps
