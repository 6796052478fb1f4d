// truelight: checks a rasterizer's lighting against an Embree reference, pixel by pixel.
// This file only parses the command line and maps failures to exit codes; the work is done by
// the libraries.
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "check_command.hpp"
#include "compare_command.hpp"
#include "exit_codes.hpp"
#include "gate_command.hpp"
#include "grade_command.hpp"
#include "huge_pages.hpp"
#include "provenance.hpp"
#include "render_command.hpp"
#include "render_request.hpp"
#include "scene_commands.hpp"
#include "sweep_command.hpp"
#include "truelight/data_dir/data_dir.hpp"
#include "truelight/files/atomic_file.hpp"
#include "truelight/files/bounded_read.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/files/signal_handling.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "view_command.hpp"

namespace {

// CLI11 says "A subcommand is required" for `truelight frobnicate`, and prints the top-level help
// with exit 0 for `truelight frobnicate --help`: the first word that is not an option must name
// a subcommand, at every level that has subcommands.
void refuseUnknownSubcommand(const CLI::App& app, int argc, char** argv) {
  const CLI::App* level = &app;
  for (int i = 1; i < argc && !level->get_subcommands({}).empty(); ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return;
    const CLI::App* next = nullptr;
    std::string names;
    for (const CLI::App* sub : level->get_subcommands({})) {
      if (sub->check_name(word)) next = sub;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (next == nullptr) {
      const std::string where =
          level == &app ? std::string("truelight") : "truelight " + level->get_name();
      throw truelight::apps::BadInput(where + ": unknown subcommand '" +
                                      truelight::files::forTerminal(word) +
                                      "' (subcommands: " + names + "; --help lists them)");
    }
    level = next;
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Before anything else: the process may be replaced by itself with a huge-page heap.
  truelight::apps::reexecWithHugePageHeap(argc, argv);
  // Then, before any thread exists: SIGINT, SIGTERM and SIGHUP remove the command's temporary
  // files and end it with 130, 143 or 129 (truelight/files/signal_handling.hpp).
  truelight::files::handleTerminationSignals();
  using namespace truelight::apps;
  recordCommandLine(argc, argv);
  CLI::App app{
      "truelight: tells a rasterizer's author, pixel by pixel, whether its lighting is "
      "right, by rendering the same scene with OpenGL and with an Embree ray caster."};
  app.set_version_flag("--version", TRUELIGHT_VERSION);
  app.require_subcommand(1);
  app.footer(
      exitCodesFooter({kExitSuccess, kExitComparisonFailed, kExitBadInput, kExitEnvironment,
                       kExitInterrupted}) +
      "  129, 130, 143  ended by SIGHUP, SIGINT, SIGTERM (its temporary files removed)\n"
      "\nFiles:\n"
      "  truelight reads its shaders, scenes, gate suite and sweep configurations from\n"
      "  ../share/truelight beside its executable, or from the folder named by\n"
      "  TRUELIGHT_DATA_DIR.\n"
      "Limits (docs/SECURITY.md): TRUELIGHT_MEMORY_LIMIT (default: half the machine's\n"
      "memory), TRUELIGHT_MAX_JSON_BYTES (suites, thresholds, sweep configurations; default\n"
      "4M).\n");

  std::function<int()> run;
  addSceneCommands(app, run);
  addRenderCommand(app, run);
  addCompareCommand(app, run);
  addCheckCommand(app, run);
  addGateCommand(app, run);
  addGradeCommand(app, run);
  addViewCommand(app, run);
  addSweepCommand(app, run);

  try {
    refuseUnknownSubcommand(app, argc, argv);
  } catch (const BadInput& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitSuccess : kExitBadInput;
  }
  try {
    return run ? run() : kExitBadInput;
  } catch (const truelight::EnvironmentError& e) {
    std::cerr << "truelight: cannot render here: " << e.what() << "\n";
    return kExitEnvironment;
  } catch (const truelight::rt::EmbreeError& e) {
    std::cerr << "truelight: cannot render here: " << e.what() << "\n";
    return kExitEnvironment;
  } catch (const truelight::data_dir::DataDirError& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitEnvironment;
  } catch (const truelight::scenes::SceneError& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const truelight::apps::BadInput& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const truelight::images::ImageIoError& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const truelight::files::InputFileError& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const truelight::files::FileWriteError& e) {
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    // Anything else is still reported, never left to std::terminate; it is treated as input
    // (an output folder that cannot be written, an unreadable file) since that is what reaches
    // here in practice.
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  }
}
