#version 330 core
// truelight's TP2 Phong vertex shader: positions and normals to view space, interpolated and
// normalized per fragment (E12, E13).
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;  // the scene's vertex colour; TP2's lighting does not use it
layout(location = 2) in vec3 normal;
layout(location = 3) in vec2 texCoords;

uniform mat4 mvp;
uniform mat4 modelView;
uniform mat3 normalMatrix;  // transpose(inverse(mat3(modelView))), computed on the CPU

// clang-format off: a GLSL interface block, not a C++ struct
out Attribs {
  vec3 positionView;
  vec3 normalView;  // not normalized here: normalized after interpolation (E13)
  vec2 texCoords;
}
attribs;
// clang-format on

void main() {
  attribs.positionView = (modelView * vec4(position, 1.0f)).xyz;
  attribs.normalView = normalMatrix * normal;
  attribs.texCoords = texCoords;
  gl_Position = mvp * vec4(position, 1.0f);
}
