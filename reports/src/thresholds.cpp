#include "truelight/reports/thresholds.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "truelight/files/strict_json.hpp"

namespace truelight::reports {

namespace {

std::string describe(const nlohmann::json& value) {
  std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return text.size() > 40 ? text.substr(0, 40) + "..." : text;
}

// A member of `j` that is a finite number in the range `inRange` accepts; `range` says which.
double bounded(const nlohmann::json& j, const std::filesystem::path& file, const char* key,
               bool (*inRange)(double), const char* range) {
  const std::string where = file.string() + ": /" + key + ": ";
  if (!j.contains(key)) throw std::invalid_argument(where + "required: " + range);
  const nlohmann::json& value = j[key];
  if (!value.is_number() || !std::isfinite(value.get<double>()) || !inRange(value.get<double>())) {
    throw std::invalid_argument(where + "expected " + range + ", got " + describe(value));
  }
  return value.get<double>();
}

}  // namespace

Thresholds parseThresholds(const std::string& text, const std::filesystem::path& file) {
  nlohmann::json j;
  try {
    j = files::parseStrictJson(text, file.string());
    files::refuseUnknownKeys(j, "",
                             {"format", "description", "stableMaxError", "unstableTolerance",
                              "unstableMaxFraction", "measured"},
                             file.string());
  } catch (const files::InputFileError& e) {
    throw std::invalid_argument(e.what());
  }
  if (!j.contains("format") || j["format"] != "truelight-thresholds/1") {
    throw std::invalid_argument(file.string() + ": /format: expected \"truelight-thresholds/1\"");
  }
  if (j.contains("description") && !j["description"].is_string()) {
    throw std::invalid_argument(file.string() + ": /description: expected a string");
  }
  // Errors are in linear colour, where 1 is the whole range: a threshold of 1 or more passes
  // anything. A fraction is of pixels, from 0 (none may be over) to 1.
  const auto error = [](double v) { return v > 0.0 && v < 1.0; };
  const auto fraction = [](double v) { return v >= 0.0 && v <= 1.0; };
  const char* errorRange = "a number greater than 0 and less than 1 (an error in linear colour)";
  Thresholds t;
  t.stableMaxError = bounded(j, file, "stableMaxError", error, errorRange);
  t.unstableTolerance = bounded(j, file, "unstableTolerance", error, errorRange);
  t.unstableMaxFraction = bounded(j, file, "unstableMaxFraction", fraction,
                                  "a number from 0 to 1 (a fraction of the unstable pixels)");
  return t;
}

Thresholds loadThresholds(const std::filesystem::path& file) {
  std::string text;
  try {
    text = files::readBoundedFile(file, files::maxJsonBytes(), "the thresholds file");
  } catch (const files::InputFileError& e) {
    throw std::invalid_argument(e.what());
  }
  return parseThresholds(text, file);
}

}  // namespace truelight::reports
