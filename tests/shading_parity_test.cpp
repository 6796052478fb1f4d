// Parity of the two builds of the shared lighting: the GLSL build (a vertex shader whose outputs
// transform feedback captures, on the EGL context: OpenGL 3.3, so llvmpipe and softpipe alike)
// and the C++ build (GLM) evaluate the same cases through the same kernel text
// (shared_shading/tests/parity_kernel.glsl), and every result is compared.
//
// Tolerance (per result, |glsl - cpp| <= tol):
//   tol = kAbs + |cpp| * (kRel + sensitivity * kCos) (+ a slope term for smooth spot edges)
// - kAbs = 2e-6: results are colours and factors of order 1, sums of at most ~20 non-negative
//   terms; float32 rounding of such sums stays below 1e-6.
// - kRel = 4e-6 (about 64 ulp): GLSL lets pow, exp2, log2, cos and division be approximate;
//   llvmpipe's pow is exp2(e * log2(x)) with ~1e-7 relative error in each step, amplified by
//   |e * log2(x)| (up to ~20 for results above kAbs).
// - kCos = 5e-7 (about 8 ulp of 1): how far a cosine computed by the two builds (normalize, dot,
//   reflect, with or without fused multiply-adds) may differ. A power x^e turns a relative error
//   dx into e * dx, so the sensitivity is the shininess (and the spot exponent): at shininess
//   10000 the two builds may legitimately differ by 0.5 %.
// - Direct3D spots: smoothstep over [cosOuter, cosDelta] has slope 1.5 / width, times the same
//   cosine error.
// Thresholds: the OpenGL cone edge (cos gamma = cos delta), the cel band edges (x * levels an
// integer) and the "light behind the surface" test (N.L = 0) are discontinuities; where the C++
// value is within kThresholdEps (scaled by the sensitivity) of one, the two builds may land on
// different sides. Such cases are still compared and counted; only their disagreements are
// allowed, and they are reported.
#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/shading/glsl_source.hpp"
#include "truelight/shading/lighting.hpp"
// The kernel, compiled as C++ in the namespace of the shared functions.
#include "truelight/shading/glsl_macros.hpp"
namespace truelight::shading {
#include "parity_kernel.glsl"
}  // namespace truelight::shading
#include "truelight/shading/glsl_macros_undef.hpp"

namespace truelight::shading {
namespace {

namespace fs = std::filesystem;
using raster_gl::EglContext;

static_assert(sizeof(ParityCase) == 112, "ParityCase is the vertex stride: seven 16-byte members");

constexpr float kAbs = 2e-6f;
constexpr float kRel = 4e-6f;
constexpr float kCos = 5e-7f;
constexpr float kThresholdEps = 1e-4f;  // cos(radians(angle)) on a GPU is the loosest input

// ---- Test lighting, already in view space ---------------------------------------------------

struct TestLighting {
  Material material;
  DirectionalLight sun;
  SpotLight spots[kMaxSpotLights];
  vec3 globalAmbient;
};

TestLighting makeLighting() {
  TestLighting lighting{};
  lighting.material = {vec3(0.02f, 0.01f, 0.0f), vec3(0.3f, 0.35f, 0.4f), vec3(0.8f, 0.7f, 0.6f),
                       vec3(0.9f), 10.0f};
  lighting.sun = {vec3(0.1f), vec3(0.8f, 0.8f, 0.7f), vec3(0.6f), normalize(vec3(0.3f, -1, -0.4f))};
  // Spots around the sample region (x, y in [-6, 6], z in [-15, -0.5]), sharp to wide.
  const float exponents[] = {0.0f, 6.0f, 32.0f, 128.0f};
  const float angles[] = {20.0f, 45.0f, 60.0f, 90.0f};
  const vec3 positions[] = {vec3(0, 5, -6), vec3(-4, 3, -3), vec3(5, 0, -10), vec3(1, -2, -1)};
  const vec3 directions[] = {vec3(0, -1, 0), vec3(1, -1, -0.5f), vec3(-1, 0.1f, 0.2f),
                             vec3(0, 0.3f, -1)};
  for (int i = 0; i < 4; ++i) {
    lighting.spots[i] = {vec3(0.05f * float(i + 1)),
                         vec3(1.0f, 0.9f, 0.8f),
                         vec3(0.7f),
                         positions[i],
                         directions[i],
                         exponents[i],
                         angles[i]};
  }
  lighting.globalAmbient = vec3(0.05f);
  return lighting;
}

// ---- Cases ----------------------------------------------------------------------------------

struct Case {
  ParityCase pc;
  float sensitivity = 0.0f;  // amplification of a cosine error (shininess, exponents)
  float slope = 0.0f;        // 1 / width of the narrowest smooth spot edge involved
  bool nearThreshold = false;
};

class Random {
 public:
  float uniform(float lo, float hi) {
    return lo + (hi - lo) * float(engine_() >> 8) * (1.0f / 16777216.0f);
  }
  vec3 direction() {
    float z = uniform(-1.0f, 1.0f);
    float phi = uniform(0.0f, 6.2831853f);
    float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return vec3(r * std::cos(phi), r * std::sin(phi), z);
  }

