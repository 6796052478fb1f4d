#version 330 core
// TP2, partie 3: the vertex stage of the Phong (per-fragment) lighting. Positions and normals go
// to the camera's frame here; the fragment stage normalizes them after rasterization.
layout(location = 0) in vec3 inPosition;
layout(location = 2) in vec3 inNormal;
layout(location = 3) in vec2 inTexCoord;

uniform mat4 mvp;
uniform mat4 modelView;
uniform mat3 normalMatrix;

out ATTRIBS_VS_OUT {
  vec3 eyePos;
  vec3 eyeNormal;
  vec2 uv;
}
attribsOut;

void main() {
  attribsOut.eyePos = vec3(modelView * vec4(inPosition, 1.0));
  attribsOut.eyeNormal = normalMatrix * inNormal;
  attribsOut.uv = inTexCoord;
  gl_Position = mvp * vec4(inPosition, 1.0);
}
