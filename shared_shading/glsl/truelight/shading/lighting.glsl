// The lighting math of both renderers, written once (GLSL and C++, see prelude.glsl for the
// rules). Formulas, composition and guards are explained in docs/SHADING.md.
//
// Every function works in VIEW space on inputs the caller has already transformed: the caller
// builds a view-space copy of the lights (sun.direction = mat3(view) * direction,
// spot.position = (view * vec4(position, 1)).xyz, spot.direction = mat3(view) * direction).
// Matrices are deliberately not part of the shared code: each renderer owns its transforms.
#pragma once
#include "truelight/shading/prelude.glsl"
#include "truelight/shading/uniforms.glsl"

SHADING_CONST(int, SPECULAR_PHONG, 0);
SHADING_CONST(int, SPECULAR_BLINN, 1);
SHADING_CONST(int, SPOT_OPENGL, 0);
SHADING_CONST(int, SPOT_DIRECT3D, 1);
SHADING_CONST(int, kDefaultCelLevels, 4);
// The accepted readings of the points the TP2 statement leaves open (docs/READINGS.md). Each is
// a member of ShadingConfig; 0 is the reference's default everywhere.
// Which specular terms are 0: where N.L <= 0 (the course's example), only where the model's own
// dot product is <= 0, or where the light's diffuse term is 0 after its cel bands (the sun's is 0
// up to N.L = 1 / levels; a spot's, without bands, where N.L <= 0).
SHADING_CONST(int, SPECULAR_GATE_LAMBERT, 0);
SHADING_CONST(int, SPECULAR_GATE_OWN, 1);
SHADING_CONST(int, SPECULAR_GATE_BANDED_DIFFUSE, 2);
// What the cel bands quantize: the sun's diffuse and specular factors, its diffuse factor only,
// or its diffuse colour channel by channel (the course's example bands its reflected diffuse).
SHADING_CONST(int, CEL_SUN_DIFFUSE_SPECULAR, 0);
SHADING_CONST(int, CEL_SUN_DIFFUSE, 1);
SHADING_CONST(int, CEL_SUN_DIFFUSE_COLOR, 2);
// What scales a spot's ambient term: its cone factor f, nothing, f and the attenuation a, or a.
SHADING_CONST(int, SPOT_AMBIENT_CONE, 0);
SHADING_CONST(int, SPOT_AMBIENT_UNSCALED, 1);
SHADING_CONST(int, SPOT_AMBIENT_CONE_ATTENUATED, 2);
SHADING_CONST(int, SPOT_AMBIENT_ATTENUATED, 3);
// Which terms the texture multiplies (the diffuse one always).
SHADING_CONST(int, TINT_AMBIENT_DIFFUSE, 0);
SHADING_CONST(int, TINT_DIFFUSE, 1);
SHADING_CONST(int, TINT_AMBIENT_DIFFUSE_SPECULAR, 2);
SHADING_CONST(int, TINT_DIFFUSE_SPECULAR, 3);
// Which terms are clamped to [0, 1]: none, each light's (the course's example clamps each
// reflection), or each light's and their sums.
SHADING_CONST(int, CLAMP_NONE, 0);
SHADING_CONST(int, CLAMP_EACH_LIGHT, 1);
SHADING_CONST(int, CLAMP_EACH_LIGHT_AND_SUMS, 2);
SHADING_CONST(float, kAttenuationStart, 7.0f);
SHADING_CONST(float, kAttenuationEnd, 10.0f);
// A vector whose largest component is below this has no usable direction. Far above the
// denormals, which a GPU may flush to zero.
SHADING_CONST(float, kTinyComponent, 1e-30f);
// Below this width a smoothstep is treated as a step (its slope would exceed 1e6).
SHADING_CONST(float, kMinSmoothWidth, 1e-6f);
SHADING_CONST(float, kLargestFloat, 3.402823466e38f);

