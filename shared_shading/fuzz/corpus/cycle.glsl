#version 450
#include "a.glsl"

//@file
#include "sub/b.glsl"

//@file
#include "../a.glsl"
