// The lighting functions in C++, compiled from the same text as the shaders' ones
// (glsl/truelight/shading/lighting.glsl; formulas in docs/SHADING.md). Everything is in
// namespace truelight::shading, with GLSL's names (vec3, dot...) brought in from GLM.
#pragma once

#include "truelight/shading/uniforms.hpp"
// (uniforms.hpp first: lighting.glsl includes uniforms.glsl, which #pragma once then skips.)
#include "truelight/shading/glsl_macros.hpp"

namespace truelight::shading {
#include "truelight/shading/lighting.glsl"
}  // namespace truelight::shading

#include "truelight/shading/glsl_macros_undef.hpp"