// Plain struct (not a block): which variant of each model to evaluate, and which accepted
// reading of each open point (docs/READINGS.md).
struct ShadingConfig {
  int specularModel;  // SPECULAR_PHONG or SPECULAR_BLINN
  int spotModel;      // SPOT_OPENGL or SPOT_DIRECT3D
  int celLevels;      // bands of the sun's terms that celTerms names; <= 0: no banding
  int specularGate;   // SPECULAR_GATE_*
  int celTerms;       // CEL_SUN_*
  int spotAmbient;    // SPOT_AMBIENT_*
  int textureTint;    // TINT_*
  int clampTerms;     // CLAMP_*
  int twoSided;       // 1: back faces lit with their normal reversed (facingNormal); 0: not
};

// What lights send towards the eye, split so that a per-vertex (Gouraud) variant can interpolate
// it and multiply by the texture per fragment. Material colours are applied; the texture is not.
struct LightTerms {
  vec3 ambient;   // to be multiplied by the texture
  vec3 diffuse;   // to be multiplied by the texture
  vec3 specular;  // added as is
};

SHADING_FN ShadingConfig defaultShadingConfig() {
  ShadingConfig cfg;
  cfg.specularModel = SPECULAR_PHONG;
  cfg.spotModel = SPOT_OPENGL;
  cfg.celLevels = kDefaultCelLevels;
  cfg.specularGate = SPECULAR_GATE_LAMBERT;
  cfg.celTerms = CEL_SUN_DIFFUSE_SPECULAR;
  cfg.spotAmbient = SPOT_AMBIENT_CONE;
  cfg.textureTint = TINT_AMBIENT_DIFFUSE;
  cfg.clampTerms = CLAMP_NONE;
  cfg.twoSided = 0;
  return cfg;
}

SHADING_FN LightTerms noLight() {
  LightTerms terms;
  terms.ambient = vec3(0.0f);
  terms.diffuse = vec3(0.0f);
  terms.specular = vec3(0.0f);
  return terms;
}

// ---- Guards ---------------------------------------------------------------------------------

// The unit vector along v, or fallback when v has no direction (zero, tiny, infinite or NaN
// components). Dividing by the largest component first keeps dot(v, v) in [1, 3], so no finite
// vector overflows or underflows. (GPUs need not honour NaN: the NaN test is for the C++ build.)
// A component is finite exactly where its magnitude is <= the largest float (a NaN compares
// false): three comparisons, where any(isnan) || any(isinf) took six tests and two reductions.
SHADING_FN vec3 safeNormalize(IN(vec3) v, IN(vec3) fallback) {
  float ax = abs(v.x), ay = abs(v.y), az = abs(v.z);
  float largest = max(max(ax, ay), az);
  if (!(ax <= kLargestFloat && ay <= kLargestFloat && az <= kLargestFloat) ||
      largest < kTinyComponent) {
    return fallback;
  }
  return normalize(v / largest);
}

// x^e for the factors of the lighting models: 0 for x <= 0 (so 0^0 is 0: a light that does not
// reach the point stays off), 1 for e == 0 and x > 0 (pow as exp2(e * log2(x)) would give NaN if
// a GPU flushed a tiny x to 0), and never infinite. e must be finite and >= 0.
SHADING_FN float safePow(float x, float e) {
  if (isnan(x) || x <= 0.0f) {
    return 0.0f;
  }
  if (e == 0.0f) {
    return 1.0f;
  }
  return min(pow(x, e), kLargestFloat);
}

