#version 330 core
// A per-vertex (Gouraud) use of the shared functions: lighting at the vertex, texture later.
#include "truelight/shading/lighting.glsl"

uniform int nSpotLights;
uniform vec3 globalAmbient;
uniform mat4 view;
uniform mat4 viewFromModel;
uniform mat3 normalMatrix;
uniform mat4 projection;
uniform ShadingConfig shadingConfig;

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

// clang-format off: a GLSL interface block, not a C++ struct
out Lit {
  vec3 ambientDiffuse;
  vec3 specular;
}
lit;
// clang-format on

void main() {
  vec3 positionView = (viewFromModel * vec4(position, 1.0f)).xyz;
  DirectionalLight sunView = dirLight;
  sunView.direction = mat3(view) * dirLight.direction;
  SpotLight spotsView[kMaxSpotLights];
  for (int i = 0; i < kMaxSpotLights; ++i) {
    spotsView[i] = spotLights[i];
    spotsView[i].position = (view * vec4(spotLights[i].position, 1.0f)).xyz;
    spotsView[i].direction = mat3(view) * spotLights[i].direction;
  }
  LightTerms terms = accumulateLighting(mat, positionView, normalMatrix * normal, sunView,
                                        spotsView, nSpotLights, globalAmbient, shadingConfig);
  lit.ambientDiffuse = terms.ambient + terms.diffuse;
  lit.specular = terms.specular;
  gl_Position = projection * vec4(positionView, 1.0f);
}
