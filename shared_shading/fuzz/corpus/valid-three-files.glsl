#version 450 core
#include "a.glsl"
#include "c.glsl"
void main() {}

//@file
#pragma once
#include "sub/b.glsl"
float a() {
  return 1.0;
}

//@file
#include "../inc/c.glsl"
float b() {
  return 2.0;
}

//@file
/* c */ float c() {
  return 3.0;
}
