#include "truelight/reports/suite.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "truelight/data_dir/data_dir.hpp"

namespace truelight::reports {

std::filesystem::path defaultSuiteFile() {
  return data_dir::dataDir() / "tests/suite/suite.json";
}

namespace {

std::vector<std::string> strings(const nlohmann::json& j, const std::string& where) {
  std::vector<std::string> out;
  if (!j.is_array()) throw std::invalid_argument(where + ": expected an array of names");
  for (const auto& v : j) {
    if (!v.is_string()) throw std::invalid_argument(where + ": expected an array of names");
    out.push_back(v.get<std::string>());
  }
  return out;
}

}  // namespace

Suite loadSuite(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read the suite file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(file.string() + ": not JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "truelight-suite/1") {
    throw std::invalid_argument(file.string() + ": /format: expected \"truelight-suite/1\"");
  }
  Suite suite;
  suite.file = file;
  const auto dir = file.parent_path();
  suite.size = j.value("size", suite.size);
  suite.thresholds = dir / j.value("thresholds", std::string("thresholds.json"));
  if (!j.contains("views") || !j["views"].is_array()) {
    throw std::invalid_argument(file.string() + ": /views: expected an array");
  }
  for (std::size_t i = 0; i < j["views"].size(); ++i) {
    const auto& v = j["views"][i];
    const std::string where = file.string() + ": /views/" + std::to_string(i);
    if (!v.is_object() || !v.contains("scene") || !v["scene"].is_string()) {
      throw std::invalid_argument(where + "/scene: expected a scene file name");
    }
    SuiteEntry e;
    e.scene = dir / v["scene"].get<std::string>();
    if (!std::filesystem::is_regular_file(e.scene)) {
      throw std::invalid_argument(where + "/scene: no such scene file " + e.scene.string());
    }
    e.variants = v.contains("variants") ? strings(v["variants"], where + "/variants")
                                        : std::vector<std::string>{"default"};
    if (v.contains("cameras")) e.cameras = strings(v["cameras"], where + "/cameras");
    suite.entries.push_back(std::move(e));
  }
  return suite;
}

}  // namespace truelight::reports
