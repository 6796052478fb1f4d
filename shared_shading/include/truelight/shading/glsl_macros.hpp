// The C++ definitions of the shared-shading macros (GLSL ones:
// glsl/truelight/shading/prelude.glsl). Deliberately without include guard: a header defines them,
// includes its .glsl inside namespace truelight::shading, then includes glsl_macros_undef.hpp so
// that the short names (IN, OUT...) never leak into the code that uses the shading headers.
#include "truelight/shading/glsl_prelude.hpp"

#define SHADING_FN inline
#define SHADING_CONST(T, name, value) inline constexpr T name = value
// GLSL copies `in` arguments; C++ takes them by const reference (the subset never writes one:
// prelude.glsl). Measured: 1.5% fewer instructions in the reference's frame than by value, where
// every call copied its Material and SpotLight.
#define IN(T) const T&
#define OUT(T) T&
#define INOUT(T) T&
#define IN_ARRAY(T, name, N) const T(&name)[N]
#define STD140_FLOAT float
#define STD140_INT int
// std140 aligns a vec3 on 16 bytes; a float that follows it packs into its last 4 bytes, as GLM's
// 12-byte vec3 lets it do.
#define STD140_VEC3 alignas(16) vec3
#define STD140_VEC4 alignas(16) vec4
#define UNIFORM_BLOCK(name, bindingIndex) struct name
