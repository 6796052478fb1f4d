// `truelight sweep CONFIG --out DIR`: speed against accuracy charts and stability sweeps
// (sweeps/runner.hpp does the work).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addSweepCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
