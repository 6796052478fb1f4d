// A gate suite (tests/suite/suite.json): the scenes, variants and cameras the gate renders.
//   {"format": "truelight-suite/1", "size": "640x360", "thresholds": "thresholds.json",
//    "views": [{"scene": "../../scenes/street/street.json", "variants": ["default", "night"],
//               "cameras": []}]}
// Paths are relative to the suite file; an empty or absent "cameras" means every camera of the
// scene, an absent "variants" only "default".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace truelight::reports {

struct SuiteEntry {
  std::filesystem::path scene;
  std::vector<std::string> variants;
  std::vector<std::string> cameras;  // empty: all
};

struct Suite {
  std::filesystem::path file;
  std::string size = "640x360";
  std::filesystem::path thresholds;
  std::vector<SuiteEntry> entries;
};

// The project's own suite, tests/suite/suite.json in the data folder (data_dir.hpp).
std::filesystem::path defaultSuiteFile();

// Throws std::invalid_argument naming the file and the JSON member: unreadable, wrong format, a
// scene file that does not exist.
Suite loadSuite(const std::filesystem::path& file);

}  // namespace truelight::reports
