#include "truelight/sweeps/report_section.hpp"

#include <sstream>

#include <nlohmann/json.hpp>

#include "truelight/files/atomic_file.hpp"
#include "truelight/files/safe_names.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/files/strict_json.hpp"
#include "truelight/sweeps/config.hpp"

namespace truelight::sweeps {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A sweep's chart files are a few hundred kilobytes; this bounds what a report copies.
constexpr std::size_t kMaxChartBytes = std::size_t{16} << 20;

json readJson(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) {
    throw SweepDirError(file.string() + ": cannot read it (is " + file.parent_path().string() +
                        " the --out folder of a finished `truelight sweep`?)");
  }
  try {
    return files::readStrictJsonFile(file, "a sweep's file", files::maxResultsBytes());
  } catch (const files::InputFileError& e) {
    throw SweepDirError(e.what());
  }
}

std::string text(const json& object, const char* key, const fs::path& file, const std::string& at) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_string()) {
    throw SweepDirError(file.string() + ": " + at + "/" + key + ": expected a string");
  }
  return object[key].get<std::string>();
}

// A chart's file: a plain name inside DIR (charts.py writes NAME.png and NAME.svg there).
void checkChartFile(const fs::path& dir, const std::string& name, const std::string& at,
                    const char* magic) {
  const fs::path file = dir / name;
  if (!files::isSlug(name)) {
    throw SweepDirError((dir / "charts.json").string() + ": " + at + ": '" +
                        files::forTerminal(name) + "' is not a file name in the folder");
  }
  std::string head;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) {
    throw SweepDirError(file.string() + ": missing or empty chart");
  }
  try {
    head = files::readBoundedFile(file, kMaxChartBytes, "a chart").substr(0, 256);
  } catch (const files::InputFileError& e) {
    throw SweepDirError(e.what());
  }
  if (head.empty()) throw SweepDirError(file.string() + ": missing or empty chart");
  if (head.find(magic) == std::string::npos) {
    throw SweepDirError(file.string() + ": not a chart image (run charts.py again)");
  }
}

// Copies `from` (at most `limit` bytes) to `to` through a files::AtomicFile.
void copyFile(const fs::path& from, const fs::path& to, std::size_t limit) {
  try {
    files::writeFileAtomically(to, files::readBoundedFile(from, limit, "a sweep's file"));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(to.string() + ": cannot copy " + from.string() + ": " + e.what());
  }
}

}  // namespace

reports::SweepSection readSweepSection(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw SweepDirError(dir.string() + ": no such folder");
  const fs::path resultsFile = dir / "results.json";
  const fs::path chartsFile = dir / "charts.json";
  const json results = readJson(resultsFile);
  if (!results.is_object() || results.value("format", "") != kResultsFormat) {
    throw SweepDirError(resultsFile.string() + ": /format: expected \"" + kResultsFormat + "\"");
  }
  const json charts = readJson(chartsFile);
  if (!charts.is_object() || charts.value("format", "") != kChartsFormat) {
    throw SweepDirError(chartsFile.string() + ": /format: expected \"" + kChartsFormat + "\"");
  }
  if (!charts.contains("charts") || !charts["charts"].is_array()) {
    throw SweepDirError(chartsFile.string() + ": /charts: expected an array");
  }
  // charts.json is written from results.json; a later run without charts leaves it stale.
  const std::size_t points =
      results.contains("points") && results["points"].is_array() ? results["points"].size() : 0;
  const std::size_t declared =
      results.contains("charts") && results["charts"].is_array() ? results["charts"].size() : 0;
  if (charts.value("points", json(-1)) != json(points) || charts["charts"].size() != declared) {
    throw SweepDirError(chartsFile.string() + ": does not describe " + resultsFile.string() + " (" +
                        std::to_string(declared) + " charts, " + std::to_string(points) +
                        " points): run sweeps/charts.py on it again");
  }

  reports::SweepSection section;
  section.results = "results.json";
  for (std::size_t i = 0; i < charts["charts"].size(); ++i) {
    const json& c = charts["charts"][i];
    const std::string at = "/charts/" + std::to_string(i);
    reports::SweepChart chart;
    chart.name = text(c, "name", chartsFile, at);
    chart.kind = text(c, "kind", chartsFile, at);
    chart.title = text(c, "title", chartsFile, at);
    chart.sentence = text(c, "sentence", chartsFile, at);
    chart.png = text(c, "png", chartsFile, at);
    chart.svg = text(c, "svg", chartsFile, at);
    checkChartFile(dir, chart.png, at + "/png", "\x89PNG");
    checkChartFile(dir, chart.svg, at + "/svg", "<svg");
    section.charts.push_back(std::move(chart));
  }
  if (section.charts.empty()) throw SweepDirError(chartsFile.string() + ": no chart");

  std::ostringstream summary;
  summary << section.charts.size() << " charts, " << points << " points"
          << (results.value("complete", false) ? "" : " (INCOMPLETE: the sweep was interrupted)")
          << ", from " << results.value("config", std::string("?")) << ", started "
          << results.value("started", std::string("?"));
  const std::string gl = results.value("gl", std::string());
  if (!gl.empty()) summary << "; rasterizer: " << gl;
  section.summary = summary.str();
  return section;
}

reports::SweepSection copySweepSection(const reports::SweepSection& section, const fs::path& dir,
                                       const fs::path& reportDir, const std::string& subdir) {
  const fs::path target = reportDir / subdir;
  std::error_code ec;
  fs::create_directories(target, ec);
  if (ec) throw std::runtime_error(target.string() + ": cannot create: " + ec.message());
  reports::SweepSection copied = section;
  const auto relative = [&](const std::string& name) { return subdir + "/" + name; };
  copyFile(dir / section.results, target / section.results, files::maxResultsBytes());
  copied.results = relative(section.results);
  for (reports::SweepChart& chart : copied.charts) {
    for (std::string* file : {&chart.png, &chart.svg}) {
      copyFile(dir / *file, target / *file, kMaxChartBytes);
      *file = relative(*file);
    }
  }
  return copied;
}

}  // namespace truelight::sweeps
