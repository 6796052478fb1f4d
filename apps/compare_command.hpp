// `truelight compare RASTER.exr REFERENCE.exr --out DIR [--thresholds FILE]`: compares two
// existing renders (as `truelight render` writes them) and writes the error EXR, the previews and
// the report (report.json, junit.xml, index.html) into DIR. Exit 0 pass, 1 fail, 2 bad input.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addCompareCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
