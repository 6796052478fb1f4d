// Each formula of lighting.glsl (C++ build) against values worked out by hand.
#include "truelight/shading/lighting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace truelight::shading {
namespace {

constexpr float kEps = 1e-6f;

vec3 unit(float x, float y, float z) {
  return glm::normalize(vec3(x, y, z));
}

// The unit vector at `degrees` from +Y, in the XY plane.
vec3 fromUp(float degrees) {
  float a = glm::radians(degrees);
  return vec3(std::sin(a), std::cos(a), 0.0f);
}

TEST(Lambert, NormalIncidenceIsOne) {
  EXPECT_FLOAT_EQ(lambertFactor(vec3(0, 1, 0), vec3(0, 1, 0)), 1.0f);
}

TEST(Lambert, FollowsCosineAndClampsBehind) {
  EXPECT_NEAR(lambertFactor(vec3(0, 1, 0), fromUp(60.0f)), 0.5f, kEps);
  EXPECT_EQ(lambertFactor(vec3(0, 1, 0), vec3(0, -1, 0)), 0.0f);
  EXPECT_EQ(lambertFactor(vec3(0, 1, 0), vec3(1, 0, 0)), 0.0f);
}

TEST(Specular, PhongAndBlinnAreOneAtTheMirrorDirection) {
  vec3 N(0, 1, 0);
  vec3 L = unit(1, 1, 0);
  vec3 O = unit(-1, 1, 0);  // the mirror of L about N
  for (float shininess : {1.0f, 10.0f, 100.0f, 10000.0f}) {
    EXPECT_NEAR(phongFactor(N, L, O, shininess), 1.0f, 1e-3f) << shininess;
    EXPECT_NEAR(blinnFactor(N, L, O, shininess), 1.0f, 1e-3f) << shininess;
  }
  EXPECT_NEAR(specularFactor(SPECULAR_PHONG, N, L, O, 7.0f), 1.0f, 1e-5f);
  EXPECT_NEAR(specularFactor(SPECULAR_BLINN, N, L, O, 7.0f), 1.0f, 1e-5f);
}

TEST(Specular, HandWorkedOffMirrorValues) {
  // L along N, O at 60 degrees: R = N, R.O = cos 60 = 0.5; B at 30 degrees from N.
  vec3 N(0, 1, 0);
  vec3 O = fromUp(60.0f);
  EXPECT_NEAR(phongFactor(N, N, O, 2.0f), 0.25f, kEps);
  float cos30 = std::cos(glm::radians(30.0f));
  EXPECT_NEAR(blinnFactor(N, N, O, 2.0f), cos30 * cos30, kEps);
  EXPECT_EQ(specularFactor(SPECULAR_BLINN, N, N, O, 2.0f), blinnFactor(N, N, O, 2.0f));
}

TEST(Specular, ZeroWhenTheLightIsBehind) {
  vec3 N(0, 1, 0);
  EXPECT_EQ(phongFactor(N, vec3(0, -1, 0), vec3(0, -1, 0), 10.0f), 0.0f);
  EXPECT_EQ(blinnFactor(N, vec3(0, -1, 0), vec3(0, -1, 0), 10.0f), 0.0f);
  EXPECT_EQ(phongFactor(N, vec3(1, 0, 0), vec3(-1, 0, 0), 10.0f), 0.0f);  // grazing: dot = 0
}

TEST(Specular, BlinnWithoutBisectorIsZero) {
  EXPECT_EQ(blinnFactor(vec3(0, 1, 0), unit(1, 1, 0), -unit(1, 1, 0), 1.0f), 0.0f);
}

TEST(Spot, OnTheAxisIsOne) {
  float cosDelta = std::cos(glm::radians(30.0f));
  EXPECT_FLOAT_EQ(openGLSpotFactor(vec3(0, 1, 0), vec3(0, 1, 0), cosDelta, 6.0f), 1.0f);
  EXPECT_FLOAT_EQ(direct3DSpotFactor(vec3(0, 1, 0), vec3(0, 1, 0), cosDelta, 6.0f), 1.0f);
}

TEST(Spot, JustInsideIsCosToTheExponentJustOutsideIsZero) {
  float cosDelta = std::cos(glm::radians(30.0f));
  vec3 spotDir(0, 1, 0);
  float cosInside = std::cos(glm::radians(29.5f));
  EXPECT_NEAR(openGLSpotFactor(fromUp(29.5f), spotDir, cosDelta, 6.0f), std::pow(cosInside, 6.0f),
              kEps);
  EXPECT_EQ(openGLSpotFactor(fromUp(30.5f), spotDir, cosDelta, 6.0f), 0.0f);
  EXPECT_EQ(openGLSpotFactor(fromUp(120.0f), spotDir, cosDelta, 6.0f), 0.0f);
  EXPECT_EQ(spotFactor(SPOT_OPENGL, fromUp(20.0f), spotDir, cosDelta, 6.0f),
            openGLSpotFactor(fromUp(20.0f), spotDir, cosDelta, 6.0f));
}

TEST(Spot, Direct3DFadesBetweenOuterAndInnerCones) {
  float cosDelta = std::cos(glm::radians(30.0f));
  float exponent = 6.0f;
  float cosOuter = std::pow(cosDelta, 1.01f + exponent / 2.0f);  // about 46.7 degrees
  float outerDegrees = glm::degrees(std::acos(cosOuter));
  vec3 spotDir(0, 1, 0);
  EXPECT_FLOAT_EQ(direct3DSpotFactor(fromUp(29.0f), spotDir, cosDelta, exponent), 1.0f);
  EXPECT_EQ(direct3DSpotFactor(fromUp(outerDegrees + 0.5f), spotDir, cosDelta, exponent), 0.0f);
  // Half-way in cos: smoothstep(0.5) = 0.5.
  float cosHalf = 0.5f * (cosOuter + cosDelta);
  vec3 L(std::sqrt(1.0f - cosHalf * cosHalf), cosHalf, 0.0f);
  EXPECT_NEAR(direct3DSpotFactor(L, spotDir, cosDelta, exponent), 0.5f, 1e-5f);
  EXPECT_EQ(spotFactor(SPOT_DIRECT3D, L, spotDir, cosDelta, exponent),
            direct3DSpotFactor(L, spotDir, cosDelta, exponent));
}

TEST(Attenuation, OneBelowSevenZeroBeyondTenHalfAtEightAndAHalf) {
  for (float d : {0.0f, 3.0f, 6.99f, 7.0f}) EXPECT_EQ(distanceAttenuation(d), 1.0f) << d;
  for (float d : {10.0f, 10.01f, 15.0f, 1e30f}) EXPECT_EQ(distanceAttenuation(d), 0.0f) << d;
  EXPECT_FLOAT_EQ(distanceAttenuation(8.5f), 0.5f);
}

TEST(Cel, FourLevels) {
  EXPECT_EQ(celQuantize(0.0f, 4), 0.0f);
  EXPECT_EQ(celQuantize(0.2f, 4), 0.0f);
  EXPECT_EQ(celQuantize(0.3f, 4), 0.25f);
  EXPECT_EQ(celQuantize(0.6f, 4), 0.5f);
  EXPECT_EQ(celQuantize(0.99f, 4), 0.75f);
  EXPECT_EQ(celQuantize(1.0f, 4), 1.0f);
}

TEST(Cel, ZeroOrNegativeLevelsMeanOff) {
  EXPECT_EQ(celQuantize(0.3f, 0), 0.3f);
  EXPECT_EQ(celQuantize(0.3f, -2), 0.3f);
}

TEST(Guards, ZeroNormalIsViewUp) {
  EXPECT_EQ(surfaceNormal(vec3(0.0f)), vec3(0, 1, 0));
  EXPECT_EQ(surfaceNormal(vec3(1e-35f, 0.0f, 0.0f)), vec3(0, 1, 0));
  EXPECT_EQ(surfaceNormal(vec3(INFINITY, 0.0f, 0.0f)), vec3(0, 1, 0));
  EXPECT_EQ(surfaceNormal(vec3(NAN, 1.0f, 0.0f)), vec3(0, 1, 0));
}

TEST(Guards, SafeNormalizeKeepsTheDirectionOfHugeAndTinyVectors) {
  vec3 expected = unit(3, 4, 0);
  for (float scale : {1e-25f, 1e-3f, 1.0f, 1e20f, 1e37f}) {
    vec3 n = safeNormalize(scale * vec3(3, 4, 0), vec3(9.0f));
    EXPECT_NEAR(glm::distance(n, expected), 0.0f, kEps) << scale;
  }
}

TEST(Guards, SafePow) {
  EXPECT_EQ(safePow(0.0f, 0.0f), 0.0f);
  EXPECT_EQ(safePow(-0.5f, 2.0f), 0.0f);
  EXPECT_EQ(safePow(NAN, 2.0f), 0.0f);
  EXPECT_EQ(safePow(1e-40f, 0.0f), 1.0f);
  EXPECT_EQ(safePow(0.5f, 0.0f), 1.0f);
  EXPECT_FLOAT_EQ(safePow(0.5f, 2.0f), 0.25f);
  EXPECT_TRUE(std::isfinite(safePow(2.0f, 10000.0f)));
  EXPECT_EQ(safePow(0.999f, 10000.0f), std::pow(0.999f, 10000.0f));
}

TEST(Guards, NothingIsNanOrInfiniteForDegenerateInputs) {
  std::vector<vec3> vectors = {vec3(0.0f),         vec3(1e-35f),           vec3(1e-20f, 0, 0),
                               vec3(3, 4, 0),      vec3(1e20f, -1e20f, 0), vec3(0, 1, 0),
                               vec3(1, 1e-7f, 0),  vec3(0, -1, 0),         unit(1, 0.001f, 0),
                               vec3(-1e30f, 0, 1), vec3(INFINITY, 0, 0)};
  std::vector<float> shininesses = {0.0f, 1.0f, 3.0f, 10.0f, 100.0f, 1000.0f, 10000.0f};
  auto finite = [](vec4 v) { return std::isfinite(v.x + v.y + v.z + v.w); };
  Material mat{vec3(0.1f), vec3(0.2f), vec3(0.5f), vec3(0.7f), 10.0f};
  DirectionalLight sun{vec3(0.1f), vec3(1.0f), vec3(1.0f), vec3(0, -1, 0)};
  SpotLight spots[kMaxSpotLights] = {};
  spots[0] = SpotLight{vec3(0.1f), vec3(1.0f), vec3(1.0f), vec3(0, 2, 0), vec3(0, -1, 0), 6, 30};
  spots[1] = SpotLight{vec3(0.1f), vec3(1.0f), vec3(1.0f), vec3(0.0f), vec3(0.0f), 0, 90};
  for (vec3 N : vectors) {
    for (vec3 L : vectors) {
      for (vec3 O : vectors) {
        for (float s : shininesses) {
          vec3 n = safeNormalize(N, vec3(0.0f));
          vec3 l = safeNormalize(L, vec3(0.0f));
          vec3 o = safeNormalize(O, vec3(0.0f));
          ASSERT_TRUE(std::isfinite(phongFactor(n, l, o, s) + blinnFactor(n, l, o, s)));
          ASSERT_TRUE(std::isfinite(openGLSpotFactor(l, o, std::cos(glm::radians(30.0f)), s) +
                                    direct3DSpotFactor(l, o, 0.0f, s)));
        }
        mat.shininess = 10000.0f;
        sun.direction = L;
        // The default readings, and every one changed (docs/READINGS.md).
        for (ShadingConfig cfg :
             {ShadingConfig{SPECULAR_PHONG, SPOT_OPENGL, 4, SPECULAR_GATE_LAMBERT,
                            CEL_SUN_DIFFUSE_SPECULAR, SPOT_AMBIENT_CONE, TINT_AMBIENT_DIFFUSE, 0,
                            0},
              ShadingConfig{SPECULAR_BLINN, SPOT_DIRECT3D, 0, SPECULAR_GATE_OWN,
                            CEL_SUN_DIFFUSE_COLOR, SPOT_AMBIENT_UNSCALED, TINT_DIFFUSE_SPECULAR,
                            CLAMP_EACH_LIGHT_AND_SUMS, 1}}) {
          vec4 color = shadeFragment(mat, vec4(1.0f), O, N, sun, spots, 2, vec3(0.05f), cfg);
          ASSERT_TRUE(finite(color)) << "N " << N.x << "," << N.y << "," << N.z;
        }
      }
    }
  }
}

// Sun head-on on a plane (normal up), viewed along the normal: Lambert 1 and Phong 1 exactly.
TEST(ShadeFragment, SunHeadOnOnAPlane) {
  Material mat{vec3(0.1f, 0, 0), vec3(0.2f), vec3(0.5f, 0.6f, 0.7f), vec3(0.3f), 10.0f};
  DirectionalLight sun{vec3(0.1f), vec3(1.0f), vec3(0.5f), vec3(0, -1, 0)};
  SpotLight spots[kMaxSpotLights] = {};
  vec4 tex(0.5f, 1.0f, 1.0f, 0.75f);
  vec3 position(0, -1, 0);  // O = (0, 1, 0) = N = L
  vec4 color = shadeFragment(mat, tex, position, vec3(0, 2, 0), sun, spots, 0, vec3(0.05f),
                             defaultShadingConfig());
  // emission + (globalAmbient*ka + sunAmbient*ka + 1*sunDiffuse*kd) * tex + 1*sunSpecular*ks
  EXPECT_NEAR(color.r, 0.1f + (0.01f + 0.02f + 0.5f) * 0.5f + 0.15f, kEps);  // 0.515
  EXPECT_NEAR(color.g, 0.01f + 0.02f + 0.6f + 0.15f, kEps);                  // 0.78
  EXPECT_NEAR(color.b, 0.01f + 0.02f + 0.7f + 0.15f, kEps);                  // 0.88
  EXPECT_EQ(color.a, 0.75f);
}

// A spot straight above the point, pointing down; 3 units away (no attenuation).
TEST(ShadeFragment, SpotStraightAbove) {
  Material mat{vec3(0.0f), vec3(0.2f), vec3(0.5f, 0.6f, 0.7f), vec3(0.3f), 10.0f};
  DirectionalLight sun{vec3(0.0f), vec3(0.0f), vec3(0.0f), vec3(0, -1, 0)};
  SpotLight spots[kMaxSpotLights] = {};
  spots[0] = SpotLight{vec3(0.2f),    vec3(1.0f, 0.5f, 0.0f), vec3(0, 0, 1),
                       vec3(0, 2, 0), vec3(0, -1, 0),         2.0f,
                       30.0f};
  vec4 color = shadeFragment(mat, vec4(1.0f), vec3(0, -1, 0), vec3(0, 1, 0), sun, spots, 1,
                             vec3(0.0f), defaultShadingConfig());
  EXPECT_NEAR(color.r, 0.2f * 0.2f + 1.0f * 0.5f, kEps);  // 0.54
  EXPECT_NEAR(color.g, 0.2f * 0.2f + 0.5f * 0.6f, kEps);  // 0.34
  EXPECT_NEAR(color.b, 0.2f * 0.2f + 1.0f * 0.3f, kEps);  // 0.34
  EXPECT_EQ(color.a, 1.0f);
  // The same spot turned away lights nothing, not even its ambient part.
  spots[0].direction = vec3(0, 1, 0);
  color = shadeFragment(mat, vec4(1.0f), vec3(0, -1, 0), vec3(0, 1, 0), sun, spots, 1, vec3(0.0f),
                        defaultShadingConfig());
  EXPECT_EQ(vec3(color), vec3(0.0f));
}

// The same spot on its axis at distance d from the point: the attenuation halves the diffuse and
// specular terms at 8.5 units and leaves exactly none from 10 on; the ambient term is the spot
// factor's alone (1 on the axis) at every distance.
TEST(LightTerms, SpotTermsAcrossTheAttenuation) {
  Material mat{vec3(0.0f), vec3(0.2f), vec3(0.5f, 0.6f, 0.7f), vec3(0.3f), 10.0f};
  const ShadingConfig cfg = defaultShadingConfig();
  const vec3 point(0, -1, 0), N(0, 1, 0), O(0, 1, 0);  // L = N = O: both factors are 1
  for (float d : {3.0f, 8.5f, 10.0f, 12.0f, 1e6f}) {
    SpotLight spot{vec3(0.2f),     vec3(1.0f, 0.5f, 0.0f),
                   vec3(0, 0, 1),  point + vec3(0, d, 0),
                   vec3(0, -1, 0), 2.0f,
                   30.0f};
    const LightTerms t = spotLightContribution(mat, point, N, O, spot, cfg);
    const float a = distanceAttenuation(d);
    EXPECT_EQ(a, d <= 7.0f ? 1.0f : d >= 10.0f ? 0.0f : 0.5f) << d;
    EXPECT_NEAR(t.ambient.x, 0.2f * 0.2f, kEps) << d;
    EXPECT_NEAR(t.diffuse.x, a * 1.0f * 0.5f, kEps) << d;
    EXPECT_NEAR(t.diffuse.y, a * 0.5f * 0.6f, kEps) << d;
    EXPECT_NEAR(t.specular.z, a * 1.0f * 0.3f, kEps) << d;
    if (d >= 10.0f) {
      EXPECT_EQ(t.diffuse, vec3(0.0f)) << d;
      EXPECT_EQ(t.specular, vec3(0.0f)) << d;
    }
  }
}

TEST(ShadeFragment, ZeroNormalShadesLikeViewUp) {
  Material mat{vec3(0.0f), vec3(0.2f), vec3(0.5f), vec3(0.3f), 10.0f};
  DirectionalLight sun{vec3(0.1f), vec3(1.0f), vec3(0.5f), unit(0.3f, -1, 0.2f)};
  SpotLight spots[kMaxSpotLights] = {};
  vec3 position(0.5f, -1.0f, -3.0f);
  vec4 zero = shadeFragment(mat, vec4(1.0f), position, vec3(0.0f), sun, spots, 0, vec3(0.0f),
                            defaultShadingConfig());
  vec4 up = shadeFragment(mat, vec4(1.0f), position, vec3(0, 1, 0), sun, spots, 0, vec3(0.0f),
                          defaultShadingConfig());
  EXPECT_EQ(zero, up);
}

TEST(LightTerms, CelBandsOnlyTheSun) {
  Material mat{vec3(0.0f), vec3(1.0f), vec3(1.0f), vec3(1.0f), 1.0f};
  DirectionalLight sun{vec3(0.0f), vec3(1.0f), vec3(0.0f), -fromUp(50.0f)};  // N.L = 0.643
  ShadingConfig cfg = defaultShadingConfig();
  vec3 N(0, 1, 0);
  LightTerms banded = directionalLightContribution(mat, N, N, sun, cfg);
  EXPECT_FLOAT_EQ(banded.diffuse.x, 0.5f);
  cfg.celLevels = 0;
  LightTerms smooth = directionalLightContribution(mat, N, N, sun, cfg);
  EXPECT_NEAR(smooth.diffuse.x, std::cos(glm::radians(50.0f)), kEps);
}

// ---- Readings (docs/READINGS.md): each branch of ShadingConfig against a hand-worked value --

// L 100 degrees from N (N.L = -0.17), O towards the mirror of L about the plane where N.L = 0:
// the light is behind the surface, yet Phong's R.O and Blinn's B.N are > 0.
TEST(Readings, SpecularGateOwnKeepsTheTermBehindTheSurface) {
  const vec3 N(0, 1, 0), L = fromUp(100.0f), O = fromUp(-60.0f);
  ShadingConfig cfg = defaultShadingConfig();
  for (int model : {SPECULAR_PHONG, SPECULAR_BLINN}) {
    cfg.specularModel = model;
    cfg.specularGate = SPECULAR_GATE_LAMBERT;
    EXPECT_EQ(specularFactorUnder(cfg, N, L, O, 2.0f), 0.0f) << model;
    cfg.specularGate = SPECULAR_GATE_OWN;
    // R = reflect(-L, N) at -100 degrees from up, 40 degrees from O; B at 20 degrees from up.
    const float cosine =
        model == SPECULAR_PHONG ? std::cos(glm::radians(40.0f)) : std::cos(glm::radians(20.0f));
    EXPECT_NEAR(specularFactorUnder(cfg, N, L, O, 2.0f), cosine * cosine, kEps) << model;
  }
  // Where its own dot product is <= 0 the term is 0 under either gate.
  EXPECT_EQ(specularFactorUnder(cfg, N, fromUp(100.0f), fromUp(100.0f), 2.0f), 0.0f);
}

// The sun at N.L = 0.17 (below the first of 4 bands) with its highlight at O: gated by the banded
// diffuse term, the specular term is 0 there.
TEST(Readings, BandedDiffuseGateDropsTheSunsHighlightBelowTheFirstBand) {
  Material mat{vec3(0.0f), vec3(0.0f), vec3(1.0f), vec3(1.0f), 1.0f};
  const vec3 N(0, 1, 0), L = fromUp(80.0f);
  DirectionalLight sun{vec3(0.0f), vec3(1.0f), vec3(1.0f), -L};
  ShadingConfig cfg = defaultShadingConfig();
  const vec3 O = reflect(-L, N);
  EXPECT_EQ(directionalLightContribution(mat, N, O, sun, cfg).diffuse, vec3(0.0f));
  EXPECT_GT(directionalLightContribution(mat, N, O, sun, cfg).specular.x, 0.5f);
  cfg.specularGate = SPECULAR_GATE_BANDED_DIFFUSE;
  EXPECT_EQ(directionalLightContribution(mat, N, O, sun, cfg).specular, vec3(0.0f));
  // Above the first band it keeps its highlight.
  sun.direction = -fromUp(60.0f);
  EXPECT_GT(directionalLightContribution(mat, N, reflect(fromUp(-60.0f), N), sun, cfg).specular.x,
            0.0f);
}

TEST(Readings, SpecularFactorUnderTheDefaultGateIsSpecularFactor) {
  const vec3 N0(0, 1, 0);
  std::mt19937 engine(27u);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const auto direction = [&] { return safeNormalize(vec3(u(engine), u(engine), u(engine)), N0); };
  ShadingConfig cfg = defaultShadingConfig();
  for (int i = 0; i < 1000; ++i) {
    const vec3 N = direction(), L = direction(), O = direction();
    for (int model : {SPECULAR_PHONG, SPECULAR_BLINN}) {
      cfg.specularModel = model;
      ASSERT_EQ(specularFactorUnder(cfg, N, L, O, 7.0f), specularFactor(model, N, L, O, 7.0f));
    }
  }
}

// The sun at N.L = 0.643 with a highlight R.O = 0.643 (shininess 1), 4 bands: each reading of
// the cel bands.
TEST(Readings, CelTermsBandWhatTheyName) {
  Material mat{vec3(0.0f), vec3(0.0f), vec3(0.9f, 0.5f, 0.3f), vec3(1.0f), 1.0f};
  DirectionalLight sun{vec3(0.0f), vec3(1.0f), vec3(1.0f), -fromUp(50.0f)};
  const vec3 N(0, 1, 0);  // O = N: R.O = N.L
  const float c = std::cos(glm::radians(50.0f));
  ShadingConfig cfg = defaultShadingConfig();
  LightTerms t = directionalLightContribution(mat, N, N, sun, cfg);
  EXPECT_NEAR(t.diffuse.x, 0.5f * 0.9f, kEps);
  EXPECT_NEAR(t.specular.x, 0.5f, kEps);
  cfg.celTerms = CEL_SUN_DIFFUSE;
  t = directionalLightContribution(mat, N, N, sun, cfg);
  EXPECT_NEAR(t.diffuse.x, 0.5f * 0.9f, kEps);
  EXPECT_NEAR(t.specular.x, c, kEps);
  // The colour banded: floor(4 * 0.643 * kd) / 4 = 0.5, 0.25, 0 for kd = 0.9, 0.5, 0.3.
  cfg.celTerms = CEL_SUN_DIFFUSE_COLOR;
  t = directionalLightContribution(mat, N, N, sun, cfg);
  EXPECT_EQ(t.diffuse, vec3(0.5f, 0.25f, 0.0f));
  EXPECT_NEAR(t.specular.x, c, kEps);
}

// A spot 8.5 units above the point (attenuation 0.5), the point 20 degrees off its axis
// (exponent 2: f = cos^2 20) or outside its 10-degree cone (f = 0).
TEST(Readings, SpotAmbientWeights) {
  Material mat{vec3(0.0f), vec3(0.5f), vec3(0.0f), vec3(0.0f), 1.0f};
  const ShadingConfig base = defaultShadingConfig();
  const vec3 point(0, 0, 0), N(0, 1, 0);
  const float f = std::cos(glm::radians(20.0f)) * std::cos(glm::radians(20.0f));
  for (float angle : {30.0f, 10.0f}) {
    // Straight down from 8.5 units along fromUp(20): the point 20 degrees off its axis.
    SpotLight spot{vec3(0.4f),     vec3(0.0f), vec3(0.0f), 8.5f * fromUp(20.0f),
                   vec3(0, -1, 0), 2.0f,       angle};
    const float cone = angle > 20.0f ? f : 0.0f;
    const float expected[] = {cone, 1.0f, cone * 0.5f, 0.5f};
    for (int reading : {SPOT_AMBIENT_CONE, SPOT_AMBIENT_UNSCALED, SPOT_AMBIENT_CONE_ATTENUATED,
                        SPOT_AMBIENT_ATTENUATED}) {
      ShadingConfig cfg = base;
      cfg.spotAmbient = reading;
      const LightTerms t = spotLightContribution(mat, point, N, N, spot, cfg);
      EXPECT_NEAR(t.ambient.x, 0.4f * 0.5f * expected[reading], kEps) << angle << " " << reading;
    }
  }
}

TEST(Readings, TextureTintAndClampedTerms) {
  Material mat{vec3(0.1f), vec3(1.0f), vec3(1.0f), vec3(1.0f), 1.0f};
  LightTerms terms;
  terms.ambient = vec3(0.2f);
  terms.diffuse = vec3(0.4f);
  terms.specular = vec3(1.5f);
  const vec4 tex(0.5f, 0.5f, 0.5f, 0.25f);
  ShadingConfig cfg = defaultShadingConfig();
  EXPECT_EQ(composeColorUnder(mat, terms, tex, cfg), composeColor(mat, terms, tex));
  const float expected[] = {0.1f + 0.3f + 1.5f, 0.1f + 0.2f + 0.2f + 1.5f, 0.1f + 0.3f + 0.75f,
                            0.1f + 0.2f + 0.2f + 0.75f};
  for (int tint :
       {TINT_AMBIENT_DIFFUSE, TINT_DIFFUSE, TINT_AMBIENT_DIFFUSE_SPECULAR, TINT_DIFFUSE_SPECULAR}) {
    cfg.textureTint = tint;
    const vec4 c = composeColorUnder(mat, terms, tex, cfg);
    EXPECT_NEAR(c.r, expected[tint], kEps) << tint;
    EXPECT_EQ(c.a, 0.25f);
  }
  cfg.textureTint = TINT_AMBIENT_DIFFUSE;
  // Each light's terms clamped (the course's example), then their sums too.
  DirectionalLight sun{vec3(2.0f), vec3(0.0f), vec3(0.0f), vec3(0, -1, 0)};
  const vec3 up(0, 1, 0);
  EXPECT_EQ(directionalLightContribution(mat, up, up, sun, cfg).ambient, vec3(2.0f));
  cfg.clampTerms = CLAMP_EACH_LIGHT;
  EXPECT_EQ(directionalLightContribution(mat, up, up, sun, cfg).ambient, vec3(1.0f));
  EXPECT_NEAR(composeColorUnder(mat, terms, tex, cfg).r, 0.1f + 0.3f + 1.5f, kEps);
  cfg.clampTerms = CLAMP_EACH_LIGHT_AND_SUMS;
  EXPECT_EQ(directionalLightContribution(mat, up, up, sun, cfg).ambient, vec3(1.0f));
  EXPECT_NEAR(composeColorUnder(mat, terms, tex, cfg).r, 0.1f + 0.3f + 1.0f, kEps);
}

TEST(Readings, TwoSidedReversesOnlyBackFaces) {
  ShadingConfig cfg = defaultShadingConfig();
  const vec3 n(0.0f, 2.0f, 0.0f);
  EXPECT_EQ(facingNormal(n, false, cfg), n);
  cfg.twoSided = 1;
  EXPECT_EQ(facingNormal(n, true, cfg), n);
  EXPECT_EQ(facingNormal(n, false, cfg), -n);
}

}  // namespace
}  // namespace truelight::shading
