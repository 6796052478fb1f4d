#include "truelight/sweeps/sweep_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "truelight/files/strict_json.hpp"
#include "truelight/raster_gl/fault.hpp"
#include "truelight/rt_reference/hypothesis.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::sweeps {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A sweep reads the scene documents it patches within this size (the scene loader has its own
// limits, which the loading of every point applies).
constexpr std::size_t kMaxSceneDocumentBytes = std::size_t{64} << 20;

const std::set<std::string>& namedCollections() {
  static const std::set<std::string> names = {"/meshes",       "/textures", "/cubemaps",
                                              "/materials",    "/objects",  "/cameras",
                                              "/lights/spots", "/variants"};
  return names;
}

// The first member `patch` names in a named collection of `document` that is not there.
void checkPatchNames(const json& document, const json& patch, const std::string& at,
                     const std::string& pointer, const std::string& configFile) {
  if (!patch.is_object() || !document.is_object()) return;
  const bool named = namedCollections().count(pointer) > 0;
  for (const auto& [key, value] : patch.items()) {
    const std::string child = pointer + "/" + files::pointerToken(key);
    if (named && !document.contains(key) && (value.is_object() || value.is_null())) {
      std::string names;
      for (const auto& [have, ignored] : document.items()) {
        (void)ignored;
        names += (names.empty() ? "" : ", ") + have;
      }
      throw ConfigError(configFile + ": " + at + child + ": the scene has no \"" + key + "\" in " +
                        pointer + " (it has: " + (names.empty() ? "none" : names) +
                        "); a patch changes what a scene has, it does not create it by naming it");
    }
    if (document.contains(key)) checkPatchNames(document[key], value, at, child, configFile);
  }
}

bool mentionsFiles(const json& patch) {
  if (patch.is_object()) {
    for (const auto& [key, value] : patch.items()) {
      if (key == "file" || key == "faces" || mentionsFiles(value)) return true;
    }
  } else if (patch.is_array()) {
    for (const json& item : patch) {
      if (mentionsFiles(item)) return true;
    }
  }
  return false;
}

std::string describeValue(const Parameter& parameter, std::size_t index) {
  if (parameter.name.empty()) return "";
  std::ostringstream text;
  text << " at " << parameter.name << " " << parameter.values[index];
  return text.str();
}

class ChartChecker {
 public:
  ChartChecker(const SweepConfig& config, std::size_t index)
      : config_(config), chart_(config.charts[index]), at_("/charts/" + std::to_string(index)) {}

