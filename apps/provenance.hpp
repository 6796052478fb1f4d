// What `check` and `gate` record of their run in the report and the EXRs (docs/REPORTS.md,
// "Provenance"): reports::Provenance filled from the command line, the files read and the
// libraries used.
#pragma once

#include <filesystem>
#include <string>

#include "truelight/images/layered_image.hpp"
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

// truelight.version, truelight.commit, command, date (UTC), host: what every command records.
reports::Provenance toolProvenance();

// thresholds.file, thresholds.sha256 and the three values loaded from it into `p`.
void addThresholdsProvenance(reports::Provenance& p, const std::filesystem::path& file,
                             const reports::Thresholds& values);

// toolProvenance, embree.version, suite.* (where given), thresholds.*, shaders.*. Throws BadInput
// naming a file that cannot be read.
reports::Provenance runProvenance(const RunFiles& files);

// What `compare` records of an input image into view.provenance, under ROLE ("raster" or
// "reference"): ROLE.file, ROLE.sha256 (the file's bytes), and the image's own text attributes as
// ROLE.KEY (what made it, where its maker recorded that), kept only where KEY is a dotted name of
// at most kMaxCopiedKeyLength characters, at most kMaxCopiedAttributes of them.
void addImageProvenance(reports::ViewResult& view, const std::string& role,
                        const std::filesystem::path& file, const images::LayeredImage& image);
inline constexpr std::size_t kMaxCopiedKeyLength = 128;
inline constexpr std::size_t kMaxCopiedAttributes = 64;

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
