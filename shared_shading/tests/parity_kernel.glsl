// The parity test's kernel, itself shared: the vertex shader (parity_kernel.vert) and the C++
// test (tests/shading_parity_test.cpp) run this same text over the same cases, so only the two
// builds of lighting.glsl differ. A case names a function (mode.x) and packs its inputs.
#pragma once
#include "truelight/shading/lighting.glsl"
#include "truelight/shading/prelude.glsl"

// Five 16-byte members, no padding, 80 bytes: the vertex attributes' stride.
struct ParityCase {
  vec4 a;
  vec4 b;
  vec4 c;
  vec4 d;
  ivec4 mode;  // x: PARITY_*, y..w: per kind
};

SHADING_CONST(int, PARITY_SPECULAR, 0);  // a N, b L, c O, d.x shininess -> (phong, blinn, lambert)
SHADING_CONST(int, PARITY_SPOT, 1);      // a L, b spotDir, d.x cosDelta, d.y exponent -> (gl, d3d)
SHADING_CONST(int, PARITY_ATTENUATION, 2);  // d.x distance
SHADING_CONST(int, PARITY_CEL, 3);          // d.x value, mode.y levels
SHADING_CONST(int, PARITY_POW, 4);          // d.x x, d.y e
SHADING_CONST(int, PARITY_NORMALIZE, 5);    // a v, b fallback -> xyz
// a.xyz position, b.xyz normal, c texture, d.x shininess, d.y spot count,
// mode.y specular model, mode.z spot model, mode.w cel levels -> rgba
SHADING_CONST(int, PARITY_FRAGMENT, 6);

SHADING_FN vec4 evaluateParityCase(IN(ParityCase) pc, IN(Material) baseMaterial,
                                   IN(DirectionalLight) sunView,
                                   IN_ARRAY(SpotLight, spotsView, kMaxSpotLights),
                                   IN(vec3) globalAmbient) {
  int kind = pc.mode.x;
  vec3 a = vec3(pc.a);
  vec3 b = vec3(pc.b);
  vec3 c = vec3(pc.c);
  if (kind == PARITY_SPECULAR) {
    return vec4(phongFactor(a, b, c, pc.d.x), blinnFactor(a, b, c, pc.d.x), lambertFactor(a, b),
                0.0f);
  }
  if (kind == PARITY_SPOT) {
    return vec4(openGLSpotFactor(a, b, pc.d.x, pc.d.y), direct3DSpotFactor(a, b, pc.d.x, pc.d.y),
                0.0f, 0.0f);
  }
  if (kind == PARITY_ATTENUATION) {
    return vec4(distanceAttenuation(pc.d.x), 0.0f, 0.0f, 0.0f);
  }
  if (kind == PARITY_CEL) {
    return vec4(celQuantize(pc.d.x, pc.mode.y), 0.0f, 0.0f, 0.0f);
  }
  if (kind == PARITY_POW) {
    return vec4(safePow(pc.d.x, pc.d.y), 0.0f, 0.0f, 0.0f);
  }
  if (kind == PARITY_NORMALIZE) {
    return vec4(safeNormalize(a, b), 0.0f);
  }
  Material mat = baseMaterial;
  mat.shininess = pc.d.x;
  ShadingConfig cfg;
  cfg.specularModel = pc.mode.y;
  cfg.spotModel = pc.mode.z;
  cfg.celLevels = pc.mode.w;
  return shadeFragment(mat, pc.c, a, b, sunView, spotsView, int(pc.d.y), globalAmbient, cfg);
}
