// The OpenGL rasterizer as `truelight render --renderer gl` runs it.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "render_request.hpp"

namespace truelight::apps {

struct GlRenderSettings {
  std::string shaders;                 // --shaders DIR ("" : raster_gl/shaders)
  std::string spotAngleUnits = "deg";  // --spot-angle-units deg|rad
  bool stats = false;                  // --stats: print the frame's state changes
  bool msaa = false;                   // --msaa: 4x MSAA (off for comparisons)
  bool noCel = false;                  // --no-cel: no cel bands
  bool noOutlines = false;             // --no-outlines
  std::string fault;                   // --fault NAME (tests only: a deliberate mistake)
  double renderTimeout = -1.0;         // --render-timeout S (-1: TRUELIGHT_RENDER_TIMEOUT or 300)
};

void addGlRenderOptions(CLI::App& render, GlRenderSettings& settings);

// Renders request with a headless EGL context, in a child process with a time limit
// (raster_gl/render_time_limit.hpp). Throws BadInput for shaders that are missing, do not compile
// or link, or cannot hold the scene's data, and for a size or texture beyond the GL
// implementation's limits; EnvironmentError without EGL/GL 3.3 core; raster_gl::RenderFailed when
// the shaders do not finish in time or crash the driver (the view fails, a gate goes on).
images::LayeredImage renderWithGl(const RenderRequest& request, const GlRenderSettings& settings);

}  // namespace truelight::apps
