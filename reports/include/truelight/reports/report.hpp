// The report of a comparison run: per view one multi-layer error EXR and PNG previews, and for
// the whole run report.json (schema "truelight-report/3"), junit.xml (junit.hpp: one test case per
// view) and index.html (self-contained: opens from disk, images linked by relative paths).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "truelight/reports/compare.hpp"
#include "truelight/reports/diagnosis.hpp"
#include "truelight/reports/provenance.hpp"

namespace truelight::reports {

inline constexpr const char* kReportSchema = "truelight-report/3";

struct ViewResult {
  std::string scene, variant, camera;
  // The file stem: viewStem(scene, variant, camera), with "-2"... where another view of the same
  // folder has it (ReportFolder); a files::isSafeStem, never a path.
  std::string name;
  ViewComparison comparison;
  Diagnosis diagnosis;
  std::vector<std::string> objectNames;  // by object id, where known
  double seconds = 0.0;                  // render and compare time
  // Why the view could not be judged (its shaders do not compile, its render failed or timed
  // out, this machine cannot render: no comparison ran); empty where it was. junit.xml counts
  // such a view as an error, not a failure, of type errorType; errorFile is the file at fault
  // where one is (a shader), errorLog what the compiler or the driver said (junit.xml's
  // system-out). docs/REPORTS.md lists the types.
  std::string error;
  std::string errorType = "render-failed";
  std::string errorFile, errorLog;
  // What this view was made from: scene.file, scene.sha256, and the GL strings of its render
  // (gl.vendor, gl.renderer, gl.version); the run's own provenance is writeReport's.
  Provenance provenance;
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

// The file stem of a view: files::slug of each name, joined by '-' (docs/SECURITY.md).
std::string viewStem(const std::string& scene, const std::string& variant,
                     const std::string& camera);

// Writes DIR/NAME.exr (every error layer; `run`'s and the view's provenance as string header
// attributes) and DIR/NAME-{raster,reference,heat}.png, each through a files::AtomicFile, and
// fills the file names of `view`. NAME is view.name, which must be a file stem
// (files::isSafeStem; std::invalid_argument otherwise).
void writeViewFiles(const std::filesystem::path& dir, ViewResult& view, const Provenance& run = {});

// Writes report.json, junit.xml and index.html into dir (each through a files::AtomicFile);
// index.html ends with the sweep's charts where `sweep` has any. Every name is escaped for its
// format: invalid UTF-8 replaced in JSON; in XML and HTML, the characters XML 1.0 forbids
// replaced and markup escaped (files::escapeMarkup). `started` is when the run began (junit.xml's
// timestamp); `dir` as the command named it (junit.xml's attachment paths, junitAttachment).
// `provenance` (with the GL strings of the first view that has them) is report.json's
// "provenance", index.html's header table and junit.xml's properties.
void writeReport(const std::filesystem::path& dir, const std::vector<ViewResult>& views,
                 const Thresholds& thresholds, const std::string& title,
                 const SweepSection& sweep = {},
                 std::chrono::system_clock::time_point started = std::chrono::system_clock::now(),
                 const Provenance& provenance = {});

// `provenance` with the GL strings (gl.*) of the first view that has them, where it has none.
Provenance runProvenance(const Provenance& provenance, const std::vector<ViewResult>& views);

// A line per view for the terminal: PASS/FAIL, the name (control characters written as \xNN),
// the stable max error and its margin, the unstable fraction over tolerance.
std::string summaryLine(const ViewResult& view, const Thresholds& thresholds);

// A measured value against its limit, in the words the terminal and the HTML both use:
// "1.276e-03, 1.28x over the limit 1.000e-03", "6.600e-07, 1.52e+03x under the limit 1.000e-03",
// "0, under the limit 1.000e-03" (report.json has the factor as the margin, limit / measured:
// null for 0).
std::string againstLimit(double measured, double limit);

// Creates dir if needed and checks it can be written (a probe file); throws images::ImageIoError
// naming the folder otherwise.
void prepareOutputDir(const std::filesystem::path& dir);

// Checks, creating nothing, that dir is a folder that can be written, or that the nearest of its
// parents that exists is one (so that it can be made); throws images::ImageIoError otherwise.
void checkOutputDir(const std::filesystem::path& dir);

}  // namespace truelight::reports
