#version 450
// GLSL side of the parity test: one invocation per case, results read back by the C++ test.
#include "parity_kernel.glsl"
#include "truelight/shading/lighting.glsl"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Cases {
  ParityCase cases[];
};
layout(std430, binding = 1) writeonly buffer Results {
  vec4 results[];
};

uniform int caseCount;
uniform vec3 globalAmbient;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  if (i >= caseCount) {
    return;
  }
  results[i] = evaluateParityCase(cases[i], mat, dirLight, spotLights, globalAmbient);
}
