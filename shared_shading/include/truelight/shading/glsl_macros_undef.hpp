// Removes the macros of glsl_macros.hpp (deliberately without include guard).
#undef SHADING_FN
#undef SHADING_CONST
#undef IN
#undef OUT
#undef INOUT
#undef IN_ARRAY
#undef STD140_FLOAT
#undef STD140_INT
#undef STD140_VEC3
#undef STD140_VEC4
#undef UNIFORM_BLOCK
