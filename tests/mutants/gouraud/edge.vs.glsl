#version 330 core
// The outline (E6): the object pushed out along its normals by 0.05 (object space, as the
// course's edge shader does), drawn where the stencil does not hold the object itself.
layout(location = 0) in vec3 position;
layout(location = 2) in vec3 normal;

uniform mat4 mvp;

void main() {
  gl_Position = mvp * vec4(position + 0.05f * normal, 1.0f);
}
