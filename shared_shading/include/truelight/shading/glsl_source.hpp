// Loads a GLSL shader and resolves its `#include "path"` lines itself, so that the driver gets one
// string and the shared .glsl files need no GL extension. Pure CPU.
//
// - An include is looked up relative to the including file first, then in each include directory
//   in order. Each file is included once (as if every file had #pragma once, which is dropped).
// - `#line LINE FILE` markers keep the driver's line numbers right; file numbers (GLSL "source
//   string numbers") are 0 for the root and then in order of first inclusion: `files` maps them
//   back to paths and mapDriverLog() rewrites a driver log with them.
// - The root must start with #version (comments and blank lines may come before it); #version
//   elsewhere is an error. Conditionals are not evaluated: an #include inside #if is always taken.
// - Problems (missing file, include cycle, malformed #include) throw GlslSourceError.
#pragma once

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace truelight::shading {

class GlslSourceError : public std::runtime_error {
 public:
  // what(): "FILE:LINE: problem" (or "FILE: problem" when line is 0).
  GlslSourceError(std::filesystem::path file, int line, const std::string& problem);

  const std::filesystem::path& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::filesystem::path file_;
  int line_;
};

struct GlslSource {
  std::string text;                          // the flattened source, #version first
  std::vector<std::filesystem::path> files;  // source string number -> file

  // "FILE:LINE" for a driver's (source string, line); "string N:LINE" for an unknown number.
  std::string location(int sourceString, int line) const;
  // The log with every "S:L(C):" (Mesa), "S(L) :" (NVIDIA) and "ERROR: S:L:" (AMD, glslang)
  // at the start of a line replaced by "FILE:LINE".
  std::string mapDriverLog(std::string_view log) const;
};

// `file` is read from disk; its includes are resolved as described above.
GlslSource loadGlslFile(const std::filesystem::path& file,
                        std::span<const std::filesystem::path> includeDirs);

// Same for a source held in memory; `name` is used in messages and markers, and its parent
// directory as the first place to look for includes.
GlslSource preprocessGlsl(std::string_view text, const std::filesystem::path& name,
                          std::span<const std::filesystem::path> includeDirs);

// The directory holding truelight/shading/*.glsl: shared_shading/glsl in the data folder
// (truelight/data_dir/data_dir.hpp; throws data_dir::DataDirError where there is none).
std::filesystem::path shadingGlslDir();

}  // namespace truelight::shading
