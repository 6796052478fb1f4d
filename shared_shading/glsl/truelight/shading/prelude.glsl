// The GLSL side of the shared-shading subset: the macros that let one text be GLSL and C++.
// Their C++ definitions are in include/truelight/shading/glsl_macros.hpp; in C++ this file is
// empty (the C++ headers define the macros before including any .glsl).
//
// Rules of the subset (both builds compile every .glsl file unchanged; GLSL 3.30 core, the
// course's version, is the GLSL side: no feature of a later version):
//   - float literals carry the f suffix (0.0f): GLM will not mix float and double;
//   - no overloading, recursion, pointers, swizzles (use .x/.r and vec3(v4)), uint or switch;
//   - mod, not fmod; float(i), not casts; structs are filled member by member;
//   - functions are marked SHADING_FN, parameters IN(T), OUT(T), INOUT(T), IN_ARRAY(T, name, N);
//   - IN parameters are read-only (C++ passes them by const reference), and no OUT or INOUT
//     argument is also passed as an IN one;
//   - constants are SHADING_CONST(T, name, value), scalars only;
//   - names must be neither GLSL nor C++ keywords (sample, filter, input, output, this, new...).
#pragma once

#ifdef __cplusplus
#ifndef SHADING_FN
#error "include a truelight/shading/*.hpp header, not the .glsl file, from C++"
#endif
#else
#define SHADING_FN
#define SHADING_CONST(T, name, value) const T name = value
#define IN(T) in T
#define OUT(T) out T
#define INOUT(T) inout T
#define IN_ARRAY(T, name, N) in T name[N]
#define STD140_FLOAT float
#define STD140_INT int
#define STD140_VEC3 vec3
#define STD140_VEC4 vec4
// GLSL 3.30 (the course's version) has no layout(binding): each renderer binds the block by name
// (glUniformBlockBinding), to the index its C++ build names.
#define UNIFORM_BLOCK(name, bindingIndex) layout(std140) uniform name
#endif
