// `truelight render SCENE --renderer gl|rt [--variant V] [--camera C] [--size WxH] --out DIR`:
// renders one view and writes DIR/NAME.exr (every layer, lossless float) and DIR/NAME.png (a
// preview of the colour), NAME being SCENE-VARIANT-CAMERA-RENDERER.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addRenderCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
