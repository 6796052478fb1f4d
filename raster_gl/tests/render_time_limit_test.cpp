// renderWithTimeLimit with real child processes (no GL: the renders are plain functions): the
// image comes back bit for bit, errors come back with their types and messages, a render that
// never returns is stopped at the limit and leaves no process behind, a crash is reported.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <thread>

#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/raster_gl/gl_limits.hpp"
#include "truelight/raster_gl/render_time_limit.hpp"
#include "truelight/raster_gl/shader_program.hpp"

namespace truelight::raster_gl {
namespace {

using Clock = std::chrono::steady_clock;

images::LayeredImage sampleImage() {
  images::LayeredImage image(5, 3);
  image.addLayer("color", {"R", "G", "B", "A"});
  image.addLayer("object", {"id"});
  float v = 0.25f;
  for (const std::string& name : image.channelNames()) {
    for (float& x : image.channel(name)) x = (v = v * 1.7f + 0.1f);
  }
  image.channel("color.R")[0] = std::numeric_limits<float>::quiet_NaN();
  image.channel("color.G")[1] = -std::numeric_limits<float>::infinity();
  image.channel("object.id")[2] = -1.0f;
  return image;
}

// No child of this process is left, alive or unreaped.
void expectNoChildren() {
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1) << "a render process was left behind";
  EXPECT_EQ(errno, ECHILD);
}

TEST(RenderTimeLimitTest, ImageComesBackBitForBit) {
  const images::LayeredImage sent = sampleImage();
  const images::LayeredImage got = renderWithTimeLimit([&] { return sampleImage(); }, 30.0);
  ASSERT_EQ(got.width(), sent.width());
  ASSERT_EQ(got.height(), sent.height());
  ASSERT_EQ(got.channelNames(), sent.channelNames());
  for (const std::string& name : sent.channelNames()) {
    const images::Plane& a = sent.channel(name);
    const images::Plane& b = got.channel(name);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << name;
  }
  expectNoChildren();
}

TEST(RenderTimeLimitTest, NoLimitRendersInThisProcess) {
  const pid_t self = getpid();
  pid_t renderedIn = 0;
  renderWithTimeLimit(
      [&] {
        renderedIn = getpid();
        return sampleImage();
      },
      0.0);
  EXPECT_EQ(renderedIn, self);
}

TEST(RenderTimeLimitTest, ErrorsComeBackWithTheirTypes) {
  const auto thrown = [](auto error) { return [error]() -> images::LayeredImage { throw error; }; };
  EXPECT_THROW(renderWithTimeLimit(thrown(ShaderError("phong.fs.glsl:4: oops")), 30.0),
               ShaderError);
  EXPECT_THROW(renderWithTimeLimit(thrown(BlockLayoutError("block")), 30.0), BlockLayoutError);
  EXPECT_THROW(renderWithTimeLimit(thrown(GlLimitError("size")), 30.0), GlLimitError);
  EXPECT_THROW(renderWithTimeLimit(thrown(EnvironmentError("no EGL")), 30.0), EnvironmentError);
  EXPECT_THROW(renderWithTimeLimit(thrown(std::invalid_argument("fault")), 30.0),
               std::invalid_argument);
  try {
    renderWithTimeLimit(thrown(ShaderError("phong.fs.glsl:4: syntax error")), 30.0);
    FAIL() << "no exception";
  } catch (const ShaderError& e) {
    EXPECT_STREQ(e.what(), "phong.fs.glsl:4: syntax error");
  }
  try {
    renderWithTimeLimit(thrown(SpotSlotsError(8, 9)), 30.0);
    FAIL() << "no exception";
  } catch (const SpotSlotsError& e) {
    EXPECT_EQ(e.slots(), 8);
    EXPECT_EQ(e.needed(), 9);
    EXPECT_STREQ(e.what(), SpotSlotsError(8, 9).what());
  }
  expectNoChildren();
}

TEST(RenderTimeLimitTest, RenderThatNeverReturnsIsStoppedAtTheLimit) {
  const auto start = Clock::now();
  try {
    renderWithTimeLimit(
        []() -> images::LayeredImage {
          for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
        },
        0.5);
    FAIL() << "no exception";
  } catch (const RenderFailed& e) {
    EXPECT_NE(std::string(e.what()).find("the shaders did not finish in 0.5 s"), std::string::npos)
        << e.what();
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GE(seconds, 0.5);
  EXPECT_LT(seconds, 5.0);
  expectNoChildren();
}

TEST(RenderTimeLimitTest, CrashIsReportedWithTheSignal) {
  try {
    renderWithTimeLimit(
        []() -> images::LayeredImage {
          raise(SIGKILL);  // not SIGSEGV: a sanitizer build would catch that one itself
          return sampleImage();
        },
        30.0);
    FAIL() << "no exception";
  } catch (const RenderFailed& e) {
    EXPECT_NE(std::string(e.what()).find("died (signal 9"), std::string::npos) << e.what();
  }
  expectNoChildren();
}

TEST(RenderTimeLimitTest, EnvironmentVariableSetsTheLimit) {
  unsetenv(kRenderTimeLimitVariable);
  EXPECT_EQ(renderTimeLimitFromEnvironment(), kDefaultRenderTimeLimitSeconds);
  setenv(kRenderTimeLimitVariable, "2.5", 1);
  EXPECT_EQ(renderTimeLimitFromEnvironment(), 2.5);
  setenv(kRenderTimeLimitVariable, "0", 1);
  EXPECT_EQ(renderTimeLimitFromEnvironment(), 0.0);
  for (const char* bad : {"abc", "-1", "5s", "nan", "inf"}) {
    setenv(kRenderTimeLimitVariable, bad, 1);
    EXPECT_THROW(renderTimeLimitFromEnvironment(), std::invalid_argument) << bad;
  }
  unsetenv(kRenderTimeLimitVariable);
}

}  // namespace
}  // namespace truelight::raster_gl
