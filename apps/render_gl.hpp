// The OpenGL rasterizer as `truelight render --renderer gl` runs it.
#pragma once

#include <CLI/CLI.hpp>

#include "render_request.hpp"

namespace truelight::apps {

struct GlRenderSettings {};

void addGlRenderOptions(CLI::App& render, GlRenderSettings& settings);
reports::LayeredImage renderWithGl(const RenderRequest& request, const GlRenderSettings& settings);

}  // namespace truelight::apps
