#include "commands.hpp"

#include <iostream>
#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "truelight/scenes/scene_info.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::apps {

namespace {

struct SceneInfoOptions {
  std::string file;
  std::string variant = "default";
};

int runSceneInfo(const SceneInfoOptions& options) {
  const scenes::Scene scene = scenes::loadScene(options.file, options.variant);
  std::cout << scenes::describeScene(scene);
  return kExitSuccess;
}

}  // namespace

void addSceneCommands(CLI::App& app, std::function<int()>& run) {
  CLI::App* sceneGroup = app.add_subcommand("scene", "Inspect scene files");
  sceneGroup->require_subcommand(1);

  auto options = std::make_shared<SceneInfoOptions>();
  CLI::App* info = sceneGroup->add_subcommand(
      "info", "Print a scene's objects, triangle counts, world-space lights and cameras");
  info->add_option("FILE", options->file, "The scene file (JSON)")->required();
  info->add_option("--variant", options->variant, "The variant to apply (default, night, ...)")
      ->capture_default_str();
  info->callback([options, &run] { run = [options] { return runSceneInfo(*options); }; });
}

}  // namespace truelight::apps
