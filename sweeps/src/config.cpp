#include "truelight/sweeps/config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <stdexcept>

#include "truelight/files/strict_json.hpp"
#include "truelight/reports/suite.hpp"
#include "truelight/reports/thresholds.hpp"

namespace truelight::sweeps {

namespace {

using nlohmann::json;

class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw ConfigError(file_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + problem);
  }

  const json& object(const json& parent, const std::string& pointer) const {
    if (!parent.is_object()) fail(pointer, "expected an object");
    return parent;
  }

  // Refuses keys the format does not have, so that a misspelt one is not silently ignored.
  void onlyKeys(const json& value, const std::string& pointer,
                std::initializer_list<std::string_view> allowed) const {
    try {
      files::refuseUnknownKeys(value, pointer, allowed, file_);
    } catch (const files::InputFileError& e) {
      throw ConfigError(e.what());
    }
  }

  std::string string(const json& parent, const std::string& pointer, const std::string& key,
                     const std::optional<std::string>& fallback = std::nullopt) const {
    if (!parent.contains(key)) {
      if (fallback) return *fallback;
      fail(pointer + "/" + key, "required");
    }
    if (!parent[key].is_string()) fail(pointer + "/" + key, "expected a string");
    return parent[key].get<std::string>();
  }

  double number(const json& parent, const std::string& pointer, const std::string& key,
                std::optional<double> fallback = std::nullopt) const {
    if (!parent.contains(key)) {
      if (fallback) return *fallback;
      fail(pointer + "/" + key, "required");
    }
    if (!parent[key].is_number()) fail(pointer + "/" + key, "expected a number");
    const double value = parent[key].get<double>();
    if (!std::isfinite(value)) fail(pointer + "/" + key, "must be finite");
    return value;
  }

  int integer(const json& parent, const std::string& pointer, const std::string& key, int fallback,
              int lo, int hi) const {
    const double value = number(parent, pointer, key, fallback);
    if (value != std::floor(value) || value < lo || value > hi) {
      fail(pointer + "/" + key,
           "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    }
    return static_cast<int>(value);
  }

  bool boolean(const json& parent, const std::string& pointer, const std::string& key,
               bool fallback) const {
    if (!parent.contains(key)) return fallback;
    if (!parent[key].is_boolean()) fail(pointer + "/" + key, "expected true or false");
    return parent[key].get<bool>();
  }

 private:
  std::string file_;
};

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& path) {
  if (path.empty()) return {};
  const std::filesystem::path p(path);
  return p.is_absolute() ? p : (base / p).lexically_normal();
}

Method readMethod(const Reader& r, const json& m, const std::string& at,
                  const std::filesystem::path& base) {
  r.object(m, at);
  r.onlyKeys(
      m, at,
      {"name", "renderer", "shaders", "msaa", "fault", "spp", "hypothesis", "patch", "repeats"});
  Method method;
  method.name = r.string(m, at, "name");
  if (method.name.empty()) r.fail(at + "/name", "expected a non-empty name");
  method.renderer = r.string(m, at, "renderer");
  if (method.renderer != "gl" && method.renderer != "rt") {
    r.fail(at + "/renderer", "expected \"gl\" or \"rt\"");
  }
  method.shaders = resolve(base, r.string(m, at, "shaders", ""));
  method.msaa = r.boolean(m, at, "msaa", false);
  method.fault = r.string(m, at, "fault", "");
  method.samplesPerAxis = r.integer(m, at, "spp", 1, 1, 16);
  method.hypothesis = r.string(m, at, "hypothesis", "none");
  if (m.contains("patch")) {
    if (!m["patch"].is_object()) r.fail(at + "/patch", "expected an object (a merge patch)");
    method.patch = m["patch"];
  }
  method.repeats = r.integer(m, at, "repeats", 0, 0, 1000);
  return method;
}

Parameter readParameter(const Reader& r, const json& p, const std::string& at) {
  r.object(p, at);
  r.onlyKeys(p, at, {"name", "unit", "values", "log", "size", "patch", "patches", "referenceAt"});
  Parameter parameter;
  parameter.name = r.string(p, at, "name");
  if (parameter.name.empty()) r.fail(at + "/name", "expected a non-empty name");
  parameter.unit = r.string(p, at, "unit", "");
  if (!p.contains("values") || !p["values"].is_array() || p["values"].empty()) {
    r.fail(at + "/values", "expected a non-empty array of numbers");
  }
  for (std::size_t i = 0; i < p["values"].size(); ++i) {
    const json& v = p["values"][i];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      r.fail(at + "/values/" + std::to_string(i), "expected a finite number");
    }
    parameter.values.push_back(v.get<double>());
  }
  parameter.log = r.boolean(p, at, "log", false);
  parameter.size = r.boolean(p, at, "size", false);
  if (parameter.size) {
    for (double v : parameter.values) {
      if (v < 1 || v > 16384 || v != std::floor(v)) {
        r.fail(at + "/values", "a size is an integer width from 1 to 16384");
      }
    }
  }
  if (p.contains("patch")) {
    if (!p["patch"].is_object()) r.fail(at + "/patch", "expected an object (a merge patch)");
    parameter.patch = p["patch"];
  }
  if (p.contains("patches")) {
    if (!p["patches"].is_array() || p["patches"].size() != parameter.values.size()) {
      r.fail(at + "/patches", "expected an array of one merge patch per value");
    }
    for (std::size_t i = 0; i < p["patches"].size(); ++i) {
      if (!p["patches"][i].is_object()) {
        r.fail(at + "/patches/" + std::to_string(i), "expected an object (a merge patch)");
      }
      parameter.patches.push_back(p["patches"][i]);
    }
    if (p.contains("patch")) r.fail(at + "/patches", "give \"patch\" or \"patches\", not both");
  }
  if (p.contains("referenceAt")) {
    parameter.referenceAt = r.number(p, at, "referenceAt");
    if (!parameter.patches.empty() && std::find(parameter.values.begin(), parameter.values.end(),
                                                *parameter.referenceAt) == parameter.values.end()) {
      r.fail(at + "/referenceAt", "must be one of the values (each value has its own patch)");
    }
  }
  return parameter;
}

