#include "sweep_command.hpp"

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "render_request.hpp"
#include "truelight/sweeps/config.hpp"
#include "truelight/sweeps/runner.hpp"

namespace truelight::apps {

namespace {

std::atomic<bool> gStop{false};

// The first Ctrl-C stops after the point being measured (results.json then holds every point
// measured so far); a second one ends the program at once.
extern "C" void onInterrupt(int) {
  gStop.store(true);
  std::signal(SIGINT, SIG_DFL);
}

struct SweepOptions {
  std::string config;
  std::string out;
  bool noCharts = false;
  bool quiet = false;
};

int runSweepCommand(const SweepOptions& options) {
  sweeps::SweepConfig config;
  try {
    config = sweeps::loadConfig(options.config);
  } catch (const sweeps::ConfigError& e) {
    throw BadInput(e.what());
  }
  gStop.store(false);
  std::signal(SIGINT, onInterrupt);
  sweeps::RunOptions run;
  run.out = options.out;
  run.progress = !options.quiet;
  run.stop = &gStop;
  sweeps::RunSummary summary;
  try {
    summary = sweeps::runSweep(config, run);
  } catch (const sweeps::ConfigError& e) {
    std::signal(SIGINT, SIG_DFL);
    throw BadInput(e.what());
  }
  std::signal(SIGINT, SIG_DFL);
  std::cerr << "truelight: " << summary.points << " of " << summary.planned << " points measured"
            << (summary.failed ? ", " + std::to_string(summary.failed) + " failed" : "") << " in "
            << summary.seconds << " s" << (summary.interrupted ? " (interrupted)" : "") << "\n";
  if (!options.noCharts && sweeps::writeCharts(options.out) != 0) {
    std::cerr << "truelight: charts.py failed; " << options.out
              << "/results.json holds the points\n";
    return kExitBadInput;
  }
  std::cout << options.out << "/results.json\n";
  return summary.interrupted ? kExitInterrupted : kExitSuccess;
}

}  // namespace

void addSweepCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Speed against accuracy and stability sweeps: every method of every chart of CONFIG at "
      "every value of its parameter, timed and compared with the reference; DIR/results.json, "
      "SVG and PNG charts, DIR/index.html");
  sweep->footer(exitCodesFooter({kExitSuccess, kExitBadInput, kExitEnvironment, kExitInterrupted}));
  sweep->add_option("CONFIG", options->config, "The sweep configuration (sweeps/configs/*.json)")
      ->required();
  sweep->add_option("--out", options->out, "The folder to write into")->required();
  sweep->add_flag("--no-charts", options->noCharts, "Only results.json (no charts.py)");
  sweep->add_flag("--quiet", options->quiet, "No progress bar");
  sweep->callback([options, &run] { run = [options] { return runSweepCommand(*options); }; });
}

}  // namespace truelight::apps
