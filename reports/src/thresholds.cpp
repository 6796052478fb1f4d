#include "truelight/reports/thresholds.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace truelight::reports {

namespace {

double positive(const nlohmann::json& j, const std::filesystem::path& file, const char* key) {
  if (!j.contains(key) || !j[key].is_number() || !(j[key].get<double>() > 0.0)) {
    throw std::invalid_argument(file.string() + ": /" + key + ": expected a positive number");
  }
  return j[key].get<double>();
}

}  // namespace

Thresholds loadThresholds(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read the thresholds file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": not JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "truelight-thresholds/1") {
    throw std::invalid_argument(file.string() + ": /format: expected \"truelight-thresholds/1\"");
  }
  Thresholds t;
  t.stableMaxError = positive(j, file, "stableMaxError");
  t.unstableTolerance = positive(j, file, "unstableTolerance");
  t.unstableMaxFraction = positive(j, file, "unstableMaxFraction");
  return t;
}

}  // namespace truelight::reports
