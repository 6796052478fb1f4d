#version 330 core
// TP2, partie 1: the skybox, a cube around the camera drawn at the far plane.
layout(location = 0) in vec3 inPosition;

uniform mat4 mvp;

out vec3 skyDir;

void main() {
  skyDir = inPosition;
  vec4 clip = mvp * vec4(inPosition, 1.0);
  gl_Position = clip.xyww;
}