Chart readChart(const Reader& r, const json& c, const std::string& at,
                const std::filesystem::path& base) {
  r.object(c, at);
  r.onlyKeys(c, at,
             {"name", "kind", "title", "sentence", "scene", "variant", "camera", "size", "cel",
              "repeats", "referenceSpp", "metric", "threshold", "patch", "parameter", "methods"});
  Chart chart;
  chart.name = r.string(c, at, "name");
  const bool plain = std::all_of(chart.name.begin(), chart.name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
  });
  if (!plain || chart.name.empty() || chart.name.front() == '-' || chart.name.size() > 64) {
    r.fail(at + "/name",
           "1 to 64 letters, digits, '-' and '_', not starting with '-' (it names files)");
  }
  const std::string kind = r.string(c, at, "kind");
  if (kind == "speed-accuracy") {
    chart.kind = ChartKind::SpeedAccuracy;
  } else if (kind == "stability") {
    chart.kind = ChartKind::Stability;
  } else {
    r.fail(at + "/kind", "expected \"speed-accuracy\" or \"stability\"");
  }
  chart.title = r.string(c, at, "title", chart.name);
  chart.sentence = r.string(c, at, "sentence", "");
  chart.scene = resolve(base, r.string(c, at, "scene"));
  chart.variant = r.string(c, at, "variant", "default");
  chart.camera = r.string(c, at, "camera", "");
  if (c.contains("size")) {
    const json& s = c["size"];
    if (!s.is_array() || s.size() != 2 || !s[0].is_number_integer() || !s[1].is_number_integer() ||
        s[0].get<int>() < 1 || s[1].get<int>() < 1 || s[0].get<int>() > 16384 ||
        s[1].get<int>() > 16384) {
      r.fail(at + "/size", "expected [width, height], each from 1 to 16384");
    }
    chart.width = s[0].get<int>();
    chart.height = s[1].get<int>();
  }
  chart.cel = r.boolean(c, at, "cel", true);
  chart.repeats = r.integer(c, at, "repeats", 5, 1, 1000);
  chart.referenceSamplesPerAxis = r.integer(c, at, "referenceSpp", 8, 1, 16);
  chart.metric = r.string(c, at, "metric", "p99");
  if (chart.metric != "p99" && chart.metric != "rms" && chart.metric != "gate") {
    r.fail(at + "/metric", "expected \"p99\", \"rms\" or \"gate\"");
  }
  if (chart.metric == "gate" && c.contains("threshold")) {
    r.fail(at + "/threshold", "the gate metric uses the configuration's thresholds file");
  }
  chart.threshold = r.number(c, at, "threshold", 0.05);
  if (!(chart.threshold > 0.0 && chart.threshold < 1.0)) {
    r.fail(at + "/threshold",
           "expected a number greater than 0 and less than 1 (an error in "
           "linear colour)");
  }
  if (c.contains("patch")) {
    if (!c["patch"].is_object()) r.fail(at + "/patch", "expected an object (a merge patch)");
    chart.patch = c["patch"];
  }
  if (c.contains("parameter"))
    chart.parameter = readParameter(r, c["parameter"], at + "/parameter");
  if (!c.contains("methods") || !c["methods"].is_array() || c["methods"].empty()) {
    r.fail(at + "/methods", "expected a non-empty array of methods");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < c["methods"].size(); ++i) {
    const std::string mat = at + "/methods/" + std::to_string(i);
    chart.methods.push_back(readMethod(r, c["methods"][i], mat, base));
    if (!names.insert(chart.methods.back().name).second) r.fail(mat + "/name", "duplicate name");
  }
  return chart;
}