 private:
  std::mt19937 engine_{20251212u};
};

ParityCase makeCase(int kind, vec3 a, vec3 b, vec3 c, vec4 d, ivec4 extra = ivec4(0)) {
  // The default readings, lit from the front.
  return ParityCase{
      vec4(a, 0.0f), vec4(b, 0.0f),    vec4(c, 0.0f), d, ivec4(kind, extra.y, extra.z, extra.w),
      ivec4(0),      ivec4(0, 0, 1, 0)};
}

std::vector<float> shininessLadder() {  // 1 .. 10000, log-spaced
  std::vector<float> values;
  for (int i = 0; i <= 8; ++i) values.push_back(std::pow(10.0f, 0.5f * float(i)));
  return values;
}

// The unit vector at `degrees` from `axis` (unit), turned towards `side` (unit, not along axis).
vec3 tilted(vec3 axis, vec3 side, float degrees) {
  vec3 ortho = normalize(side - dot(side, axis) * axis);
  float a = glm::radians(degrees);
  return std::cos(a) * axis + std::sin(a) * ortho;
}

// The band edges are k / levels for k = 1 .. levels (0 is no edge: the factors are never below it).
bool nearCelEdge(float x, int levels, float eps) {
  if (levels <= 0) return false;
  float scaled = x * float(levels);
  return scaled > 0.5f && std::abs(scaled - std::round(scaled)) < eps * float(levels);
}

void addSpecularCases(std::vector<Case>& cases, Random& random) {
  std::vector<vec3> normals = {vec3(0, 1, 0), vec3(0, 0, 1), normalize(vec3(1, 2, 3))};
  for (int i = 0; i < 3; ++i) normals.push_back(random.direction());
  for (vec3 N : normals) {
    std::vector<vec3> lights;
    for (int i = 0; i < 12; ++i) lights.push_back(random.direction());
    for (float grazing : {89.0f, 89.9f, 89.99f, 90.0f, 90.01f}) {  // around N.L = 0
      lights.push_back(tilted(N, random.direction(), grazing));
    }
    for (vec3 L : lights) {
      std::vector<vec3> observers = {reflect(-L, N), N};  // the mirror direction, where Phong is 1
      for (float off : {0.01f, 0.1f, 1.0f, 5.0f}) {
        observers.push_back(tilted(reflect(-L, N), random.direction(), off));
      }
      for (int i = 0; i < 6; ++i) observers.push_back(random.direction());
      for (vec3 O : observers) {
        for (float shininess : shininessLadder()) {
          Case c;
          const int model = static_cast<int>(cases.size() % 2);  // the ungated term's model
          c.pc =
              makeCase(PARITY_SPECULAR, N, L, O, vec4(shininess, 0, 0, 0), ivec4(0, model, 0, 0));
          c.sensitivity = shininess;
          c.nearThreshold = std::abs(dot(N, L)) < kThresholdEps;
          cases.push_back(c);
        }
      }
    }
  }
}

void addSpotCases(std::vector<Case>& cases, Random& random) {
  for (float angle : {5.0f, 20.0f, 30.0f, 45.0f, 60.0f, 89.0f, 90.0f}) {
    float cosDelta = std::max(std::cos(glm::radians(angle)), 0.0f);
    for (float exponent : {0.0f, 1.0f, 6.0f, 32.0f, 128.0f}) {
      float cosOuter = safePow(cosDelta, 1.01f + 0.5f * exponent);
      float width = cosDelta - cosOuter;
      vec3 spotDir = random.direction();
      std::vector<float> gammas;
      for (float offset :
           {-10.0f, -1.0f, -0.1f, -0.01f, -0.001f, 0.0f, 0.001f, 0.01f, 0.1f, 1.0f, 10.0f}) {
        gammas.push_back(angle + offset);
      }
      for (int i = 0; i < 12; ++i) gammas.push_back(random.uniform(0.0f, 180.0f));
      float outerAngle = glm::degrees(std::acos(cosOuter));
      for (float offset : {-0.1f, 0.0f, 0.1f}) gammas.push_back(outerAngle + offset);
      for (float gamma : gammas) {
        vec3 L = tilted(spotDir, random.direction(), gamma);
        Case c;
        c.pc = makeCase(PARITY_SPOT, L, spotDir, vec3(0.0f), vec4(cosDelta, exponent, 0, 0));
        c.sensitivity = exponent;
        c.slope = width >= kMinSmoothWidth ? 1.0f / width : 0.0f;
        c.nearThreshold = std::abs(dot(L, spotDir) - cosDelta) < kThresholdEps;
        cases.push_back(c);
      }
    }
  }
}

void addScalarCases(std::vector<Case>& cases) {
  for (int i = 0; i <= 1500; ++i) {
    Case c;
    c.pc = makeCase(PARITY_ATTENUATION, vec3(0), vec3(0), vec3(0), vec4(0.01f * float(i), 0, 0, 0));
    cases.push_back(c);
  }
  for (int levels : {-1, 0, 1, 2, 3, 4, 8}) {
    for (int i = 0; i <= 1000; ++i) {
      float x = 0.001f * float(i);
      Case c;
      c.pc =
          makeCase(PARITY_CEL, vec3(0), vec3(0), vec3(0), vec4(x, 0, 0, 0), ivec4(0, levels, 0, 0));
      c.nearThreshold = nearCelEdge(x, levels, 1e-6f);
      cases.push_back(c);
    }
  }
  std::vector<float> bases = {-1.0f, 0.0f, 1e-38f, 1e-30f, 1.0f, 1.0000001f, 2.0f, 1e30f};
  for (int i = 0; i <= 60; ++i) bases.push_back(std::pow(10.0f, -0.1f * float(i)));  // 1 .. 1e-6
  for (int i = 1; i <= 40; ++i) bases.push_back(1.0f - std::pow(10.0f, -0.1f * float(i)));
  for (float x : bases) {
    for (float e : {0.0f, 0.5f, 1.0f, 2.0f, 10.0f, 100.0f, 1000.0f, 10000.0f}) {
      Case c;
      c.pc = makeCase(PARITY_POW, vec3(0), vec3(0), vec3(0), vec4(x, e, 0, 0));
      // exp2(e * log2(x)): log2 has an absolute error of ~1e-7 near x = 1, times e.
      c.sensitivity = e;
      cases.push_back(c);
    }
  }
}

void addNormalizeCases(std::vector<Case>& cases, Random& random) {
  std::vector<vec3> vectors = {vec3(0.0f),
                               vec3(1e-31f, 0, 0),
                               vec3(0, -1e-29f, 0),
                               vec3(3e-25f, 4e-25f, 0),
                               vec3(1e20f, -2e20f, 3e20f),
                               vec3(3e38f, 3e38f, 0),
                               vec3(INFINITY, 1, 0),
                               vec3(0, 0, -INFINITY)};
  for (int i = 0; i < 200; ++i) {
    float scale = std::pow(10.0f, random.uniform(-20.0f, 20.0f));
    vectors.push_back(scale * random.direction());
  }
  for (vec3 v : vectors) {
    Case c;
    c.pc = makeCase(PARITY_NORMALIZE, v, vec3(0, 1, 0), vec3(0), vec4(0));
    cases.push_back(c);
  }
}

// Marks a fragment case near a discontinuity: N.L = 0 for any light, the OpenGL cone edge, a
// cel edge of the sun's factors. Uses the shared functions (C++ build) for the intermediates.
bool fragmentNearThreshold(const ParityCase& pc, const TestLighting& lighting) {
  ShadingConfig cfg = defaultShadingConfig();
  cfg.twoSided = pc.facing.y;
  vec3 N = surfaceNormal(facingNormal(vec3(pc.b), pc.facing.z != 0, cfg));
  vec3 O = observerDirection(vec3(pc.a));
  int celLevels = pc.mode.w;
  float shininess = pc.d.x;
  vec3 sunL = safeNormalize(-lighting.sun.direction, vec3(0.0f));
  if (std::abs(dot(N, sunL)) < kThresholdEps) return true;
  float lambert = lambertFactor(N, sunL);
  float spec = specularFactor(pc.mode.y, N, sunL, O, shininess);
  float specEps = kThresholdEps + spec * shininess * kCos * 4.0f;
  const int celTerms = pc.reading.y;
  if (celTerms != CEL_SUN_DIFFUSE_COLOR && nearCelEdge(lambert, celLevels, kThresholdEps)) {
    return true;
  }
  if (celTerms == CEL_SUN_DIFFUSE_SPECULAR && nearCelEdge(spec, celLevels, specEps)) return true;
  if (celTerms == CEL_SUN_DIFFUSE_COLOR) {
    const vec3 colour = lambert * lighting.sun.diffuse * lighting.material.diffuse;
    for (int k = 0; k < 3; ++k) {
      if (nearCelEdge(colour[k], celLevels, kThresholdEps)) return true;
    }
  }
  for (int i = 0; i < int(pc.d.y); ++i) {
    const SpotLight& spot = lighting.spots[i];
    vec3 L = safeNormalize(spot.position - vec3(pc.a), vec3(0.0f));
    vec3 spotDir = safeNormalize(-spot.direction, vec3(0.0f));
    float cosDelta = std::max(std::cos(glm::radians(spot.openingAngle)), 0.0f);
    if (std::abs(dot(N, L)) < kThresholdEps) return true;
    if (pc.mode.z == SPOT_OPENGL && std::abs(dot(L, spotDir) - cosDelta) < kThresholdEps) {
      return true;
    }
  }
  return false;
}

void addFragmentCases(std::vector<Case>& cases, Random& random, const TestLighting& lighting) {
  float maxExponent = 128.0f;
  float slope = 0.0f;  // the narrowest Direct3D edge of the test spots
  for (int i = 0; i < 4; ++i) {
    float cosDelta = std::max(std::cos(glm::radians(lighting.spots[i].openingAngle)), 0.0f);
    float width = cosDelta - safePow(cosDelta, 1.01f + 0.5f * lighting.spots[i].exponent);
    if (width >= kMinSmoothWidth) slope = std::max(slope, 1.0f / width);
  }
  std::vector<float> shininesses = shininessLadder();
  for (int i = 0; i < 6000; ++i) {
    vec3 position(random.uniform(-6, 6), random.uniform(-6, 6), random.uniform(-15, -0.5f));
    if (i % 500 == 0) position = vec3(0.0f);  // at the eye: observer fallback
    vec3 normal = random.direction();
    int variant = i % 10;
    if (variant == 1) normal *= 0.01f;  // unnormalized: the shader normalizes after interpolation
    if (variant == 2) normal *= 100.0f;
    if (variant == 3 && i % 30 == 3) normal = vec3(0.0f);  // no normal: view-space up
    vec4 tex = i % 3 == 0 ? vec4(1.0f)
                          : vec4(random.uniform(0, 1), random.uniform(0, 1), random.uniform(0, 1),
                                 random.uniform(0, 1));
    float shininess = shininesses[static_cast<size_t>(i) % shininesses.size()];
    int nSpots = i % 4 == 0 ? 0 : 4;
    ivec4 config(0, (i / 2) % 2, (i / 4) % 2, (i / 8) % 2 == 0 ? 0 : kDefaultCelLevels);
    Case c;
    c.pc = makeCase(PARITY_FRAGMENT, position, normal, vec3(0),
                    vec4(shininess, float(nSpots), 0, 0), config);
    c.pc.c = tex;
    c.sensitivity = shininess + (nSpots > 0 ? maxExponent : 0.0f);
    c.slope = nSpots > 0 && config.z == SPOT_DIRECT3D ? slope : 0.0f;
    c.nearThreshold = fragmentNearThreshold(c.pc, lighting);
    cases.push_back(c);
  }
  // The same kind of fragments under every accepted reading (docs/READINGS.md), the faces
  // front and back: the readings' index arithmetic walks all their combinations.
  const std::size_t first = cases.size() - 6000;
  for (int i = 0; i < 3456; ++i) {
    Case c = cases[first + static_cast<std::size_t>(i)];
    c.pc.reading = ivec4(i % 3, (i / 3) % 3, (i / 9) % 4, (i / 36) % 4);
    c.pc.facing = ivec4((i / 144) % 3, (i / 432) % 2, (i / 864) % 2, 0);
    c.pc.mode.w = (i / 1728) % 2 == 0 ? kDefaultCelLevels : c.pc.mode.w;
    c.nearThreshold = fragmentNearThreshold(c.pc, lighting);
    cases.push_back(c);
  }
}

// ---- GL -------------------------------------------------------------------------------------

// Fails the test with the name of the step for every pending GL error.
void expectNoGlError(const char* step) {
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
    ADD_FAILURE() << step << ": " << raster_gl::glErrorName(error);
  }
}

void expectNoDebugErrors(EglContext& context) {
  for (const raster_gl::GlDebugMessage& message : context.takeDebugMessages()) {
    EXPECT_NE(message.type, static_cast<GLenum>(GL_DEBUG_TYPE_ERROR)) << message.text;
    if (message.type != GL_DEBUG_TYPE_ERROR) std::printf("GL debug: %s\n", message.text.c_str());
  }
}

std::optional<EglContext> makeContextOrSkipReason(std::string& reason) {
  try {
    raster_gl::EglContextOptions options;
    options.debugOutput = true;  // every GL error is a failure, whatever the build type
    return EglContext(options);
  } catch (const EnvironmentError& error) {
    reason = error.what();
    return std::nullopt;
  }
}

// Compiles `source` as a shader of `stage` and links it alone (capturing `captured` by transform
// feedback, if given); an empty string on success, else the mapped log.
std::string buildProgram(GLenum stage, const GlslSource& source, GLuint& program,
                         const char* captured = nullptr) {
  GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  std::string log(4096, '\0');
  GLsizei length = 0;
  if (ok != GL_TRUE) {
    glGetShaderInfoLog(shader, GLsizei(log.size()), &length, log.data());
    glDeleteShader(shader);
    return "compile: " + source.mapDriverLog(log.substr(0, size_t(length)));
  }
  program = glCreateProgram();
  glAttachShader(program, shader);
  if (captured != nullptr) {
    glTransformFeedbackVaryings(program, 1, &captured, GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(program);
  glDeleteShader(shader);
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    glGetProgramInfoLog(program, GLsizei(log.size()), &length, log.data());
    return "link: " + source.mapDriverLog(log.substr(0, size_t(length)));
  }
  return "";
}

// Binds the program's blocks to the C++ build's binding indices (GLSL 3.30 names none).
void bindBlocks(GLuint program) {
  glUniformBlockBinding(program, glGetUniformBlockIndex(program, "MaterialBlock"),
                        kMaterialBlockBinding);
  glUniformBlockBinding(program, glGetUniformBlockIndex(program, "LightingBlock"),
                        kLightingBlockBinding);
}

GLuint makeBuffer(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, size, data, usage);
  glBindBuffer(target, 0);
  return buffer;
}

// The cases as points, ParityCase's members as attributes 0..6, without rasterization; each
// vertex's `result` is captured into a buffer and read back. Fails the test unless every case
// was captured.
std::vector<vec4> runOnGl(const std::vector<ParityCase>& cases, const TestLighting& lighting,
                          GLuint program) {
  MaterialBlock materialBlock{lighting.material};
  LightingBlock lightingBlock{};
  lightingBlock.dirLight = lighting.sun;
  std::copy(std::begin(lighting.spots), std::end(lighting.spots), lightingBlock.spotLights);

  const GLuint material =
      makeBuffer(GL_UNIFORM_BUFFER, sizeof materialBlock, &materialBlock, GL_STATIC_DRAW);
  const GLuint lights =
      makeBuffer(GL_UNIFORM_BUFFER, sizeof lightingBlock, &lightingBlock, GL_STATIC_DRAW);
  const GLuint input = makeBuffer(GL_ARRAY_BUFFER, GLsizeiptr(cases.size() * sizeof(ParityCase)),
                                  cases.data(), GL_STATIC_DRAW);
  const GLuint output =
      makeBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(cases.size() * sizeof(vec4)), nullptr,
                 GL_STREAM_READ);
  glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialBlockBinding, material);
  glBindBufferBase(GL_UNIFORM_BUFFER, kLightingBlockBinding, lights);
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, input);
  const GLsizei stride = sizeof(ParityCase);
  const std::size_t members[] = {offsetof(ParityCase, a), offsetof(ParityCase, b),
                                 offsetof(ParityCase, c), offsetof(ParityCase, d)};
  for (GLuint i = 0; i < 4; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(members[i]));
  }
  const std::size_t integerMembers[] = {offsetof(ParityCase, mode), offsetof(ParityCase, reading),
                                        offsetof(ParityCase, facing)};
  for (GLuint i = 0; i < 3; ++i) {
    glEnableVertexAttribArray(4 + i);
    glVertexAttribIPointer(4 + i, 4, GL_INT, stride,
                           reinterpret_cast<const void*>(integerMembers[i]));
  }
  expectNoGlError("buffers");

  // Nothing is rasterized, but a draw needs a complete framebuffer, and a surfaceless context
  // has none of its own.
  const raster_gl::Framebuffer target(1, 1, false, "parity (unused)");
  glBindFramebuffer(GL_FRAMEBUFFER, target.drawId());
  glUseProgram(program);
  bindBlocks(program);
  glUniform3fv(glGetUniformLocation(program, "globalAmbient"), 1, &lighting.globalAmbient.x);
  GLuint written = 0;
  glGenQueries(1, &written);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, output);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, written);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, GLsizei(cases.size()));
  glEndTransformFeedback();
  glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  glDisable(GL_RASTERIZER_DISCARD);
  expectNoGlError("draw");

  GLuint capturedCount = 0;
  glGetQueryObjectuiv(written, GL_QUERY_RESULT, &capturedCount);
  EXPECT_EQ(capturedCount, cases.size()) << "transform feedback captured too few cases";
  std::vector<vec4> results(cases.size());
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, output);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(results.size() * sizeof(vec4)),
                     results.data());
  expectNoGlError("read back");
  glDeleteQueries(1, &written);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
  const GLuint buffers[] = {material, lights, input, output};
  glDeleteBuffers(4, buffers);
  return results;
}

