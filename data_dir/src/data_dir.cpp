#include "truelight/data_dir/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace truelight::data_dir {

namespace {

bool holdsMarker(const std::filesystem::path& folder) {
  std::error_code error;
  return std::filesystem::is_regular_file(folder / kMarkerFile, error);
}

}  // namespace

std::filesystem::path findDataDir(const std::optional<std::string>& overrideDir,
                                  const std::filesystem::path& executable) {
  if (overrideDir && !overrideDir->empty()) {
    const std::filesystem::path folder(*overrideDir);
    if (!holdsMarker(folder)) {
      throw DataDirError(std::string(kEnvironmentVariable) + "=" + *overrideDir +
                         " is not truelight's data folder (it has no '" + kMarkerFile +
                         "' file): point it at the share/truelight folder of an installed "
                         "truelight, or unset it");
    }
    return folder;
  }
  const std::filesystem::path folder =
      (executable.parent_path() / TRUELIGHT_DATA_FROM_BIN).lexically_normal();
  if (!holdsMarker(folder)) {
    throw DataDirError("truelight's data files are not where its executable (" +
                       executable.string() + ") expects them: " + folder.string() + " has no '" +
                       kMarkerFile + "' file; reinstall truelight, or set " + kEnvironmentVariable +
                       " to its share/truelight folder");
  }
  return folder;
}

std::filesystem::path dataDir() {
  const char* value = std::getenv(kEnvironmentVariable);
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error && !(value && *value)) {
    throw DataDirError("cannot find truelight's data files: /proc/self/exe cannot be read (" +
                       error.message() + "); set " + kEnvironmentVariable +
                       " to its share/truelight folder");
  }
  return findDataDir(value ? std::optional<std::string>(value) : std::nullopt, executable);
}

}  // namespace truelight::data_dir
