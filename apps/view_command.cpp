#include "view_command.hpp"

#include <malloc.h>

#include <memory>
#include <string>

#include "exit_codes.hpp"
#include "render_request.hpp"
#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "truelight/raster_gl/viewer.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::apps {

namespace {

struct ViewOptions {
  std::string scene;
  std::string variant = "default";
  std::string camera;
  std::string size = "1280x720";
  std::string shaders;
  std::string spotAngleUnits = "deg";
  std::string screenshot;
  int frames = 5;
};

int runView(const ViewOptions& o) {
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);  // llvmpipe: keep per-frame memory
  raster_gl::ViewerOptions options;
  options.sceneFile = o.scene;
  options.variant = o.variant;
  std::tie(options.width, options.height) = parseImageSize(o.size);
  if (!o.shaders.empty()) options.renderer.shaderDir = o.shaders;
  options.renderer.spotAngleUnits = o.spotAngleUnits == "rad" ? raster_gl::SpotAngleUnits::Radians
                                                              : raster_gl::SpotAngleUnits::Degrees;
  options.screenshot = o.screenshot;
  options.screenshotFrames = o.frames;
  if (!o.camera.empty()) {
    const scenes::Scene scene = scenes::loadScene(o.scene, o.variant, {false, false});
    options.camera = scene.findCamera(o.camera);
    if (options.camera < 0) throw BadInput(o.scene + ": no camera '" + o.camera + "'");
  }
  try {
    raster_gl::runViewer(options);
  } catch (const raster_gl::ShaderError& e) {
    throw BadInput(e.what());
  } catch (const raster_gl::BlockLayoutError& e) {
    throw BadInput(e.what());
  }
  return kExitSuccess;
}

}  // namespace

void addViewCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* view = app.add_subcommand(
      "view",
      "Show a scene in a window with the rasterizer: W/S/A/D/Q/E move, the mouse (left button) "
      "turns, N day/night, C cel shading, O outlines, F12 screenshot");
  view->footer(exitCodesFooter({kExitSuccess, kExitBadInput, kExitEnvironment}));
  view->add_option("SCENE", options->scene, "The scene file (JSON)")->required();
  view->add_option("--variant", options->variant, "The variant to start with")
      ->capture_default_str();
  view->add_option("--camera", options->camera, "The camera to start from (default: the first)");
  view->add_option("--size", options->size, "The window size, WIDTHxHEIGHT")->capture_default_str();
  view->add_option("--shaders", options->shaders, "The TP2 shader folder (default: truelight's)");
  view->add_option("--spot-angle-units", options->spotAngleUnits,
                   "The unit of SpotLight.openingAngle for the shaders")
      ->check(CLI::IsMember({"deg", "rad"}))
      ->capture_default_str();
  view->add_option("--screenshot", options->screenshot,
                   "Render a few frames, save the window as this PNG and exit");
  view->add_option("--frames", options->frames, "Frames rendered before --screenshot saves")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  view->callback([options, &run] { run = [options] { return runView(*options); }; });
}

}  // namespace truelight::apps
