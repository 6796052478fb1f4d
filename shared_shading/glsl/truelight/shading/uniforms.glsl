// The uniform interface of the course's TP2 shaders, defined once for GLSL and C++ (std140).
// Do not reorder members: the C++ build checks every offset against the std140 rules
// (include/truelight/shading/uniforms.hpp). GLSL 3.30 core: the bindings (kMaterialBlockBinding,
// kLightingBlockBinding) are set by name with glUniformBlockBinding, not in the shader.
//
// Besides these blocks the shaders declare two plain uniforms themselves:
//   uniform int nSpotLights;    // how many entries of spotLights are in use (0..kMaxSpotLights)
//   uniform vec3 globalAmbient; // scene ambient, multiplied by the material's ambient
//
// Units and frames, as the renderers fill the blocks: positions and directions in WORLD space
// (each renderer moves them to view space itself, see lighting.glsl); `direction` is the way the
// light travels (sun) or points (spot); openingAngle in degrees, in (0, 90]; exponent in [0, 128].
#pragma once
#include "truelight/shading/prelude.glsl"

SHADING_CONST(int, kMaxSpotLights, 16);
SHADING_CONST(int, kMaterialBlockBinding, 0);
SHADING_CONST(int, kLightingBlockBinding, 1);

struct Material {
  STD140_VEC3 emission;
  STD140_VEC3 ambient;
  STD140_VEC3 diffuse;
  STD140_VEC3 specular;
  STD140_FLOAT shininess;  // packs into specular's last 4 bytes
};

struct DirectionalLight {
  STD140_VEC3 ambient;
  STD140_VEC3 diffuse;
  STD140_VEC3 specular;
  STD140_VEC3 direction;
};

struct SpotLight {
  STD140_VEC3 ambient;
  STD140_VEC3 diffuse;
  STD140_VEC3 specular;
  STD140_VEC3 position;
  STD140_VEC3 direction;
  STD140_FLOAT exponent;      // packs into direction's last 4 bytes
  STD140_FLOAT openingAngle;  // degrees
};

UNIFORM_BLOCK(MaterialBlock, kMaterialBlockBinding) {
  Material mat;
};

UNIFORM_BLOCK(LightingBlock, kLightingBlockBinding) {
  DirectionalLight dirLight;
  SpotLight spotLights[kMaxSpotLights];
};
