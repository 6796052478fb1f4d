// The report of a comparison run: per view one multi-layer error EXR and PNG previews, and for
// the whole run report.json (schema "truelight-report/2"), junit.xml (one test case per scene and
// view) and index.html (self-contained: opens from disk, images linked by relative paths).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "truelight/reports/compare.hpp"
#include "truelight/reports/diagnosis.hpp"

namespace truelight::reports {

inline constexpr const char* kReportSchema = "truelight-report/2";

struct ViewResult {
  std::string scene, variant, camera;
  std::string name;  // file stem: scene-variant-camera
  ViewComparison comparison;
  Diagnosis diagnosis;
  std::vector<std::string> objectNames;  // by object id, where known
  double seconds = 0.0;                  // render and compare time
  // Written by writeViewFiles, relative to the report folder.
  std::string exrFile, rasterPng, referencePng, heatPng;
};

// A finished sweep's charts shown in index.html under "Speed and accuracy / Stability" (`check`
// and `gate --sweep DIR`; sweeps/report_section.hpp reads and copies them).
struct SweepChart {
  std::string name, kind, title;  // kind: "speed-accuracy" or "stability"
  std::string sentence;           // what the chart shows, one sentence
  std::string png, svg;           // relative to the report folder
};

struct SweepSection {
  std::string summary;  // charts, points, configuration, date, rasterizer
  std::string results;  // results.json, relative to the report folder
  std::vector<SweepChart> charts;
};

// Writes DIR/NAME.exr (every error layer) and DIR/NAME-{raster,reference,heat}.png, each under a
// temporary name then renamed, and fills the file names of `view`.
void writeViewFiles(const std::filesystem::path& dir, ViewResult& view);

// Writes report.json, junit.xml and index.html into dir (temporary names, then renames);
// index.html ends with the sweep's charts where `sweep` has any.
void writeReport(const std::filesystem::path& dir, const std::vector<ViewResult>& views,
                 const Thresholds& thresholds, const std::string& title,
                 const SweepSection& sweep = {});

// A line per view for the terminal: PASS/FAIL, the name, the stable max error and its margin, the
// unstable fraction over tolerance.
std::string summaryLine(const ViewResult& view, const Thresholds& thresholds);

// Creates dir if needed and checks it can be written (a probe file); throws images::ImageIoError
// naming the folder otherwise.
void prepareOutputDir(const std::filesystem::path& dir);

}  // namespace truelight::reports
