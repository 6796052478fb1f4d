// The Embree reference as `truelight render --renderer rt` runs it: the options of its own
// (--spp, --hypothesis, --threads) and the call into rt_reference (reference_renderer.hpp).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "render_request.hpp"

namespace truelight::apps {

struct RtRenderSettings {
  int samplesPerAxis = 1;           // --spp N: N x N stratified samples (colorSupersampled)
  std::string hypothesis = "none";  // --hypothesis NAME: one known mistake switched on
  int threads = 0;                  // --threads N: 0 lets TBB choose
};

void addRtRenderOptions(CLI::App& render, RtRenderSettings& settings);
// Throws BadInput for a setting, size or camera the reference refuses, and for a scene state it
// does not model (nothing is written then).
images::LayeredImage renderWithReference(const RenderRequest& request,
                                         const RtRenderSettings& settings);

}  // namespace truelight::apps
