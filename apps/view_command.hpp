// `truelight view SCENE [--variant V] [--camera C] [--size WxH] [--shaders DIR]
// [--screenshot FILE]`: the rasterizer in a window (raster_gl/viewer.hpp).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addViewCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
