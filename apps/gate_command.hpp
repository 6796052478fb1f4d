// `truelight gate [--suite FILE] [--shaders DIR] [--shard K/N] [--size WxH] [--out DIR]`: checks
// every scene, variant and camera of a suite (default: the project's tests/suite/suite.json),
// prints one line per view and the diagnosis of each failure, and writes the report. Exit 0 all
// pass, 1 lighting wrong, 2 bad input, 3 the environment cannot render.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addGateCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
