#include "render_gl.hpp"

#include "truelight/raster_gl/environment_error.hpp"

namespace truelight::apps {

void addGlRenderOptions(CLI::App&, GlRenderSettings&) {}

reports::LayeredImage renderWithGl(const RenderRequest&, const GlRenderSettings&) {
  throw EnvironmentError("the gl renderer is not part of this build yet");
}

}  // namespace truelight::apps
