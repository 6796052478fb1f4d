// Where truelight's data files are: the rasterizer's shaders, the shared shading GLSL, the
// scenes and their textures, the gate suite and its thresholds, the sweep configurations and
// charts.py. The folder is found at run time, never through a path compiled in, so that an
// installed or packaged truelight runs without its source tree:
//   1. TRUELIGHT_DATA_DIR, when set (and not empty);
//   2. otherwise ../share/truelight from the running executable's folder (/proc/self/exe; the
//      relative path follows CMAKE_INSTALL_BINDIR and CMAKE_INSTALL_DATADIR): the installed
//      layout (bin/truelight, share/truelight/), and also the build tree's, whose
//      share/truelight holds links into the source tree (cmake/TruelightData.cmake).
// Either way the folder must hold the marker file `truelight-data`, so that a wrong folder is
// named as such instead of failing later on a missing shader. The layout under the folder is the
// source tree's (raster_gl/shaders, shared_shading/glsl, scenes/, tests/suite, sweeps/), so that
// the relative paths inside suites and sweep configurations hold in both places.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace truelight::data_dir {

// No data folder was found; the message says where truelight looked and what to do. truelight
// exits 3 (the environment cannot run it): it is the installation, not the user's input.
class DataDirError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The name of the marker file at the top of every data folder.
inline constexpr const char* kMarkerFile = "truelight-data";
// The environment variable that overrides the folder.
inline constexpr const char* kEnvironmentVariable = "TRUELIGHT_DATA_DIR";

// The data folder for the given override (the environment variable's value, if set) and running
// executable: the lookup described above, as a pure function of its inputs.
std::filesystem::path findDataDir(const std::optional<std::string>& overrideDir,
                                  const std::filesystem::path& executable);

// The running process's data folder (findDataDir with the environment and /proc/self/exe),
// looked up on every call: callers hold on to the paths they build from it. Throws DataDirError.
std::filesystem::path dataDir();

}  // namespace truelight::data_dir
