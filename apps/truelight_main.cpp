// truelight: checks a rasterizer's lighting against an Embree reference, pixel by pixel.
// This file only parses the command line and maps failures to exit codes; the work is done by
// the libraries.
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>

#include "check_command.hpp"
#include "compare_command.hpp"
#include "exit_codes.hpp"
#include "gate_command.hpp"
#include "grade_command.hpp"
#include "render_command.hpp"
#include "render_request.hpp"
#include "scene_commands.hpp"
#include "sweep_command.hpp"
#include "truelight/data_dir/data_dir.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/raster_gl/environment_error.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "view_command.hpp"

int main(int argc, char** argv) {
  using namespace truelight::apps;
  CLI::App app{
      "truelight: tells a rasterizer's author, pixel by pixel, whether its lighting is "
      "right, by rendering the same scene with OpenGL and with an Embree ray caster."};
  app.set_version_flag("--version", TRUELIGHT_VERSION);
  app.require_subcommand(1);
  app.footer(exitCodesFooter({kExitSuccess, kExitComparisonFailed, kExitBadInput, kExitEnvironment,
                              kExitInterrupted}) +
             "\nFiles:\n"
             "  truelight reads its shaders, scenes, gate suite and sweep configurations from\n"
             "  ../share/truelight beside its executable, or from the folder named by\n"
             "  TRUELIGHT_DATA_DIR.\n");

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
  } catch (const std::exception& e) {
    // Anything else is still reported, never left to std::terminate; it is treated as input
    // (an output folder that cannot be written, an unreadable file) since that is what reaches
    // here in practice.
    std::cerr << "truelight: " << e.what() << "\n";
    return kExitBadInput;
  }
}
