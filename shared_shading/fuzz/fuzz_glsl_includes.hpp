// The body of the GLSL include resolver's fuzz target (shading/glsl_source.hpp), shared with the
// always-run regression test (glsl_includes_regression_test.cpp, over the seeds and every finding
// kept in corpus/). A shader folder is untrusted input (a student's TP2 shaders): the input is
// split at "\n//@file\n" into up to four files, a root held in memory and three files written to a
// scratch folder (a.glsl, sub/b.glsl, inc/c.glsl, with inc/ an include directory) that the root
// and each other may include; the root is flattened with preprocessGlsl, and a.glsl, where
// given, with loadGlslFile. GlslSourceError is the only way an input may be refused; any other
// exception escapes, and the callers treat it as a bug.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "truelight/shading/glsl_source.hpp"

namespace truelight::shading::fuzzing {

inline constexpr std::string_view kFileSeparator = "\n//@file\n";

inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm")
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    std::filesystem::path d = base / ("truelight-glsl-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(d / "sub");
    std::filesystem::create_directories(d / "inc");
    return d;
  }();
  return dir;
}

// Returns how many of the two flattenings succeeded.
inline int flattenAll(std::string_view input) {
  std::vector<std::string_view> parts;
  while (parts.size() < 3) {
    const std::size_t at = input.find(kFileSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(input.substr(0, at));
    input.remove_prefix(at + kFileSeparator.size());
  }
  parts.push_back(input);
  const std::filesystem::path& dir = scratchFolder();
  const char* names[] = {"a.glsl", "sub/b.glsl", "inc/c.glsl"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::filesystem::path file = dir / names[i];
    if (i + 1 < parts.size()) {
      std::ofstream(file, std::ios::binary | std::ios::trunc) << parts[i + 1];
    } else {
      std::error_code ignored;
      std::filesystem::remove(file, ignored);
    }
  }
  const std::vector<std::filesystem::path> includeDirs = {dir / "inc"};
  int flattened = 0;
  try {
    preprocessGlsl(parts[0], dir / "root.glsl", includeDirs);
    ++flattened;
  } catch (const GlslSourceError&) {
  }
  if (parts.size() > 1) {
    try {
      loadGlslFile(dir / "a.glsl", includeDirs);
      ++flattened;
    } catch (const GlslSourceError&) {
    }
  }
  return flattened;
}

}  // namespace truelight::shading::fuzzing