  void run() {
    const scenes::Scene scene = load(chart_.scene, "/scene");
    if (!chart_.camera.empty() && scene.findCamera(chart_.camera) < 0) {
      fail("/camera", chart_.scene.string() + " has no camera '" + chart_.camera + "'");
    }
    checkMethods();
    try {
      document_ = files::parseStrictJson(
          files::readBoundedFile(chart_.scene, kMaxSceneDocumentBytes, "the scene"),
          chart_.scene.string());
    } catch (const files::InputFileError& e) {
      fail("/scene", e.what());
    }
    const std::size_t values = chart_.parameter.name.empty() ? 1 : chart_.parameter.values.size();
    for (std::size_t vi = 0; vi < values; ++vi) {
      for (std::size_t mi = 0; mi < chart_.methods.size(); ++mi) checkPoint(vi, mi);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw ConfigError(config_.file.string() + ": " + at_ + pointer + ": " + problem);
  }

  scenes::Scene load(const fs::path& file, const std::string& pointer) const {
    try {
      return scenes::loadScene(file, chart_.variant);
    } catch (const scenes::SceneError& e) {
      fail(pointer, e.what());
    }
  }

  void checkMethods() const {
    for (std::size_t i = 0; i < chart_.methods.size(); ++i) {
      const Method& m = chart_.methods[i];
      const std::string at = "/methods/" + std::to_string(i);
      try {
        if (m.renderer == "gl") {
          std::error_code ec;
          if (!m.shaders.empty() && !fs::is_directory(m.shaders, ec)) {
            fail(at + "/shaders", "no such folder " + m.shaders.string());
          }
          raster_gl::parseFault(m.fault);
        } else {
          rt::parseHypothesis(m.hypothesis);
        }
      } catch (const std::invalid_argument& e) {
        fail(at, e.what());
      }
    }
  }

  void checkPoint(std::size_t vi, std::size_t mi) {
    const Parameter& parameter = chart_.parameter;
    const json valuePatch =
        parameter.name.empty() ? json() : patchFor(parameter, vi, parameter.values[vi]);
    const Method& method = chart_.methods[mi];
    const std::string valueAt =
        parameter.patches.empty() ? "/parameter/patch" : "/parameter/patches/" + std::to_string(vi);
    const std::vector<std::pair<json, std::string>> patches = {
        {chart_.patch, "/patch"},
        {valuePatch, valueAt},
        {method.patch, "/methods/" + std::to_string(mi) + "/patch"}};
    json document = document_;
    bool files = false;
    for (const auto& [patch, at] : patches) {
      if (patch.is_null()) continue;
      checkPatchNames(document, patch, at_ + at, "", config_.file.string());
      document.merge_patch(patch);
      files = files || mentionsFiles(patch);
    }
    const std::string text = document.dump();
    if (!loaded_.insert(text).second) return;  // the same scene as an earlier point
    scenes::LoadOptions options;
    options.loadImages = files;
    options.loadMeshFiles = files;
    try {
      const scenes::Scene scene =
          scenes::loadSceneFromString(text, chart_.scene, chart_.variant, options);
      if (!chart_.camera.empty() && scene.findCamera(chart_.camera) < 0) {
        fail("/camera", "the patched scene has no camera '" + chart_.camera + "'");
      }
    } catch (const scenes::SceneError& e) {
      fail(parameter.name.empty() ? "/methods/" + std::to_string(mi)
                                  : "/parameter/values/" + std::to_string(vi),
           "the scene as this point patches it" + describeValue(parameter, vi) + ", method \"" +
               method.name + "\": " + e.what());
    }
  }

  const SweepConfig& config_;
  const Chart& chart_;
  std::string at_;
  json document_;
  std::set<std::string> loaded_;
};

}  // namespace

void checkSweepInputs(const SweepConfig& config) {
  for (std::size_t i = 0; i < config.charts.size(); ++i) ChartChecker(config, i).run();
}

void checkSweepOutFolder(const fs::path& dir) {
  std::error_code ec;
  const fs::file_status status = fs::status(dir, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status)) {
    throw ConfigError(dir.string() + ": --out is a file, not a folder");
  }
  const fs::path here = fs::weakly_canonical(fs::current_path(), ec);
  const fs::path target = fs::weakly_canonical(dir, ec);
  for (fs::path p = here; !p.empty(); p = p.parent_path()) {
    if (p == target) {
      throw ConfigError(dir.string() +
                        ": a sweep replaces its --out folder whole; it cannot be the "
                        "current folder or one above it");
    }
    if (p == p.parent_path()) break;
  }
  if (fs::is_empty(dir, ec)) return;
  const fs::path results = dir / "results.json";
  try {
    const json j =
        files::readStrictJsonFile(results, "an earlier sweep's results", files::maxResultsBytes());
    if (j.is_object() && j.value("format", "") == kResultsFormat) return;
  } catch (const files::InputFileError&) {
  }
  throw ConfigError(dir.string() +
                    ": holds files that are not a sweep's (no results.json of format " +
                    kResultsFormat +
                    "); a sweep replaces its --out folder whole: name a new or empty folder, or "
                    "an earlier sweep's");
}

std::vector<std::pair<int, int>> largestImages(const SweepConfig& config) {
  std::vector<std::pair<int, int>> sizes;
  for (const Chart& chart : config.charts) {
    int width = chart.width, height = chart.height;
    if (chart.parameter.size) {
      for (const double v : chart.parameter.values) {
        width = std::max(width, static_cast<int>(v));
        height = std::max(
            height, std::max(1, static_cast<int>(std::lround(v * chart.height / chart.width))));
      }
    }
    sizes.emplace_back(width, height);
  }
  return sizes;
}

}  // namespace truelight::sweeps