void substitute(json& node, const json& value) {
  if (node.is_string() && node.get<std::string>() == "$value") {
    node = value;
  } else if (node.is_object() || node.is_array()) {
    for (auto& item : node) substitute(item, value);
  }
}

}  // namespace

SweepConfig parseConfig(const std::string& text, const std::filesystem::path& file) {
  const Reader r(file.string());
  json doc;
  try {
    doc = files::parseStrictJson(text, file.string());
  } catch (const files::InputFileError& e) {
    throw ConfigError(e.what());
  }
  r.object(doc, "");
  r.onlyKeys(doc, "", {"format", "description", "thresholds", "charts"});
  if (r.string(doc, "", "format") != kConfigFormat) {
    r.fail("/format", std::string("expected \"") + kConfigFormat + "\"");
  }
  if (!doc.contains("charts") || !doc["charts"].is_array() || doc["charts"].empty()) {
    r.fail("/charts", "expected a non-empty array of charts");
  }
  SweepConfig config;
  config.file = file;
  const std::filesystem::path base = file.parent_path();
  const std::string thresholds = r.string(doc, "", "thresholds", "");
  config.thresholdsFile = thresholds.empty()
                              ? reports::defaultSuiteFile().parent_path() / "thresholds.json"
                              : resolve(base, thresholds);
  try {
    config.thresholds = reports::loadThresholds(config.thresholdsFile);
  } catch (const std::invalid_argument& e) {
    r.fail("/thresholds", e.what());
  }
  std::set<std::string> names;  // lower case: the charts' files must differ on any file system
  for (std::size_t i = 0; i < doc["charts"].size(); ++i) {
    const std::string at = "/charts/" + std::to_string(i);
    config.charts.push_back(readChart(r, doc["charts"][i], at, base));
    std::string lower = config.charts.back().name;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (!names.insert(lower).second) r.fail(at + "/name", "duplicate name");
  }
  return config;
}

SweepConfig loadConfig(const std::filesystem::path& file) {
  try {
    return parseConfig(
        files::readBoundedFile(file, files::maxJsonBytes(), "the sweep configuration"), file);
  } catch (const files::InputFileError& e) {
    throw ConfigError(e.what());
  }
}

nlohmann::json patchFor(const Parameter& parameter, std::size_t index, double value) {
  if (!parameter.patches.empty()) return parameter.patches.at(index);
  if (parameter.patch.is_null()) return nullptr;
  json patch = parameter.patch;
  // Counts (segments, subdivisions) must be JSON integers.
  const json number = value == std::floor(value) && std::fabs(value) < 1e15
                          ? json(static_cast<long long>(value))
                          : json(value);
  substitute(patch, number);
  return patch;
}

nlohmann::json applyPatches(nlohmann::json document, const std::vector<nlohmann::json>& patches) {
  for (const json& patch : patches) {
    if (!patch.is_null()) document.merge_patch(patch);
  }
  return document;
}

const char* chartKindName(ChartKind kind) {
  return kind == ChartKind::SpeedAccuracy ? "speed-accuracy" : "stability";
}

}  // namespace truelight::sweeps