// ---- Comparison -----------------------------------------------------------------------------

const char* kindName(int kind) {
  static const char* names[] = {"specular", "spot",      "attenuation", "cel",
                                "pow",      "normalize", "fragment"};
  return kind >= 0 && kind < 7 ? names[kind] : "?";
}

std::string describe(const ParityCase& pc) {
  char text[512];
  std::snprintf(text, sizeof text,
                "%s a=(%.9g %.9g %.9g) b=(%.9g %.9g %.9g) c=(%.9g %.9g %.9g %.9g) "
                "d=(%.9g %.9g) mode=(%d %d %d) reading=(%d %d %d %d) facing=(%d %d %d)",
                kindName(pc.mode.x), pc.a.x, pc.a.y, pc.a.z, pc.b.x, pc.b.y, pc.b.z, pc.c.x, pc.c.y,
                pc.c.z, pc.c.w, pc.d.x, pc.d.y, pc.mode.y, pc.mode.z, pc.mode.w, pc.reading.x,
                pc.reading.y, pc.reading.z, pc.reading.w, pc.facing.x, pc.facing.y, pc.facing.z);
  return text;
}

std::string vec4Text(vec4 v) {
  char text[128];
  std::snprintf(text, sizeof text, "(%.9g %.9g %.9g %.9g)", v.x, v.y, v.z, v.w);
  return text;
}

