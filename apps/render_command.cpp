#include "render_command.hpp"

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "memory_budget.hpp"
#include "render_gl.hpp"
#include "render_rt.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/images/layered_image.hpp"
#include "truelight/images/render_layers.hpp"
#include "truelight/reports/report.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::apps {

std::pair<int, int> parseImageSize(const std::string& text) {
  const auto x = text.find('x');
  int width = 0, height = 0;
  const auto parse = [](std::string_view digits, int& value) {
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return ec == std::errc() && end == digits.data() + digits.size() && !digits.empty();
  };
  const std::string_view all(text);
  if (x == std::string::npos || !parse(all.substr(0, x), width) ||
      !parse(all.substr(x + 1), height)) {
    throw BadInput("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw BadInput("--size '" + text + "': each side must be between 1 and 16384 pixels");
  }
  return {width, height};
}

namespace {

struct RenderOptions {
  std::string scene;
  std::string renderer;
  std::string variant = "default";
  std::string camera;
  std::string size = "1280x720";
  std::string out;
  GlRenderSettings gl;
  RtRenderSettings rt;
  std::vector<const CLI::Option*> glOptions, rtOptions;  // each renderer's own
};

// An option of the other renderer is refused rather than ignored: `--renderer rt --msaa` would
// otherwise render without what was asked for and say nothing.
void refuseOtherRenderersOptions(const RenderOptions& options) {
  const bool gl = options.renderer == "gl";
  for (const CLI::Option* option : gl ? options.rtOptions : options.glOptions) {
    if (option->count() > 0) {
      throw BadInput(option->get_name() + " is an option of --renderer " + (gl ? "rt" : "gl") +
                     ", not of --renderer " + options.renderer);
    }
  }
}

int runRender(const RenderOptions& options) {
  refuseOtherRenderersOptions(options);
  const auto [width, height] = parseImageSize(options.size);
  checkMemoryBudget("render --renderer " + options.renderer + " --size " + options.size,
                    options.renderer == "gl" ? MemoryWork::kRenderGl : MemoryWork::kRenderRt, width,
                    height, {options.gl.msaa, options.rt.samplesPerAxis > 1});
  reports::checkOutputDir(options.out);
  RenderRequest request;
  request.scene = scenes::loadScene(options.scene, options.variant);
  request.width = width;
  request.height = height;
  if (!options.camera.empty()) {
    request.camera = request.scene.findCamera(options.camera);
    if (request.camera < 0) {
      std::string names;
      for (const scenes::Camera& c : request.scene.cameras) names += " " + c.name;
      throw BadInput(options.scene + ": no camera '" + options.camera + "' (cameras:" + names +
                     ")");
    }
  }
  const images::LayeredImage image = options.renderer == "gl"
                                         ? renderWithGl(request, options.gl)
                                         : renderWithReference(request, options.rt);
  // The folder is made only once the render succeeded: bad input leaves nothing behind.
  const std::filesystem::path outDir = options.out;
  if (!std::filesystem::is_directory(outDir)) {
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) throw BadInput(options.out + ": cannot create the output folder: " + ec.message());
  }

  // The names are the scene's, not ours: made safe (files::slug, docs/SECURITY.md).
  const std::string name = reports::viewStem(request.scene.name, request.scene.variant,
                                             request.scene.cameras[request.camera].name) +
                           "-" + options.renderer;
  images::writeExr(outDir / (name + ".exr"), image);
  images::writePngPreview(outDir / (name + ".png"), image, images::layers::kColor);
  std::cout << files::forTerminal((outDir / (name + ".exr")).string()) << "\n";
  return kExitSuccess;
}

}  // namespace

void addRenderCommand(CLI::App& app, std::function<int()>& run) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render",
      "Render one view with the rasterizer (gl) or the reference (rt): a multi-layer "
      "EXR (colour and auxiliary layers) and a PNG preview");
  render->footer(exitCodesFooter({kExitSuccess, kExitBadInput, kExitEnvironment}));
  render->add_option("SCENE", options->scene, "The scene file (JSON)")->required();
  render
      ->add_option("--renderer", options->renderer,
                   "gl (the OpenGL rasterizer) or rt (the "
                   "Embree reference)")
      ->required()
      ->check(CLI::IsMember({"gl", "rt"}));
  render->add_option("--variant", options->variant, "The variant (default, night, ...)")
      ->capture_default_str();
  render->add_option("--camera", options->camera, "A camera of the scene (default: its first)");
  render->add_option("--size", options->size, "The image size, WIDTHxHEIGHT")
      ->capture_default_str();
  render->add_option("--out", options->out, "The folder to write into")->required();
  const auto added = [render](std::size_t before) {
    const auto all = render->get_options();
    return std::vector<const CLI::Option*>(all.begin() + static_cast<std::ptrdiff_t>(before),
                                           all.end());
  };
  std::size_t before = render->get_options().size();
  addGlRenderOptions(*render, options->gl);
  options->glOptions = added(before);
  before = render->get_options().size();
  addRtRenderOptions(*render, options->rt);
  options->rtOptions = added(before);
  render->callback([options, &run] { run = [options] { return runRender(*options); }; });
}

}  // namespace truelight::apps
