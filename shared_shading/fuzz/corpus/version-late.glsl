#include "a.glsl"
#version 450

//@file
#version 450
