#version 330 core
// The skybox: a unit cube around the eye. mvp is projection * view without its translation, and
// z = w puts every sky fragment at depth 1, where the LEQUAL test keeps it only where nothing
// was drawn.
layout(location = 0) in vec3 position;

uniform mat4 mvp;

out vec3 direction;

void main() {
  direction = position;
  gl_Position = (mvp * vec4(position, 1.0f)).xyww;
}
