#include "render_rt.hpp"

#include <memory>
#include <optional>
#include <stdexcept>

#include <tbb/global_control.h>

#include "truelight/rt_reference/reference_renderer.hpp"

namespace truelight::apps {

void addRtRenderOptions(CLI::App& render, RtRenderSettings& settings) {
  render
      .add_option("--spp", settings.samplesPerAxis,
                  "rt: N x N stratified samples per pixel, averaged into the colorSupersampled "
                  "layer (1: none)")
      ->check(CLI::Range(1, rt::kMaxSamplesPerAxis))
      ->capture_default_str();
  std::string names;
  for (const std::string& name : rt::hypothesisNames()) names += " " + name;
  render
      .add_option("--hypothesis", settings.hypothesis,
                  "rt: render with one known mistake switched on:" + names)
      ->capture_default_str();
  render
      .add_option("--threads", settings.threads, "rt: worker threads (0: as many as TBB chooses)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

images::LayeredImage renderWithReference(const RenderRequest& request,
                                         const RtRenderSettings& settings) {
  try {
    rt::ReferenceSettings reference;
    reference.samplesPerAxis = settings.samplesPerAxis;
    reference.hypothesis = rt::parseHypothesis(settings.hypothesis);
    std::optional<tbb::global_control> limit;
    if (settings.threads > 0) {
      limit.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(settings.threads));
    }
    return rt::renderReference(request.scene, request.camera, request.width, request.height,
                               reference);
  } catch (const std::invalid_argument& e) {
    // A bad setting, size or camera, or a scene state the reference does not model (rt::
    // UnsupportedScene): input, exit code 2.
    throw BadInput(std::string("rt: ") + e.what());
  }
}

}  // namespace truelight::apps