float tolerance(const Case& c, float reference, int component) {
  float relative = kRel + c.sensitivity * kCos;
  float tol = kAbs + std::abs(reference) * relative;
  if (c.pc.mode.x == PARITY_SPECULAR && component == 2) tol = kAbs + std::abs(reference) * kRel;
  if (c.pc.mode.x == PARITY_SPOT && component == 1) tol = kAbs + 1.5f * (kCos + kRel) * c.slope;
  if (c.pc.mode.x == PARITY_FRAGMENT) tol += std::abs(reference) * 1.5f * (kCos + kRel) * c.slope;
  if (c.pc.mode.x == PARITY_POW && c.pc.d.x > 0.0f) {
    // ... and a relative error of ~1e-7 elsewhere, times |e * log2(x)|.
    tol += std::abs(reference) * 2e-7f * std::abs(c.pc.d.y * std::log2(c.pc.d.x));
  }
  return tol;
}

float worstRatioOf(const Case& c, vec4 gpu, vec4 cpu) {
  float worst = 0.0f;
  for (int k = 0; k < 4; ++k) {
    worst = std::max(worst, std::abs(gpu[k] - cpu[k]) / tolerance(c, cpu[k], k));
  }
  return worst;
}

// The case with every denormalized input replaced by a zero of its sign.
ParityCase flushedDenormals(ParityCase pc) {
  for (vec4* v : {&pc.a, &pc.b, &pc.c, &pc.d}) {
    for (int k = 0; k < 4; ++k) {
      if (std::fpclassify((*v)[k]) == FP_SUBNORMAL) (*v)[k] = std::copysign(0.0f, (*v)[k]);
    }
  }
  return pc;
}

