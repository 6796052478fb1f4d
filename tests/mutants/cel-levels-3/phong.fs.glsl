#version 330 core
// truelight's TP2 Phong fragment shader: the lighting is shared_shading's (nothing rewritten
// here); this file only moves the lights to view space, as the course's annex does, and writes
// the auxiliary targets (raster_gl/include/truelight/raster_gl/framebuffer.hpp).
#include "truelight/shading/lighting.glsl"

uniform int nSpotLights;
uniform vec3 globalAmbient;
uniform mat4 view;
uniform sampler2D diffuseSampler;
// truelight's own (a TP2 shader set without them still works): the object's index in the scene
// and the number of cel bands (0: off).
uniform int objectId;
uniform int celLevels;

// clang-format off: a GLSL interface block, not a C++ struct
in Attribs {
  vec3 positionView;
  vec3 normalView;
  vec2 texCoords;
}
attribs;
// clang-format on

layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 positionOut;
layout(location = 2) out vec4 normalOut;
layout(location = 3) out vec4 uvOut;
layout(location = 4) out vec4 objectOut;  // object index + 1: 0 (the clear value) is nothing
layout(location = 5) out vec4 lightingOut;

void main() {
  // Lights are given in world space; the annex's view-space copies (of the spots in use only:
  // the shared code reads no more).
  DirectionalLight sunView = dirLight;
  sunView.direction = mat3(view) * dirLight.direction;
  SpotLight spotsView[kMaxSpotLights];
  int spotCount = min(nSpotLights, kMaxSpotLights);
  for (int i = 0; i < spotCount; ++i) {
    spotsView[i] = spotLights[i];
    spotsView[i].position = (view * vec4(spotLights[i].position, 1.0f)).xyz;
    spotsView[i].direction = mat3(view) * spotLights[i].direction;
  }
  ShadingConfig cfg = defaultShadingConfig();
  cfg.celLevels = 3;  // MUTANT: three cel bands instead of the configured number
  vec4 texColor = texture(diffuseSampler, attribs.texCoords);
  fragColor = shadeFragment(mat, texColor, attribs.positionView, attribs.normalView, sunView,
                            spotsView, nSpotLights, globalAmbient, cfg);

  // The lighting before cel bands: without bands it is the colour itself.
  vec4 lighting = fragColor;
  if (celLevels > 0) {
    ShadingConfig unbanded = cfg;
    unbanded.celLevels = 0;
    lighting = shadeFragment(mat, texColor, attribs.positionView, attribs.normalView, sunView,
                             spotsView, nSpotLights, globalAmbient, unbanded);
  }
  positionOut = vec4(attribs.positionView, 1.0f);
  normalOut = vec4(surfaceNormal(attribs.normalView), 0.0f);
  uvOut = vec4(attribs.texCoords, 0.0f, 0.0f);
  objectOut = vec4(float(objectId + 1), 0.0f, 0.0f, 0.0f);
  lightingOut = vec4(vec3(lighting), 0.0f);
}
