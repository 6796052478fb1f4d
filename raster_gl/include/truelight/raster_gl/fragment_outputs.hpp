// The outputs a fragment shader declares (`out vec4 fragColor;`, `layout(location = 1) out vec4
// a, b[2];`), read from its flattened source: OpenGL 3.3 can locate a named output
// (glGetFragDataLocation) but cannot list them, so the names come from the text and their
// locations from the linked program. Comments and preprocessor lines are skipped; only global
// declarations count (function parameters, struct members and block members do not).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace truelight::raster_gl {

struct FragmentOutput {
  std::string name;
  // 0: not an array; N: an array of N; -1: an array whose size is not a literal (the caller
  // probes every location).
  int arraySize = 0;
};

std::vector<FragmentOutput> declaredFragmentOutputs(std::string_view source);

}  // namespace truelight::raster_gl