// The C++ build's result for a case. GLSL lets an implementation flush denormalized inputs to
// zero (llvmpipe's and softpipe's vertex stages do; llvmpipe's compute stage does not): a case
// with a denormalized input is judged against the C++ result of its inputs as given or flushed,
// whichever is nearer the GPU's. `flushed` says which.
vec4 cppResult(const Case& c, vec4 gpu, const TestLighting& lighting, bool& flushed) {
  const vec4 asGiven = evaluateParityCase(c.pc, lighting.material, lighting.sun, lighting.spots,
                                          lighting.globalAmbient);
  flushed = false;
  const ParityCase zeroed = flushedDenormals(c.pc);
  if (std::memcmp(&zeroed, &c.pc, sizeof zeroed) == 0) return asGiven;
  const vec4 ofFlushed = evaluateParityCase(zeroed, lighting.material, lighting.sun, lighting.spots,
                                            lighting.globalAmbient);
  flushed = worstRatioOf(c, gpu, ofFlushed) < worstRatioOf(c, gpu, asGiven);
  return flushed ? ofFlushed : asGiven;
}

struct KindStats {
  int count = 0;
  int nearThreshold = 0;
  int thresholdDisagreements = 0;
  float worstError = 0.0f;
  float worstRatio = 0.0f;  // error / tolerance
  size_t worstCase = 0;
};

