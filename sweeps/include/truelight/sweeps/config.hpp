// A sweep configuration (sweeps/configs/*.json, format "truelight-sweep-config/1"): charts, each
// one scene seen from one camera, a parameter varied over values and the methods measured at
// every value. A parameter varies the scene through a JSON merge patch (RFC 7386) of the scene
// document, in which the string "$value" stands for the value; or through one explicit patch per
// value; or, for "size", sets the image width (the height keeps the chart's aspect ratio).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "truelight/reports/compare.hpp"

namespace truelight::sweeps {

inline constexpr const char* kConfigFormat = "truelight-sweep-config/1";
inline constexpr const char* kResultsFormat = "truelight-sweep/1";

// A malformed configuration; the message names the file and the JSON pointer.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ChartKind { SpeedAccuracy, Stability };

struct Method {
  std::string name;
  std::string renderer;  // "gl" or "rt"
  // gl
  std::filesystem::path shaders;  // empty: raster_gl/shaders
  bool msaa = false;
  std::string fault;  // raster_gl/fault.hpp, "" for none
  // rt
  int samplesPerAxis = 1;
  std::string hypothesis = "none";
  // Both: a merge patch applied to the scene for this method and for its reference (a texture's
  // filtering mode, say), so that the method is compared with what it should have rendered.
  nlohmann::json patch;
  int repeats = 0;  // 0: the chart's
};

struct Parameter {
  std::string name;  // "" : the chart has one point per method
  std::string unit;
  std::vector<double> values;
  bool log = false;                     // a log axis in the charts
  bool size = false;                    // the value is the image width in pixels
  nlohmann::json patch;                 // with "$value" placeholders (null: none)
  std::vector<nlohmann::json> patches;  // one per value (instead of patch)
  // The value the reference is rendered at for every point (the finest tessellation, say), so
  // that the error includes what the parameter changes in the geometry; unset: each point's own.
  std::optional<double> referenceAt;
};

struct Chart {
  std::string name;  // file names: DIR/NAME.svg, DIR/NAME.png
  ChartKind kind = ChartKind::Stability;
  std::string title;
  std::string sentence;  // what the chart shows, one sentence for index.html
  std::filesystem::path scene;
  std::string variant = "default";
  std::string camera;  // "" : the scene's first
  int width = 320;
  int height = 180;
  bool cel = true;  // false: no cel bands on either side
  int repeats = 5;  // timed frames per point (the median is reported)
  int referenceSamplesPerAxis = 8;
  // What a stability chart judges: "p99" or "rms" (over every pixel, against `threshold`), or
  // "gate": the gate's own judgement against the plain reference (stable pixels' max error and
  // the fraction of unstable pixels over tolerance, against the configuration's thresholds).
  std::string metric = "p99";
  double threshold = 0.05;  // p99 and rms only
  nlohmann::json patch;     // applied to the scene of every point first (null: none)
  Parameter parameter;
  std::vector<Method> methods;
};

struct SweepConfig {
  std::filesystem::path file;
  // The gate's thresholds (the configuration's "thresholds" file, by default the project's
  // tests/suite/thresholds.json): every point is also judged as the gate would judge it.
  std::filesystem::path thresholdsFile;
  reports::Thresholds thresholds;
  std::vector<Chart> charts;
};

// Reads and validates a configuration; relative paths inside (scenes, shaders) are resolved
// against the file's folder. Throws ConfigError.
SweepConfig loadConfig(const std::filesystem::path& file);
SweepConfig parseConfig(const std::string& text, const std::filesystem::path& file);

// The patch for `value` of `parameter`: the template with every "$value" string replaced by the
// number (an integer where the value is one), or the value's own patch. Null when none.
nlohmann::json patchFor(const Parameter& parameter, std::size_t index, double value);

// `document` patched by each of `patches` in turn (RFC 7386; null patches are skipped).
nlohmann::json applyPatches(nlohmann::json document, const std::vector<nlohmann::json>& patches);

const char* chartKindName(ChartKind kind);

}  // namespace truelight::sweeps
