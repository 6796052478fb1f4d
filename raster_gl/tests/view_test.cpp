// `truelight view --screenshot` under a virtual X server (xvfb-run -a): the window path renders
// the same frame as the headless one. Skips where xvfb-run is missing or no GL 3.3 window can be
// made (exit code 3).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace {

TEST(ViewTest, ScreenshotShowsSkyAboveAndGroundBelow) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) GTEST_SKIP() << "no xvfb-run";
  const std::filesystem::path shot = std::filesystem::absolute("view_test_screenshot.png");
  std::filesystem::remove(shot);
  // A sanitizer build's leak check would report the X and GLX libraries' own allocations.
  const std::string command =
      "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 "
      "xvfb-run -a -s '-screen 0 640x480x24' " TRUELIGHT_BINARY " view " TRUELIGHT_SOURCE_DIR
      "/scenes/street/street.json --size 320x180 --frames 3 --screenshot " +
      shot.string() + " > view_test.log 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  if (WEXITSTATUS(status) == 3) GTEST_SKIP() << "no OpenGL 3.3 window here (see view_test.log)";
  ASSERT_EQ(WEXITSTATUS(status), 0) << command << " (see view_test.log)";
  const truelight::images::LayeredImage image = truelight::images::readImage(shot);
  ASSERT_EQ(image.width(), 320);
  ASSERT_EQ(image.height(), 180);
  // A PNG's plain R, G, B channels are read into the layer "image".
  const auto& r = image.channel("image.R");
  const auto& g = image.channel("image.G");
  const auto& b = image.channel("image.B");
  // Top right (clear of the panel at the top left): the day sky, blue.
  const std::size_t sky = 2 * 320 + 300;
  EXPECT_GT(b[sky], r[sky]) << "top right is not sky blue";
  EXPECT_GT(b[sky], 0.3f);
  // Bottom right: the grass, green.
  const std::size_t ground = 175 * 320 + 300;
  EXPECT_GT(g[ground], r[ground]) << "bottom right is not grass green";
  EXPECT_GT(g[ground], b[ground]);
}

}  // namespace
