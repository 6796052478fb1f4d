#version 330 core
// GLSL side of the parity test: one vertex per case, its result captured by transform feedback
// (OpenGL 3.0: the course's 3.3 drivers need not have compute shaders) and read back by the C++
// test. The case's members arrive as vertex attributes, bit for bit.
#include "parity_kernel.glsl"
#include "truelight/shading/lighting.glsl"

layout(location = 0) in vec4 caseA;
layout(location = 1) in vec4 caseB;
layout(location = 2) in vec4 caseC;
layout(location = 3) in vec4 caseD;
layout(location = 4) in ivec4 caseMode;
layout(location = 5) in ivec4 caseReading;
layout(location = 6) in ivec4 caseFacing;

uniform vec3 globalAmbient;

out vec4 result;

void main() {
  ParityCase pc;
  pc.a = caseA;
  pc.b = caseB;
  pc.c = caseC;
  pc.d = caseD;
  pc.mode = caseMode;
  pc.reading = caseReading;
  pc.facing = caseFacing;
  result = evaluateParityCase(pc, mat, dirLight, spotLights, globalAmbient);
}
