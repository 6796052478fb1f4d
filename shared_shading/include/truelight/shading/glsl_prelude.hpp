// The C++ side of the shared-shading subset: GLSL's types and built-ins, taken from GLM, in the
// namespace where the .glsl files are compiled (truelight::shading). See prelude.glsl for the
// rules of the subset; the macros are in glsl_macros.hpp.
#pragma once

#include <glm/glm.hpp>

namespace truelight::shading {

using glm::bvec3;
using glm::ivec2;
using glm::ivec3;
using glm::ivec4;
using glm::mat3;
using glm::mat4;
using glm::vec2;
using glm::vec3;
using glm::vec4;

using glm::abs;
using glm::acos;
using glm::all;
using glm::any;
using glm::clamp;
using glm::cos;
using glm::cross;
using glm::dot;
using glm::exp;
using glm::exp2;
using glm::floor;
using glm::fract;
using glm::inversesqrt;
using glm::isinf;
using glm::isnan;
using glm::length;
using glm::log;
using glm::log2;
using glm::max;
using glm::min;
using glm::mix;
using glm::mod;
using glm::normalize;
using glm::pow;
using glm::radians;
using glm::reflect;
using glm::sin;
using glm::smoothstep;
using glm::sqrt;
using glm::step;

}  // namespace truelight::shading
