// `truelight grade SUBMISSION... --out DIR [--require E10,E11] [--shard K/N]` and
// `truelight grade --merge DIR... --out DIR`: the teaching assistant's command. Each submission
// (a shader folder or a zip as students hand it in) is run through every probe of the probe set
// (scenes/probes/probes.json) with apps::checkView, its references taken from the grading cache;
// the grading library turns the probes' outcomes into verdicts and writes DIR/NAME/ per
// submission and the class summary (docs/GRADING.md). Exit 0 every submission graded, 1 a
// criterion named by --require fails, 2 a submission could not be graded or bad input, 3 the
// environment cannot render.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

void addGradeCommand(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
