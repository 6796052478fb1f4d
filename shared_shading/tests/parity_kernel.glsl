// The parity test's kernel, itself shared: the vertex shader (parity_kernel.vert) and the C++
// test (tests/shading_parity_test.cpp) run this same text over the same cases, so only the two
// builds of lighting.glsl differ. A case names a function (mode.x) and packs its inputs.
#pragma once
#include "truelight/shading/lighting.glsl"
#include "truelight/shading/prelude.glsl"

// Seven 16-byte members, no padding, 112 bytes: the vertex attributes' stride.
struct ParityCase {
  vec4 a;
  vec4 b;
  vec4 c;
  vec4 d;
  ivec4 mode;     // x: PARITY_*, y..w: per kind
  ivec4 reading;  // fragments: specularGate, celTerms, spotAmbient, textureTint
  ivec4 facing;   // fragments: clampTerms, twoSided, frontFacing (0 or 1)
};

// a N, b L, c O, d.x shininess, mode.y model -> (phong, blinn, lambert, model's under the
// SPECULAR_GATE_OWN gate)
SHADING_CONST(int, PARITY_SPECULAR, 0);
SHADING_CONST(int, PARITY_SPOT, 1);  // a L, b spotDir, d.x cosDelta, d.y exponent -> (gl, d3d)
SHADING_CONST(int, PARITY_ATTENUATION, 2);  // d.x distance
SHADING_CONST(int, PARITY_CEL, 3);          // d.x value, mode.y levels
SHADING_CONST(int, PARITY_POW, 4);          // d.x x, d.y e
SHADING_CONST(int, PARITY_NORMALIZE, 5);    // a v, b fallback -> xyz
// a.xyz position, b.xyz normal, c texture, d.x shininess, d.y spot count,
// mode.y specular model, mode.z spot model, mode.w cel levels, the readings -> rgba
SHADING_CONST(int, PARITY_FRAGMENT, 6);

SHADING_FN vec4 evaluateParityCase(IN(ParityCase) pc, IN(Material) baseMaterial,
                                   IN(DirectionalLight) sunView,
                                   IN_ARRAY(SpotLight, spotsView, kMaxSpotLights),
                                   IN(vec3) globalAmbient) {
  int kind = pc.mode.x;
  vec3 a = vec3(pc.a);
  vec3 b = vec3(pc.b);
  vec3 c = vec3(pc.c);
  ShadingConfig cfg = defaultShadingConfig();
  if (kind == PARITY_SPECULAR) {
    cfg.specularModel = pc.mode.y;
    cfg.specularGate = SPECULAR_GATE_OWN;
    return vec4(phongFactor(a, b, c, pc.d.x), blinnFactor(a, b, c, pc.d.x), lambertFactor(a, b),
                specularFactorUnder(cfg, a, b, c, pc.d.x));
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
  cfg.specularModel = pc.mode.y;
  cfg.spotModel = pc.mode.z;
  cfg.celLevels = pc.mode.w;
  cfg.specularGate = pc.reading.x;
  cfg.celTerms = pc.reading.y;
  cfg.spotAmbient = pc.reading.z;
  cfg.textureTint = pc.reading.w;
  cfg.clampTerms = pc.facing.x;
  cfg.twoSided = pc.facing.y;
  vec3 normal = facingNormal(b, pc.facing.z != 0, cfg);
  return shadeFragment(mat, pc.c, a, normal, sunView, spotsView, int(pc.d.y), globalAmbient, cfg);
}