TEST(ShadingParity, GlslMatchesCppOverTheGrid) {
  std::string reason;
  std::optional<EglContext> context = makeContextOrSkipReason(reason);
  if (!context) GTEST_SKIP() << "no OpenGL 3.3 context: " << reason;
  std::printf("GL: %s (EGL %s)\n", context->description().c_str(), context->platform().c_str());

  std::vector<fs::path> includeDirs = {shadingGlslDir()};
  GlslSource source =
      loadGlslFile(fs::path(TRUELIGHT_PARITY_KERNEL_DIR) / "parity_kernel.vert", includeDirs);
  GLuint program = 0;
  std::string buildError = buildProgram(GL_VERTEX_SHADER, source, program, "result");
  ASSERT_EQ(buildError, "");
  expectNoGlError("build");

  TestLighting lighting = makeLighting();
  Random random;
  std::vector<Case> cases;
  addSpecularCases(cases, random);
  addSpotCases(cases, random);
  addScalarCases(cases);
  addNormalizeCases(cases, random);
  addFragmentCases(cases, random, lighting);
  std::vector<ParityCase> packed;
  for (const Case& c : cases) packed.push_back(c.pc);

  std::vector<vec4> gpu = runOnGl(packed, lighting, program);
  glDeleteProgram(program);
  expectNoDebugErrors(*context);
  ASSERT_EQ(gpu.size(), cases.size());

  std::map<int, KindStats> stats;
  float worstRatio = 0.0f;
  size_t worstIndex = 0;
  float worstError = 0.0f;
  int flushedCases = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    bool flushed = false;
    const vec4 cpu = cppResult(c, gpu[i], lighting, flushed);
    flushedCases += flushed ? 1 : 0;
    KindStats& kind = stats[c.pc.mode.x];
    ++kind.count;
    if (c.nearThreshold) ++kind.nearThreshold;
    bool disagrees = false;
    float caseRatio = 0.0f;
    float caseError = 0.0f;
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(std::isfinite(gpu[i][k])) << describe(c.pc) << " gpu " << vec4Text(gpu[i]);
      float error = std::abs(gpu[i][k] - cpu[k]);
      float ratio = error / tolerance(c, cpu[k], k);
      // Reported error: absolute for values up to 1 (colours, factors), relative above.
      caseError = std::max(caseError, error / std::max(1.0f, std::abs(cpu[k])));
      caseRatio = std::max(caseRatio, ratio);
      disagrees = disagrees || ratio > 1.0f;
    }
    if (disagrees && c.nearThreshold) {
      ++kind.thresholdDisagreements;
      continue;
    }
    if (caseRatio > kind.worstRatio) {
      kind.worstRatio = caseRatio;
      kind.worstCase = i;
    }
    kind.worstError = std::max(kind.worstError, caseError);
    if (caseRatio > worstRatio) {
      worstRatio = caseRatio;
      worstIndex = i;
    }
    worstError = std::max(worstError, caseError);
  }

  std::printf("%zu cases; tolerance kAbs %g + |v| * (kRel %g + sensitivity * kCos %g)\n",
              cases.size(), double(kAbs), double(kRel), double(kCos));
  for (const auto& [kind, s] : stats) {
    std::printf(
        "  %-11s %6d cases, worst error %.3g, worst error/tolerance %.3f; %d near a "
        "threshold, %d of them on different sides\n",
        kindName(kind), s.count, double(s.worstError), double(s.worstRatio), s.nearThreshold,
        s.thresholdDisagreements);
  }
  std::printf("%d case(s) with a denormalized input matched as flushed to zero\n", flushedCases);
  const Case& worst = cases[worstIndex];
  bool worstFlushed = false;
  const vec4 worstCpu = cppResult(worst, gpu[worstIndex], lighting, worstFlushed);
  std::printf(
      "worst error (|glsl-cpp|, relative above 1) %.3g; worst case (error/tolerance %.3f): %s\n  "
      "glsl %s\n  cpp  %s\n",
      double(worstError), double(worstRatio), describe(worst.pc).c_str(),
      vec4Text(gpu[worstIndex]).c_str(), vec4Text(worstCpu).c_str());
  EXPECT_LE(worstRatio, 1.0f) << "worst case: " << describe(worst.pc) << "\n  glsl "
                              << vec4Text(gpu[worstIndex]) << "\n  cpp  " << vec4Text(worstCpu);
}

