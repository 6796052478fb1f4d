// The checks of gl_limits.hpp on given limits (no GL), and GL codes printed by name and in hex.
#include <gtest/gtest.h>

#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/fragment_outputs.hpp"
#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"

namespace truelight::raster_gl {
namespace {

GlLimits limits() {
  GlLimits l;
  l.maxRenderbufferSize = 16384;
  l.maxViewportWidth = 8192;
  l.maxViewportHeight = 4096;
  l.maxTextureSize = 16384;
  l.maxCubeMapTextureSize = 4096;
  l.maxSamples = 1;
  l.maxDrawBuffers = 8;
  l.maxColorAttachments = 8;
  return l;
}

std::string limitMessage(int width, int height, int samples = 1) {
  try {
    checkRenderTargetSize(limits(), width, height, samples);
  } catch (const GlLimitError& e) {
    return e.what();
  } catch (const EnvironmentError& e) {
    return std::string("environment: ") + e.what();
  }
  return "";
}

TEST(GlLimitsTest, RenderTargetWithinEveryLimitPasses) {
  EXPECT_EQ(limitMessage(8192, 4096), "");
  EXPECT_EQ(limitMessage(1, 1), "");
}

TEST(GlLimitsTest, EachLimitIsNamedWithItsValue) {
  EXPECT_EQ(limitMessage(16385, 10),
            "image size 16385x10 exceeds this GL implementation's GL_MAX_RENDERBUFFER_SIZE 16384");
  EXPECT_EQ(limitMessage(8193, 10),
            "image size 8193x10 exceeds this GL implementation's GL_MAX_VIEWPORT_DIMS 8192x4096");
  EXPECT_EQ(limitMessage(100, 4097),
            "image size 100x4097 exceeds this GL implementation's GL_MAX_VIEWPORT_DIMS 8192x4096");
  EXPECT_EQ(limitMessage(0, 10), "image size 0x10: must be at least 1x1");
  EXPECT_EQ(limitMessage(64, 48, 4),
            "environment: 4x multisampling asked for; this GL implementation has "
            "GL_MAX_SAMPLES 1");
  GlLimits few = limits();
  few.maxDrawBuffers = 4;
  EXPECT_THROW(checkRenderTargetSize(few, 64, 48, 1), EnvironmentError);
  try {
    checkTextureSize("texture 'bricks'", 20000, 16, 16384, "GL_MAX_TEXTURE_SIZE");
    FAIL();
  } catch (const GlLimitError& e) {
    EXPECT_STREQ(e.what(),
                 "texture 'bricks': 20000x16 texels exceed this GL implementation's "
                 "GL_MAX_TEXTURE_SIZE 16384");
  }
  EXPECT_NO_THROW(checkTextureSize("t", 16384, 16384, 16384, "GL_MAX_TEXTURE_SIZE"));
}

TEST(GlLimitsTest, CodesByNameAndInHex) {
  // 0x8CD6 is 36054: the hex digits of the code, not of its decimal spelling.
  EXPECT_EQ(framebufferStatusText(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
            "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT (0x8CD6)");
  EXPECT_EQ(framebufferStatusText(GL_FRAMEBUFFER_UNSUPPORTED),
            "GL_FRAMEBUFFER_UNSUPPORTED (0x8CDD)");
  EXPECT_EQ(framebufferStatusText(0x1234), "unknown framebuffer status (0x1234)");
  EXPECT_EQ(glErrorText(GL_OUT_OF_MEMORY), "GL_OUT_OF_MEMORY (0x0505)");
  EXPECT_EQ(glErrorText(GL_INVALID_ENUM), "GL_INVALID_ENUM (0x0500)");
  EXPECT_EQ(hexCode(0x8B50), "0x8B50");
}

// ---- fragment_outputs.hpp

std::vector<std::string> names(const std::string& source) {
  std::vector<std::string> out;
  for (const FragmentOutput& o : declaredFragmentOutputs(source)) {
    out.push_back(o.name + (o.arraySize != 0 ? "[" + std::to_string(o.arraySize) + "]" : ""));
  }
  return out;
}

TEST(FragmentOutputsTest, GlobalOutputsAreFound) {
  EXPECT_EQ(names("#version 330 core\nout vec4 FragColor;\nvoid main() { FragColor = vec4(1); }"),
            std::vector<std::string>{"FragColor"});
  EXPECT_EQ(names("layout(location = 0) out vec4 a;\nlayout (location=3) out highp vec4 b, c[2];\n"
                  "out vec4[3] d;\nconst int N = 2;\nout vec4 e[N];\n"),
            (std::vector<std::string>{"a", "b", "c[2]", "d[3]", "e[-1]"}));
}

TEST(FragmentOutputsTest, OnlyGlobalOutputDeclarationsCount) {
  const std::string source = R"(#version 330 core
#define OUT_NAME out vec4 notAnOutput;
// out vec4 commented;
/* out vec4 blockCommented; */
struct S { vec4 member; };
uniform Block { vec4 inBlock; };
in Attribs { vec3 p; } attribs;
void helper(out vec3 parameter, inout float other);
float twice(out float x) { vec4 local; x = 2.0; return x; }
layout(location = 1) out vec4 real;
void main() { vec3 p; float x; helper(p, x); real = vec4(twice(x)); }
)";
  EXPECT_EQ(names(source), std::vector<std::string>{"real"});
}

}  // namespace
}  // namespace truelight::raster_gl
