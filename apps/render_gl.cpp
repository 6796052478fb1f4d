#include "render_gl.hpp"

#include <epoxy/gl.h>
#include <malloc.h>

#include <iostream>

#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/fault.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/gl_limits.hpp"
#include "truelight/raster_gl/render_time_limit.hpp"
#include "truelight/raster_gl/scene_renderer.hpp"
#include "truelight/raster_gl/shader_program.hpp"
#include "view_stop.hpp"

namespace truelight::apps {

void addGlRenderOptions(CLI::App& render, GlRenderSettings& settings) {
  render.add_option("--shaders", settings.shaders,
                    "gl: the TP2 shader folder (phong, edge, sky .vs.glsl/.fs.glsl; default: "
                    "truelight's raster_gl/shaders)");
  render
      .add_option("--spot-angle-units", settings.spotAngleUnits,
                  "gl: the unit of SpotLight.openingAngle handed to the shaders (truelight's "
                  "shaders expect deg)")
      ->check(CLI::IsMember({"deg", "rad"}))
      ->capture_default_str();
  render.add_flag("--stats", settings.stats,
                  "gl: print the frame's state changes (programs, textures, vertex arrays, "
                  "buffers, enables) and draw calls");
  render.add_flag("--msaa", settings.msaa, "gl: 4x multisampling (leave off for comparisons)");
  render
      .add_option("--render-timeout", settings.renderTimeout,
                  "gl: seconds a render may take before it is stopped and fails (shaders that "
                  "never finish); 0: no limit (and no render process). Default: " +
                      std::string(raster_gl::kRenderTimeLimitVariable) + ", else " +
                      raster_gl::secondsText(raster_gl::kDefaultRenderTimeLimitSeconds))
      ->check(CLI::NonNegativeNumber);
  render.add_flag("--no-cel", settings.noCel, "gl: no cel bands");
  render.add_flag("--no-outlines", settings.noOutlines, "gl: no stencil outlines");
  render.add_option("--fault", settings.fault, "gl, for tests: render with a deliberate mistake")
      ->check(
          [](const std::string& name) {
            try {
              raster_gl::parseFault(name);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "FAULT")
      ->group("");
}

images::LayeredImage renderWithGl(const RenderRequest& request, const GlRenderSettings& settings) {
  // llvmpipe allocates per frame; glibc handing that memory back to the OS each time is slow.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  raster_gl::RendererOptions options;
  if (!settings.shaders.empty()) options.shaderDir = settings.shaders;
  options.spotAngleUnits = settings.spotAngleUnits == "rad" ? raster_gl::SpotAngleUnits::Radians
                                                            : raster_gl::SpotAngleUnits::Degrees;
  options.cel = !settings.noCel;
  options.outlines = !settings.noOutlines;
  options.fault = settings.fault;
  if (!settings.shaders.empty() && !std::filesystem::is_directory(settings.shaders)) {
    throw BadInput("--shaders " + settings.shaders + ": no such folder");
  }

  double seconds = settings.renderTimeout;
  try {
    if (seconds < 0.0) seconds = raster_gl::renderTimeLimitFromEnvironment();
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  const auto render = [&request, &settings, &options] {
    raster_gl::EglContext context;
    // The size against the implementation's limits before anything is allocated.
    raster_gl::checkRenderTargetSize(raster_gl::queryGlLimits(), request.width, request.height,
                                     settings.msaa ? 4 : 1);
    raster_gl::SceneRenderer renderer(request.scene, options);
    for (const std::string& note : renderer.notes())
      std::cerr << "truelight: note: " << note << "\n";
    raster_gl::Framebuffer target(request.width, request.height, settings.msaa, "render target");
    const raster_gl::FrameStats stats =
        renderer.draw(target, raster_gl::CameraPose::from(request.scene.cameras[request.camera]));
    if (settings.stats) {
      std::cout << "state changes: " << raster_gl::describe(stats.counters) << "; draw calls "
                << stats.drawCalls << "; clears " << stats.clears << "\n";
    }
    images::LayeredImage layers = raster_gl::readRenderLayers(target);
    // What rendered it, for the report (docs/REPORTS.md, "Provenance"): only the render process
    // has a context to ask.
    for (const auto& [name, key] : {std::pair{"gl.vendor", GL_VENDOR},
                                    {"gl.renderer", GL_RENDERER},
                                    {"gl.version", GL_VERSION}}) {
      const GLubyte* text = glGetString(key);
      layers.setAttribute(name, text != nullptr ? reinterpret_cast<const char*>(text) : "?");
    }
    return layers;
  };
  try {
    return raster_gl::renderWithTimeLimit(render, seconds);
  } catch (const raster_gl::ShaderError& e) {
    throw shaderInputError(e.what());
  } catch (const raster_gl::SpotSlotsError& e) {
    // The view needs more spots than the shaders hold: gate and grade judge the other views.
    throw RenderInputError("the shaders hold " + std::to_string(e.slots()) + " spots, this needs " +
                               std::to_string(e.needed()),
                           "spot-slots");
  } catch (const raster_gl::BlockLayoutError& e) {
    throw RenderInputError(e.what(), "block-layout");
  } catch (const raster_gl::GlLimitError& e) {
    throw RenderInputError(e.what(), "gl-limit");
  }
}

}  // namespace truelight::apps