// The loader's #line markers, checked against a real driver: an error in an included file is
// reported at that file's line.
TEST(ShadingParity, DriverErrorsPointIntoIncludedFiles) {
  std::string reason;
  std::optional<EglContext> context = makeContextOrSkipReason(reason);
  if (!context) GTEST_SKIP() << "no OpenGL 3.3 context: " << reason;

  fs::path dir = fs::temp_directory_path() / "truelight_parity_lines";
  fs::create_directories(dir);
  std::ofstream(dir / "broken.glsl") << "// 1\n// 2\n// 3\n// 4\nfloat broken() { return x; }\n";
  std::vector<fs::path> includeDirs = {shadingGlslDir(), dir};
  GlslSource source = preprocessGlsl(
      "#version 330 core\n#include \"truelight/shading/lighting.glsl\"\n#include \"broken.glsl\"\n"
      "void main() {}\n",
      dir / "main.vert", includeDirs);
  GLuint program = 0;
  std::string log = buildProgram(GL_VERTEX_SHADER, source, program);
  fs::remove_all(dir);
  std::printf("driver log, mapped: %s", log.c_str());
  EXPECT_NE(log.find((dir / "broken.glsl").string() + ":5"), std::string::npos) << log;
  glGetError();  // a failed compile is not a GL error, but clear the state anyway
  context->takeDebugMessages();
}

}  // namespace
}  // namespace truelight::shading
