#version 330 core
// A fragment shader as a renderer would write it: every shared function is compiled, and the
// view-space copies of the lights are made here, in the shader (the matrices are not shared).
#include "truelight/shading/lighting.glsl"

uniform int nSpotLights;
uniform vec3 globalAmbient;
uniform mat4 view;
uniform ShadingConfig shadingConfig;
uniform sampler2D diffuseTexture;

// clang-format off: a GLSL interface block, not a C++ struct
in Attribs {
  vec3 positionView;
  vec3 normalView;
  vec2 texCoords;
}
attribs;
// clang-format on

out vec4 fragColor;

void main() {
  DirectionalLight sunView = dirLight;
  sunView.direction = mat3(view) * dirLight.direction;
  SpotLight spotsView[kMaxSpotLights];
  for (int i = 0; i < kMaxSpotLights; ++i) {
    spotsView[i] = spotLights[i];
    spotsView[i].position = (view * vec4(spotLights[i].position, 1.0f)).xyz;
    spotsView[i].direction = mat3(view) * spotLights[i].direction;
  }
  fragColor = shadeFragment(mat, texture(diffuseTexture, attribs.texCoords), attribs.positionView,
                            attribs.normalView, sunView, spotsView, nSpotLights, globalAmbient,
                            shadingConfig);
}
