// The Embree reference as `truelight render --renderer rt` runs it.
#pragma once

#include <CLI/CLI.hpp>

#include "render_request.hpp"

namespace truelight::apps {

struct RtRenderSettings {};

void addRtRenderOptions(CLI::App& render, RtRenderSettings& settings);
reports::LayeredImage renderWithReference(const RenderRequest& request,
                                          const RtRenderSettings& settings);

}  // namespace truelight::apps
