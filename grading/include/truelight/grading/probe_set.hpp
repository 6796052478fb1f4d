// The probes `truelight grade` runs on every submission (scenes/probes/probes.json): each a view
// of a scene, and the criteria it can judge. `judges` are the criteria the probe is built to
// expose (a failure nothing explains fails them); `alsoShows` are criteria it shows on the
// way (a failure counts against them only when the diagnosis names them).
//   {"format": "truelight-probes/1", "size": "320x180", "thresholds": "FILE",
//    "probes": [{"name": "sun-specular", "scene": "sun_specular.json", "variant": "default",
//                "camera": "main", "judges": ["E10"], "alsoShows": ["E12"],
//                "isolates": "one sentence"}]}
// Paths are relative to the file; "variant" defaults to "default", "camera" to the scene's
// first.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace truelight::grading {

struct Probe {
  std::string name;  // unique, [a-z0-9-]
  std::filesystem::path scene;
  std::string variant = "default";
  std::string camera;  // "" : the scene's first
  std::vector<std::string> judges, alsoShows;
  std::string isolates;

  bool shows(const std::string& id) const;
};

struct ProbeSet {
  std::filesystem::path file;
  std::string size;
  std::filesystem::path thresholds;
  std::vector<Probe> probes;
};

class ProbeSetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The project's probe set, scenes/probes/probes.json in the source tree.
std::filesystem::path defaultProbeSetFile();

// Throws ProbeSetError naming the file and the JSON member: unreadable, wrong format, a scene
// or thresholds file that does not exist, an unknown criterion id, a duplicate name.
ProbeSet loadProbeSet(const std::filesystem::path& file);

}  // namespace truelight::grading
