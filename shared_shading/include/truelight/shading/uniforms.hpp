// The TP2 uniform blocks in C++, compiled from the same text as the shaders' blocks
// (glsl/truelight/shading/uniforms.glsl), with every std140 offset checked at compile time.
// Upload a MaterialBlock / LightingBlock as raw bytes: its layout is the shader's.
#pragma once

#include <cstddef>

#include "truelight/shading/glsl_macros.hpp"

namespace truelight::shading {
#include "truelight/shading/uniforms.glsl"
}  // namespace truelight::shading

#include "truelight/shading/glsl_macros_undef.hpp"

namespace truelight::shading {

// std140: vec3 aligned on 16, a following float packs into its last 4 bytes, a struct is aligned
// on 16 and its size rounded up to 16, an array of structs has a stride of that size.
static_assert(offsetof(Material, emission) == 0);
static_assert(offsetof(Material, ambient) == 16);
static_assert(offsetof(Material, diffuse) == 32);
static_assert(offsetof(Material, specular) == 48);
static_assert(offsetof(Material, shininess) == 60);
static_assert(sizeof(Material) == 64 && alignof(Material) == 16);

static_assert(offsetof(DirectionalLight, ambient) == 0);
static_assert(offsetof(DirectionalLight, diffuse) == 16);
static_assert(offsetof(DirectionalLight, specular) == 32);
static_assert(offsetof(DirectionalLight, direction) == 48);
static_assert(sizeof(DirectionalLight) == 64 && alignof(DirectionalLight) == 16);

static_assert(offsetof(SpotLight, ambient) == 0);
static_assert(offsetof(SpotLight, diffuse) == 16);
static_assert(offsetof(SpotLight, specular) == 32);
static_assert(offsetof(SpotLight, position) == 48);
static_assert(offsetof(SpotLight, direction) == 64);
static_assert(offsetof(SpotLight, exponent) == 76);
static_assert(offsetof(SpotLight, openingAngle) == 80);
static_assert(sizeof(SpotLight) == 96 && alignof(SpotLight) == 16);

static_assert(offsetof(MaterialBlock, mat) == 0);
static_assert(sizeof(MaterialBlock) == 64);

static_assert(offsetof(LightingBlock, dirLight) == 0);
static_assert(offsetof(LightingBlock, spotLights) == 64);
static_assert(sizeof(LightingBlock::spotLights) == kMaxSpotLights * 96);  // stride 96
static_assert(sizeof(LightingBlock) == 1600);

static_assert(kMaxSpotLights == 16);

}  // namespace truelight::shading
