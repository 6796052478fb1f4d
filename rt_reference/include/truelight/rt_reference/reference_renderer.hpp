// The ground truth of one frame: what OpenGL must produce at every pixel if the rasterizer does
// what the course's TP2 asks, computed on the reference's own path (double precision where it
// is cheap) and written as the render layers of reports/render_layers.hpp.
//
// The frame, as the rasterizer draws it (raster_gl, issue 3), replayed on the fragments that
// the rays through the pixel centres meet:
//  1. clear: colour (0, 0, 0, 1), depth 1, stencil 0;
//  2. every opaque object, depth test LESS with depth writes; the outlined ones also write
//     stencil 1 where the depth test passes (ALWAYS 1, KEEP KEEP REPLACE), after the others. So
//     stencil = 1 exactly where the nearest opaque fragment is an outlined object's;
//  3. every outlined object's shell (ray_scene.hpp, kOutlineOffset), black (alpha 1), where the
//     stencil is NOTEQUAL 1 and the depth test passes (LESS, depth writes on);
//  4. the skybox at depth 1 with LEQUAL: where nothing was drawn, the cubemap texel along the
//     world-space view direction (LINEAR, CLAMP_TO_EDGE, faces not seamless); without a skybox
//     the clear colour stays;
//  5. the glass objects, back to front by the view-space distance (length) of their centres (the
//     world position of their mesh's bounding-box centre), ties in scene order; each object's
//     triangles in index order; depth test LESS, depth writes on (ReferenceSettings), blending
//     SRC_ALPHA, ONE_MINUS_SRC_ALPHA on all four channels; no face culling anywhere.
// The auxiliary layers (position, normal, uv, object, lighting) describe the nearest opaque
// surface; mask.Y says where shells or glass cover it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "truelight/images/layered_image.hpp"
#include "truelight/rt_reference/hypothesis.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::rt {

// The scene or request asks for a state the reference does not model; the message says which.
class UnsupportedScene : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ReferenceSettings {
  int samplesPerAxis = 1;  // --spp N: N x N stratified samples, averaged (colorSupersampled)
  HypothesisSetting hypothesis;
  int specularModel = 0;  // shading::SPECULAR_PHONG
  int spotModel = 0;      // shading::SPOT_OPENGL
  int celLevels = 4;      // shading::kDefaultCelLevels
  bool glassDepthWrites = true;
  // The accepted reading the frame is shaded under (docs/READINGS.md; shading::ShadingConfig's
  // members of the same names, 0 the reference's default).
  int specularGate = 0;  // shading::SPECULAR_GATE_*
  int celTerms = 0;      // shading::CEL_SUN_*
  int spotAmbient = 0;   // shading::SPOT_AMBIENT_*
  int textureTint = 0;   // shading::TINT_*
  int clampTerms = 0;    // shading::CLAMP_*
  bool twoSided = false;
  // Also write the readings layers (readings.hpp): the frame under the other linear and local
  // readings. Not with a hypothesis.
  bool readingLayers = false;
};

inline constexpr int kMaxSamplesPerAxis = 16;

// Embree's device configuration for the reference: the environment's TRUELIGHT_EMBREE_CONFIG
// where set (rtcNewDevice's string, e.g. "threads=2" or "verbose=1"), else "" (Embree's
// defaults). It changes how Embree builds, never what the reference outputs.
std::string embreeConfigFromEnvironment();

// The scene's Embree scenes, built once, rendered from any of its cameras. Throws
// UnsupportedScene or std::invalid_argument (settings) on construction, and EmbreeError
// (embree_device.hpp) where Embree cannot make its device or commit a scene: the environment
// cannot render, whatever the input.
class ReferenceRenderer {
 public:
  // `embreeConfig`: Embree's device configuration (rtcNewDevice's string).
  ReferenceRenderer(const scenes::Scene& scene, const ReferenceSettings& settings,
                    const std::string& embreeConfig = embreeConfigFromEnvironment());
  ~ReferenceRenderer();
  ReferenceRenderer(const ReferenceRenderer&) = delete;
  ReferenceRenderer& operator=(const ReferenceRenderer&) = delete;

  // Throws std::invalid_argument for a bad camera index or size (CameraModel's checks).
  images::LayeredImage render(int camera, int width, int height) const;
  // The same frame into `image`, reusing its memory where it already has this frame's size and
  // layers (the frames of a viewer, a benchmark or a sweep); otherwise it is replaced. Every
  // channel of every pixel is written.
  void render(int camera, int width, int height, images::LayeredImage& image) const;

 private:
  struct Geometry;
  const scenes::Scene* scene_;
  ReferenceSettings settings_;
  std::unique_ptr<Geometry> geometry_;
};

// ReferenceRenderer(scene, settings).render(camera, width, height), the request checked first.
// Renders scene.cameras[camera] at width x height. Throws std::invalid_argument (a bad size,
// camera or setting), UnsupportedScene or EmbreeError before anything is traced. Deterministic: the
// same bytes whatever the number of threads TBB is given.
images::LayeredImage renderReference(const scenes::Scene& scene, int camera, int width, int height,
                                     const ReferenceSettings& settings);

}  // namespace truelight::rt
