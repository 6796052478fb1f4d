// What `check` and `gate` record of their run in the report and the EXRs (docs/REPORTS.md,
// "Provenance"): reports::Provenance filled from the command line, the files read and the
// libraries used.
#pragma once

#include <filesystem>
#include <string>

#include "truelight/reports/provenance.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/reports/thresholds.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::apps {

// Keeps the command line for commandLine(); main calls it first.
void recordCommandLine(int argc, const char* const* argv);
// The arguments, each quoted for a POSIX shell where it needs to be.
std::string commandLine();

// The files of a run, as the command resolved them.
struct RunFiles {
  std::filesystem::path thresholds;
  reports::Thresholds values;   // what `thresholds` holds
  std::string shaders;          // --shaders ("": truelight's own, raster_gl::defaultShaderDir())
  std::filesystem::path suite;  // gate only
};

// truelight.version, truelight.commit, command, date (UTC), host, embree.version, thresholds.*,
// shaders.*, suite.* (where given). Throws BadInput naming a file that cannot be read.
reports::Provenance runProvenance(const RunFiles& files);

// scene.file, scene.variant, scene.sha256 (the file's bytes), scene.contentSha256 (what a render
// of it reads: grading::sceneContentHash) into view.provenance, before the GL strings.
void addSceneProvenance(reports::ViewResult& view, const scenes::Scene& scene);

// SHA-256 over the folder's regular files (at any depth, links not followed), in the bytewise
// order of their paths relative to it: for each, the path, a NUL, its size in decimal, a NUL,
// its bytes. Throws BadInput for a folder over kMaxHashedFiles files.
std::string folderSha256(const std::filesystem::path& folder);
inline constexpr int kMaxHashedFiles = 4096;

// Embree's version as its device reports it (RTC_DEVICE_PROPERTY_VERSION), e.g. "3.13.5".
std::string embreeVersion();

}  // namespace truelight::apps
