// A time limit for a GL render: the render runs in a child process (fork), and the parent kills
// it when the limit passes. A shader that never finishes (an infinite loop) keeps a driver inside
// one draw call, where no thread of the process can stop it; only the process can be stopped, so
// the render gets a process of its own. The child makes its own EGL context (the parent never
// makes one), renders, and sends the image back through a pipe.
//
// Exceptions thrown by the render reach the caller as the same types for raster_gl's own
// (ShaderError, BlockLayoutError, GlLimitError, GlError), EnvironmentError and
// std::invalid_argument, with their messages; any other as std::runtime_error.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::raster_gl {

// The render did not finish: the time limit passed ("the shaders did not finish in 20 s"), or
// the render process died (a driver crash). The render produced nothing; a gate goes on with the
// next view.
class RenderFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The default limit, in seconds, and the environment variable that overrides it.
inline constexpr double kDefaultRenderTimeLimitSeconds = 300.0;
inline constexpr const char* kRenderTimeLimitVariable = "TRUELIGHT_RENDER_TIMEOUT";

// TRUELIGHT_RENDER_TIMEOUT as seconds (0 and above), or the default where it is unset; throws
// std::invalid_argument naming the variable for anything else.
double renderTimeLimitFromEnvironment();

// "20 s", "0.5 s": a limit as the messages write it.
std::string secondsText(double seconds);

// Runs `render` in a child process and returns its image, or throws RenderFailed when it has not
// finished after `seconds` (the child is killed and reaped first) or died. With seconds == 0 the
// render runs in this process, without a limit.
images::LayeredImage renderWithTimeLimit(const std::function<images::LayeredImage()>& render,
                                         double seconds);

}  // namespace truelight::raster_gl
