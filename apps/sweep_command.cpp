#include "sweep_command.hpp"

#include <atomic>
#include <iostream>
#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "memory_budget.hpp"
#include "render_request.hpp"
#include "truelight/files/atomic_file.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/files/signal_handling.hpp"
#include "truelight/files/staged_folder.hpp"
#include "truelight/sweeps/config.hpp"
#include "truelight/sweeps/runner.hpp"
#include "truelight/sweeps/sweep_inputs.hpp"

namespace truelight::apps {

namespace {

struct SweepOptions {
  std::string config;
  std::string out;
  bool noCharts = false;
  bool quiet = false;
};

// Everything checked before anything is measured or written: bad input is exit 2 with nothing
// left behind.
sweeps::SweepConfig checkedConfig(const SweepOptions& options) {
  try {
    sweeps::SweepConfig config = sweeps::loadConfig(options.config);
    sweeps::checkSweepOutFolder(options.out);
    sweeps::checkSweepInputs(config);
    const auto sizes = sweeps::largestImages(config);
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      bool msaa = false;
      for (const sweeps::Method& m : config.charts[i].methods) msaa = msaa || m.msaa;
      checkMemoryBudget("sweep " + options.config + ": /charts/" + std::to_string(i) + " at " +
                            std::to_string(sizes[i].first) + "x" + std::to_string(sizes[i].second),
                        MemoryWork::kCheck, sizes[i].first, sizes[i].second, {msaa, false});
    }
    return config;
  } catch (const sweeps::ConfigError& e) {
    throw BadInput(e.what());
  }
}

// The sweep is measured and charted in a staging folder beside --out, which then replaces --out
// whole (files::StagedFolder): results.json and the charts never disagree, and a sweep that fails
// or is ended by a signal leaves --out as it was. The first Ctrl-C stops after the point being
// measured (the points so far are charted and put in place, exit 130); a second one, SIGTERM or
// SIGHUP end the process at once, removing the staging folder.
int runSweepCommand(const SweepOptions& options) {
  const sweeps::SweepConfig config = checkedConfig(options);
  files::StagedFolder staged(options.out);
  static std::atomic<bool> stop{false};
  stop.store(false);
  sweeps::RunOptions run;
  run.out = staged.path();
  run.progress = !options.quiet;
  run.stop = &stop;
  sweeps::RunSummary summary;
  files::setInterruptHook(&stop);
  try {
    summary = sweeps::runSweep(config, run);
  } catch (const sweeps::ConfigError& e) {
    files::setInterruptHook(nullptr);
    throw BadInput(e.what());
  }
  files::setInterruptHook(nullptr);
  std::cerr << "truelight: " << summary.points << " of " << summary.planned << " points measured"
            << (summary.failed ? ", " + std::to_string(summary.failed) + " failed" : "") << " in "
            << summary.seconds << " s" << (summary.interrupted ? " (interrupted)" : "") << "\n";
  const int charts = options.noCharts ? 0 : sweeps::writeCharts(staged.path());
  staged.commit();
  if (charts != 0) {
    std::cerr << "truelight: charts.py failed (exit " << charts << "); "
              << files::forTerminal(options.out) << "/results.json holds the points\n";
    return kExitBadInput;
  }
  std::cout << files::forTerminal(options.out) << "/results.json\n";
  return summary.interrupted ? kExitInterrupted : kExitSuccess;
}

}  // namespace

void addSweepCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Speed against accuracy and stability sweeps: every method of every chart of CONFIG at "
      "every value of its parameter, timed and compared with the reference; DIR/results.json, "
      "SVG and PNG charts, DIR/index.html (DIR is replaced whole when the sweep ends)");
  sweep->footer(exitCodesFooter({kExitSuccess, kExitBadInput, kExitEnvironment, kExitInterrupted}));
  sweep->add_option("CONFIG", options->config, "The sweep configuration (sweeps/configs/*.json)")
      ->required();
  sweep
      ->add_option("--out", options->out,
                   "The folder to write into: new, empty, or an earlier sweep's")
      ->required();
  sweep->add_flag("--no-charts", options->noCharts, "Only results.json (no charts.py)");
  sweep->add_flag("--quiet", options->quiet,
                  "No progress on stderr (a bar on a terminal, else a line each tenth or 10 s)");
  sweep->callback([options, &run] { run = [options] { return runSweepCommand(*options); }; });
}

}  // namespace truelight::apps
