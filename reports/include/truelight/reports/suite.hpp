// A gate suite (tests/suite/suite.json): the scenes, variants and cameras the gate renders.
//   {"format": "truelight-suite/1", "size": "640x360", "thresholds": "thresholds.json",
//    "views": [{"scene": "../../scenes/street/street.json", "variants": ["default", "night"],
//               "cameras": []}]}
// Paths are relative to the suite file; an empty or absent "cameras" means every camera of the
// scene, an absent "variants" only "default". The loader is strict (a CI gate must not pass
// having checked nothing): unknown keys (with the nearest allowed one suggested), duplicate keys,
// an empty "views" or "variants", an empty or repeated name, a size that is not WIDTHxHEIGHT
// (1 to 16384 each), a file over files::maxJsonBytes() are refused.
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

// Throws std::invalid_argument naming the file, the JSON pointer and the problem: unreadable,
// too large, not JSON, wrong format, any of the above, a scene file that does not exist.
Suite loadSuite(const std::filesystem::path& file);
// The same from text already read; `file` names it and its folder resolves the paths.
Suite parseSuite(const std::string& text, const std::filesystem::path& file);

}  // namespace truelight::reports
