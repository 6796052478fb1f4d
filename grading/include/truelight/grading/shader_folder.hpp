// Where a submission's shaders are: the rule that picks one folder among the files of an archive
// or a folder tree (docs/GRADING.md, "Submissions"). It works on relative paths only, so the same
// rule serves zip entries and files on disk.
//
// 1. Ignored: anything under `__MACOSX/` and any file or folder whose name starts with a dot
//    (`.DS_Store`, macOS's `._phong.fs.glsl`, `.git/`, `.vs/`).
// 2. A candidate is a folder that holds the six files kShaderFiles (names compared ignoring
//    case, as Windows does).
// 3. Candidates are ranked by: outside a build output folder (`build`, `out`, `bin`, `obj`,
//    `debug`, `release`, `x64`, `x86`, `cmake-build-*`: CMake copies the shaders there) first;
//    then the fewest folders deep; then a folder named `shaders` first.
// 4. Several candidates of the best rank are one only when their six files are the same bytes
//    (the first in path order is taken); otherwise the submission is ambiguous and refused.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace truelight::grading {

// The TP2 shader set, as raster_gl's --shaders reads it.
inline constexpr std::array<const char*, 6> kShaderFiles = {
    "phong.vs.glsl", "phong.fs.glsl", "edge.vs.glsl", "edge.fs.glsl", "sky.vs.glsl", "sky.fs.glsl"};

struct ShaderFolder {
  std::string folder;  // relative, without a trailing '/'; "" for the top
  // What to copy: the name to give it in the shader folder (one of kShaderFiles, or another
  // `*.glsl` of the same folder, which a shader may #include) and the path it has in the input.
  std::vector<std::pair<std::string, std::string>> files;
  std::string note;  // other candidates left aside, and why; empty when there were none
};

struct ShaderFolderSearch {
  bool found = false;
  ShaderFolder chosen;
  std::string problem;  // why none was chosen (missing files, ambiguous), for people
};

// `paths`: the input's files (not folders), relative, '/'-separated. `read` returns a file's
// bytes; it is called only to compare candidates that tie.
ShaderFolderSearch findShaderFolder(const std::vector<std::string>& paths,
                                    const std::function<std::string(const std::string&)>& read);

}  // namespace truelight::grading
