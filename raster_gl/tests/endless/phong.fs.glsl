#version 330 core
// raster_gl's phong.fs.glsl with a loop that never ends wherever the scene has spots (for the
// render time limit's tests, render_timeout_cli_test.sh), and none elsewhere: the step is 0 at
// run time, which no compiler can know. llvmpipe ends a loop after 65535 iterations (its loop
// limiter): each iteration is 32 dependent sines, so that even then a 320x180 frame takes an
// hour there (a 32x18 one takes about 35 s).
#include "truelight/shading/lighting.glsl"

#define SPIN spin = sin(spin + fragColor.g);
#define SPIN16 SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN SPIN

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
  cfg.celLevels = celLevels;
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
  float spin = 0.0f;
  if (nSpotLights > 0) {
    int step = nSpotLights > 1000 ? 1 : 0;  // a scene has at most 16 spots
    for (int i = 0; i < 10; i += step) {
      for (int j = 0; j < 10; j += step) {
        SPIN16 SPIN16
      }
    }
  }
  fragColor.a += spin * 1e-30f;
  positionOut = vec4(attribs.positionView, 1.0f);
  normalOut = vec4(surfaceNormal(attribs.normalView), 0.0f);
  uvOut = vec4(attribs.texCoords, 0.0f, 0.0f);
  objectOut = vec4(float(objectId + 1), 0.0f, 0.0f, 0.0f);
  lightingOut = vec4(vec3(lighting), 0.0f);
}
