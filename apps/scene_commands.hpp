// The subcommands of `truelight`: each registers its options on the CLI11 app and, once
// parsed, runs and returns an exit code (exit_codes.hpp).
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace truelight::apps {

// Registers `scene info` (and the `scene` group) on `app`; `run` is set to the action of the
// subcommand that the command line selects.
void addSceneCommands(CLI::App& app, std::function<int()>& run);

}  // namespace truelight::apps
