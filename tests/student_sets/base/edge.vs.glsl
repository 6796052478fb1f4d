#version 330 core
// TP2, partie 2: the outline, the model pushed out along its normals.
layout(location = 0) in vec3 inPosition;
layout(location = 2) in vec3 inNormal;

uniform mat4 mvp;

void main() {
  gl_Position = mvp * vec4(inPosition + 0.05 * inNormal, 1.0);
}
