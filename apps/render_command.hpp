// `truelight render SCENE --renderer gl|rt [--variant V] [--camera C] [--size WxH] --out DIR`:
// renders one view and writes DIR/NAME.exr (every layer, lossless float) and DIR/NAME.png (a
// preview of the colour), NAME being SCENE-VARIANT-CAMERA-RENDERER, each part a slug of its name
// (files::slug, docs/SECURITY.md): never a path. An option of the other renderer is exit 2, and
// so is a size over the memory budget (memory_budget.hpp), checked before anything is allocated.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addRenderCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