// smoothstep with edge0 < edge1 required; a width below kMinSmoothWidth (or reversed edges)
// becomes a step at edge1 instead of a division by (almost) zero.
SHADING_FN float safeSmoothstep(float edge0, float edge1, float x) {
  float width = edge1 - edge0;
  if (width < kMinSmoothWidth) {
    return x >= edge1 ? 1.0f : 0.0f;
  }
  float t = clamp((x - edge0) / width, 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A surface without a usable normal (zero, or not finite) is lit as if it faced view-space up:
// a deterministic, visible choice, the same in both renderers (docs/SHADING.md, "Guards").
SHADING_FN vec3 viewUp() {
  return vec3(0.0f, 1.0f, 0.0f);
}

SHADING_FN vec3 surfaceNormal(IN(vec3) normalView) {
  return safeNormalize(normalView, viewUp());
}

// The point -> eye direction. A point at the eye itself (never rasterized: it lies before the
// near plane) looks along +Z, towards where the camera would be.
SHADING_FN vec3 observerDirection(IN(vec3) positionView) {
  return safeNormalize(-positionView, vec3(0.0f, 0.0f, 1.0f));
}

// The normal a fragment is lit with: under two-sided lighting (cfg.twoSided, the course's
// example: gl_FrontFacing ? normal : -normal) a back face's normal reversed; otherwise as given.
SHADING_FN vec3 facingNormal(IN(vec3) normalView, bool frontFacing, IN(ShadingConfig) cfg) {
  if (cfg.twoSided != 0 && !frontFacing) {
    return -normalView;
  }
  return normalView;
}

// ---- Reflection models (N, L, O unit; L: point -> light, O: point -> eye) --------------------

SHADING_FN float lambertFactor(IN(vec3) N, IN(vec3) L) {
  return max(dot(N, L), 0.0f);
}

// The annex's dot products: Phong's R . O with R = reflect(-L, N), Blinn's B . N with
// B = normalize(L + O) (0 when L = -O: no bisector).
SHADING_FN float phongCosine(IN(vec3) N, IN(vec3) L, IN(vec3) O) {
  vec3 R = reflect(-L, N);
  return dot(R, O);
}

SHADING_FN float blinnCosine(IN(vec3) N, IN(vec3) L, IN(vec3) O) {
  vec3 B = safeNormalize(L + O, vec3(0.0f));
  return dot(B, N);
}

// (R . O)^shininess; 0 when the light is behind the surface.
SHADING_FN float phongFactor(IN(vec3) N, IN(vec3) L, IN(vec3) O, float shininess) {
  if (dot(N, L) <= 0.0f) {
    return 0.0f;
  }
  return safePow(clamp(phongCosine(N, L, O), 0.0f, 1.0f), shininess);
}

// (B . N)^shininess; 0 when the light is behind the surface, and when L = -O.
SHADING_FN float blinnFactor(IN(vec3) N, IN(vec3) L, IN(vec3) O, float shininess) {
  if (dot(N, L) <= 0.0f) {
    return 0.0f;
  }
  return safePow(clamp(blinnCosine(N, L, O), 0.0f, 1.0f), shininess);
}

SHADING_FN float specularFactor(int model, IN(vec3) N, IN(vec3) L, IN(vec3) O, float shininess) {
  if (model == SPECULAR_BLINN) {
    return blinnFactor(N, L, O, shininess);
  }
  return phongFactor(N, L, O, shininess);
}

// The specular factor of cfg's model under its gate: SPECULAR_GATE_OWN keeps the term where
// N.L <= 0 as long as the model's own dot product is > 0. (SPECULAR_GATE_BANDED_DIFFUSE is
// SPECULAR_GATE_LAMBERT here; directionalLightContribution adds the sun's bands.)
SHADING_FN float specularFactorUnder(IN(ShadingConfig) cfg, IN(vec3) N, IN(vec3) L, IN(vec3) O,
                                     float shininess) {
  if (cfg.specularGate == SPECULAR_GATE_OWN) {
    float cosine =
        cfg.specularModel == SPECULAR_BLINN ? blinnCosine(N, L, O) : phongCosine(N, L, O);
    return safePow(clamp(cosine, 0.0f, 1.0f), shininess);
  }
  return specularFactor(cfg.specularModel, N, L, O, shininess);
}

// ---- Spots (L: unit, point -> light; spotDir: unit, = -(view-space spot direction)) ----------

// The course's OpenGL model: (cos gamma)^c inside the cone (cos gamma > cos delta), 0 outside.
SHADING_FN float openGLSpotFactor(IN(vec3) L, IN(vec3) spotDir, float cosDelta, float exponent) {
  float cosGamma = dot(L, spotDir);
  if (cosGamma > cosDelta) {
    return safePow(min(cosGamma, 1.0f), exponent);
  }
  return 0.0f;
}

// The Direct3D-like model's outer cone, cosOuter = (cos delta)^(1.01 + c/2): a slightly wider
// cone, wider for sharper spots. No light reaches beyond it.
SHADING_FN float direct3DOuterCosine(float cosDelta, float exponent) {
  return safePow(cosDelta, 1.01f + 0.5f * exponent);
}

// The course's Direct3D-like model: a smooth edge from cosOuter up to cosInner = cos delta; full
// inside.
SHADING_FN float direct3DSpotFactor(IN(vec3) L, IN(vec3) spotDir, float cosDelta, float exponent) {
  float cosGamma = dot(L, spotDir);
  float cosInner = cosDelta;
  float cosOuter = direct3DOuterCosine(cosDelta, exponent);
  return safeSmoothstep(cosOuter, cosInner, cosGamma);
}

SHADING_FN float spotFactor(int model, IN(vec3) L, IN(vec3) spotDir, float cosDelta,
                            float exponent) {
  if (model == SPOT_DIRECT3D) {
    return direct3DSpotFactor(L, spotDir, cosDelta, exponent);
  }
  return openGLSpotFactor(L, spotDir, cosDelta, exponent);
}

// The course's custom attenuation of spots: 1 up to 7 units, 0 from 10 on, smooth in between.
SHADING_FN float distanceAttenuation(float d) {
  return 1.0f - smoothstep(kAttenuationStart, kAttenuationEnd, d);
}

// Cel shading: floor(x * levels) / levels, so 4 levels give 0, .25, .5, .75 (and 1 at x = 1).
SHADING_FN float celQuantize(float x, int levels) {
  if (levels <= 0) {
    return x;
  }
  return floor(x * float(levels)) / float(levels);
}

// celQuantize channel by channel (cel bands on a colour: CEL_SUN_DIFFUSE_COLOR).
SHADING_FN vec3 celQuantizeColor(IN(vec3) c, int levels) {
  return vec3(celQuantize(c.x, levels), celQuantize(c.y, levels), celQuantize(c.z, levels));
}

// A spot's ambient weight under cfg.spotAmbient, from its cone factor and its attenuation.
SHADING_FN float spotAmbientWeight(int reading, float coneFactor, float attenuation) {
  if (reading == SPOT_AMBIENT_UNSCALED) {
    return 1.0f;
  }
  if (reading == SPOT_AMBIENT_CONE_ATTENUATED) {
    return coneFactor * attenuation;
  }
  if (reading == SPOT_AMBIENT_ATTENUATED) {
    return attenuation;
  }
  return coneFactor;
}

// One light's terms clamped to [0, 1] where cfg.clampTerms asks; as given otherwise.
SHADING_FN LightTerms clampedTermsUnder(IN(ShadingConfig) cfg, IN(LightTerms) terms) {
  if (cfg.clampTerms == CLAMP_NONE) {
    return terms;
  }
  LightTerms clamped;
  clamped.ambient = clamp(terms.ambient, 0.0f, 1.0f);
  clamped.diffuse = clamp(terms.diffuse, 0.0f, 1.0f);
  clamped.specular = clamp(terms.specular, 0.0f, 1.0f);
  return clamped;
}

SHADING_FN bool textureTintsAmbient(IN(ShadingConfig) cfg) {
  return cfg.textureTint == TINT_AMBIENT_DIFFUSE ||
         cfg.textureTint == TINT_AMBIENT_DIFFUSE_SPECULAR;
}

SHADING_FN bool textureTintsSpecular(IN(ShadingConfig) cfg) {
  return cfg.textureTint == TINT_AMBIENT_DIFFUSE_SPECULAR ||
         cfg.textureTint == TINT_DIFFUSE_SPECULAR;
}

// ---- Per-light contributions ----------------------------------------------------------------

// sun.direction: view space, the way the light travels (L = -direction). Cel bands apply to the
// sun only, to the terms cfg.celTerms names (cfg.celLevels <= 0 gives the unbanded lighting).
SHADING_FN LightTerms directionalLightContribution(IN(Material) mat, IN(vec3) N, IN(vec3) O,
                                                   IN(DirectionalLight) sun,
                                                   IN(ShadingConfig) cfg) {
  vec3 L = safeNormalize(-sun.direction, vec3(0.0f));
  float lambert = lambertFactor(N, L);
  float spec = specularFactorUnder(cfg, N, L, O, mat.shininess);
  float diffuseFactor =
      cfg.celTerms == CEL_SUN_DIFFUSE_COLOR ? lambert : celQuantize(lambert, cfg.celLevels);
  float specFactor =
      cfg.celTerms == CEL_SUN_DIFFUSE_SPECULAR ? celQuantize(spec, cfg.celLevels) : spec;
  LightTerms terms;
  terms.ambient = sun.ambient * mat.ambient;
  terms.diffuse = diffuseFactor * sun.diffuse * mat.diffuse;
  if (cfg.celTerms == CEL_SUN_DIFFUSE_COLOR) {
    terms.diffuse = celQuantizeColor(terms.diffuse, cfg.celLevels);
  }
  terms.specular = specFactor * sun.specular * mat.specular;
  bool noDiffuse =
      cfg.celTerms == CEL_SUN_DIFFUSE_COLOR ? terms.diffuse == vec3(0.0f) : diffuseFactor <= 0.0f;
  if (cfg.specularGate == SPECULAR_GATE_BANDED_DIFFUSE && noDiffuse) {
    terms.specular = vec3(0.0f);
  }
  return clampedTermsUnder(cfg, terms);
}

// A spot's cone, the same at every point it lights: its axis as the annex's spotDir
// (= -direction, unit) and cos delta. A caller lighting many points with one spot may compute it
// once (spotCone) and pass it to spotLightContributionInCone.
struct SpotCone {
  vec3 axis;
  float cosDelta;
};

// Where a spot reaches a point: the unit direction to it (point -> spot), its cone factor and its
// distance attenuation.
struct SpotReach {
  vec3 L;
  float coneFactor;
  float attenuation;
};

SHADING_FN SpotCone spotCone(IN(SpotLight) spot) {
  SpotCone cone;
  cone.axis = safeNormalize(-spot.direction, vec3(0.0f));
  // cos(90 degrees) rounds to -4e-8 in float: clamp so a 90-degree cone stops at the plane.
  cone.cosDelta = max(cos(radians(spot.openingAngle)), 0.0f);
  return cone;
}

SHADING_FN SpotReach spotReachAt(IN(vec3) positionView, IN(SpotLight) spot, IN(SpotCone) cone,
                                 IN(ShadingConfig) cfg) {
  vec3 toLight = spot.position - positionView;
  SpotReach r;
  r.L = safeNormalize(toLight, vec3(0.0f));
  r.coneFactor = spotFactor(cfg.spotModel, r.L, cone.axis, cone.cosDelta, spot.exponent);
  r.attenuation = distanceAttenuation(length(toLight));
  return r;
}

// A spot's ambient term where it reaches as r says (before clampedTermsUnder).
SHADING_FN vec3 spotAmbientTerm(IN(Material) mat, IN(SpotLight) spot, IN(SpotReach) r,
                                IN(ShadingConfig) cfg) {
  return spotAmbientWeight(cfg.spotAmbient, r.coneFactor, r.attenuation) * spot.ambient *
         mat.ambient;
}

// spot.position, spot.direction: view space; spot.direction is where the spot points, so the
// annex's spotDir = -direction. The spot factor scales all three terms (the ambient one as
// cfg.spotAmbient says: by default by the spot factor alone), the distance attenuation the
// diffuse and specular ones. A point exactly at the spot gets no diffuse or specular light.
// `cone` is spotCone(spot).
// Where coneFactor * attenuation is 0 (beyond the attenuation's end, outside the cone) the
// diffuse and specular terms are 0 without their factors: the same values, since the factors
// and the colours are finite and >= 0 (the scene format bounds colours) and the factors would
// be multiplied by that 0 first.
SHADING_FN LightTerms spotLightContributionInCone(IN(Material) mat, IN(vec3) positionView,
                                                  IN(vec3) N, IN(vec3) O, IN(SpotLight) spot,
                                                  IN(SpotCone) cone, IN(ShadingConfig) cfg) {
  SpotReach r = spotReachAt(positionView, spot, cone, cfg);
  float reach = r.coneFactor * r.attenuation;
  LightTerms terms;
  terms.ambient = spotAmbientTerm(mat, spot, r, cfg);
  terms.diffuse = vec3(0.0f);
  terms.specular = vec3(0.0f);
  if (reach > 0.0f) {
    float diffuseFactor = lambertFactor(N, r.L);
    float specFactor = specularFactorUnder(cfg, N, r.L, O, mat.shininess);
    terms.diffuse = (reach * diffuseFactor) * spot.diffuse * mat.diffuse;
    terms.specular = (reach * specFactor) * spot.specular * mat.specular;
  }
  return clampedTermsUnder(cfg, terms);
}

SHADING_FN LightTerms spotLightContribution(IN(Material) mat, IN(vec3) positionView, IN(vec3) N,
                                            IN(vec3) O, IN(SpotLight) spot, IN(ShadingConfig) cfg) {
  return spotLightContributionInCone(mat, positionView, N, O, spot, spotCone(spot), cfg);
}

SHADING_FN LightTerms addLightTerms(IN(LightTerms) a, IN(LightTerms) b) {
  LightTerms sum;
  sum.ambient = a.ambient + b.ambient;
  sum.diffuse = a.diffuse + b.diffuse;
  sum.specular = a.specular + b.specular;
  return sum;
}

// ---- Whole evaluation -----------------------------------------------------------------------

// Every light at one point (vertex or fragment), global ambient included. normalView need not be
// unit (it is normalized here, after interpolation); spotsView[0 .. nSpots-1] are used.
SHADING_FN LightTerms accumulateLighting(IN(Material) mat, IN(vec3) positionView,
                                         IN(vec3) normalView, IN(DirectionalLight) sunView,
                                         IN_ARRAY(SpotLight, spotsView, kMaxSpotLights), int nSpots,
                                         IN(vec3) globalAmbient, IN(ShadingConfig) cfg) {
  vec3 N = surfaceNormal(normalView);
  vec3 O = observerDirection(positionView);
  LightTerms sum = noLight();
  sum.ambient = globalAmbient * mat.ambient;
  sum = addLightTerms(sum, directionalLightContribution(mat, N, O, sunView, cfg));
  int count = min(nSpots, kMaxSpotLights);
  for (int i = 0; i < count; ++i) {
    sum = addLightTerms(sum, spotLightContribution(mat, positionView, N, O, spotsView[i], cfg));
  }
  return sum;
}

// color = emission + (ambient + diffuse) * texture + specular; alpha = texture alpha.
SHADING_FN vec4 composeColor(IN(Material) mat, IN(LightTerms) terms, IN(vec4) texColor) {
  vec3 rgb = mat.emission + (terms.ambient + terms.diffuse) * vec3(texColor) + terms.specular;
  return vec4(rgb, texColor.a);
}

// composeColor under cfg's readings: the summed terms clamped to [0, 1] under
// CLAMP_EACH_LIGHT_AND_SUMS, the texture on the terms cfg.textureTint names. The default is
// composeColor itself.
SHADING_FN vec4 composeColorUnder(IN(Material) mat, IN(LightTerms) terms, IN(vec4) texColor,
                                  IN(ShadingConfig) cfg) {
  LightTerms t = terms;
  if (cfg.clampTerms == CLAMP_EACH_LIGHT_AND_SUMS) {
    t = clampedTermsUnder(cfg, terms);
  }
  if (cfg.textureTint == TINT_AMBIENT_DIFFUSE) {
    return composeColor(mat, t, texColor);
  }
  vec3 tex = vec3(texColor);
  vec3 ambientTint = textureTintsAmbient(cfg) ? tex : vec3(1.0f);
  vec3 specularTint = textureTintsSpecular(cfg) ? tex : vec3(1.0f);
  vec3 rgb = mat.emission + t.ambient * ambientTint + t.diffuse * tex + t.specular * specularTint;
  return vec4(rgb, texColor.a);
}

SHADING_FN vec4 shadeFragment(IN(Material) mat, IN(vec4) texColor, IN(vec3) positionView,
                              IN(vec3) normalView, IN(DirectionalLight) sunView,
                              IN_ARRAY(SpotLight, spotsView, kMaxSpotLights), int nSpots,
                              IN(vec3) globalAmbient, IN(ShadingConfig) cfg) {
  LightTerms terms = accumulateLighting(mat, positionView, normalView, sunView, spotsView, nSpots,
                                        globalAmbient, cfg);
  return composeColorUnder(mat, terms, texColor, cfg);
}
