#include "render_rt.hpp"

#include "truelight/raster_gl/environment_error.hpp"

namespace truelight::apps {

void addRtRenderOptions(CLI::App&, RtRenderSettings&) {}

reports::LayeredImage renderWithReference(const RenderRequest&, const RtRenderSettings&) {
  throw EnvironmentError("the rt renderer is not part of this build yet");
}

}  // namespace truelight::apps
