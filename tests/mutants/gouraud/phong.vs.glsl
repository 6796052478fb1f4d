#version 330 core
// truelight's TP2 Phong vertex shader: positions and normals to view space, interpolated and
// normalized per fragment (E12, E13).
#include "truelight/shading/lighting.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;  // the scene's vertex colour; TP2's lighting does not use it
layout(location = 2) in vec3 normal;
layout(location = 3) in vec2 texCoords;

uniform mat4 mvp;
uniform mat4 modelView;
uniform mat3 normalMatrix;  // transpose(inverse(mat3(modelView))), computed on the CPU
uniform mat4 view;
uniform int nSpotLights;
uniform vec3 globalAmbient;
uniform int celLevels;

// clang-format off: a GLSL interface block, not a C++ struct
out Attribs {
  vec3 positionView;
  vec3 normalView;  // not normalized here: normalized after interpolation (E13)
  vec2 texCoords;
  vec3 ambientDiffuse;  // MUTANT (Gouraud): the light terms per vertex
  vec3 specular;
}
attribs;
// clang-format on

void main() {
  attribs.positionView = (modelView * vec4(position, 1.0f)).xyz;
  attribs.normalView = normalMatrix * normal;
  attribs.texCoords = texCoords;
  DirectionalLight sunView = dirLight;
  sunView.direction = mat3(view) * dirLight.direction;
  SpotLight spotsView[kMaxSpotLights];
  for (int i = 0; i < kMaxSpotLights; ++i) {
    spotsView[i] = spotLights[i];
    spotsView[i].position = (view * vec4(spotLights[i].position, 1.0f)).xyz;
    spotsView[i].direction = mat3(view) * spotLights[i].direction;
  }
  ShadingConfig cfg = defaultShadingConfig();
  cfg.celLevels = celLevels;
  LightTerms terms = accumulateLighting(mat, attribs.positionView, attribs.normalView, sunView,
                                        spotsView, nSpotLights, globalAmbient, cfg);
  attribs.ambientDiffuse = terms.ambient + terms.diffuse;
  attribs.specular = terms.specular;
  gl_Position = mvp * vec4(position, 1.0f);
}
