// The course's TP2 frame (E1-E18) for a loaded scene, drawn with a TP2-compatible shader set into
// a Framebuffer. One renderer serves the headless command (EGL) and the window (GLFW): it needs
// a current GL 4.5 context, nothing else.
//
// What it computes itself, as a TP2 student would (GLM, float), never taken from the reference:
// the view (rotateX(-pitch) * rotateY(-yaw) * translate(-position)), the projection, each
// object's model matrix (its transform steps in order, then its parents'), the normal matrix
// transpose(inverse(mat3(modelView))), the lights' world positions and directions every frame
// (they follow their parent objects, E16), and the glass order.
//
// The frame: one glClear of colour, depth and stencil (E8); the opaque objects ordered by
// texture, mesh and material (one program: E18); the outlined ones writing stencil 1 where the
// depth test passes, then their outlines (edge shader) where the stencil is not 1, stencil on
// only for these draws (E6, E7, E9); the skybox at depth 1 with LEQUAL; the glass objects back to
// front by the view-space distance of their centres, blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA on
// the colour target only, blending on only for them (E5, E9).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "truelight/images/layered_image.hpp"
#include "truelight/raster_gl/block_layout.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/state_cache.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::raster_gl {

// raster_gl/shaders in the data folder (truelight/data_dir/data_dir.hpp): truelight's own TP2
// shader set.
std::filesystem::path defaultShaderDir();

struct RendererOptions {
  std::filesystem::path shaderDir = defaultShaderDir();
  // What the shaders expect in SpotLight.openingAngle: our shaders (and shared_shading) take
  // degrees; a shader set that calls cos() on it directly wants radians.
  SpotAngleUnits spotAngleUnits = SpotAngleUnits::Degrees;
  bool cel = true;       // shared_shading's default bands (uniform celLevels, if the set has it)
  bool outlines = true;  // stencil outlines of the outlined objects
  std::string fault;     // a deliberate mistake (fault.hpp), "" for none
};

// A camera as the course moves it: position, yaw and pitch in degrees.
struct CameraPose {
  glm::vec3 position{0.0f};
  float yawDegrees = 0.0f;
  float pitchDegrees = 0.0f;
  float fovYDegrees = 70.0f;
  float near = 0.1f;
  float far = 100.0f;
  static CameraPose from(const scenes::Camera& camera);
  glm::mat4 view() const;
};

struct FrameStats {
  StateCounters counters;  // state changes that reached GL in this frame
  int drawCalls = 0;
  int clears = 0;
};

class SceneRenderer {
 public:
  // Uploads the scene and loads the shader set (phong always; edge if an object is outlined, sky
  // if the scene has a skybox). `scene` must outlive the renderer. Throws ShaderError (shaders),
  // BlockLayoutError (an interface that cannot hold the scene's data), GlError.
  SceneRenderer(const scenes::Scene& scene, RendererOptions options);
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;

  // Draws one frame into `target` (bound here) seen from `camera`. Throws GlError on any GL error.
  FrameStats draw(const Framebuffer& target, const CameraPose& camera);

  void setCel(bool cel);
  void setOutlines(bool outlines);
  const RendererOptions& options() const;
  // Notes about the shader set (uniforms the driver dropped, blocks not used), once each.
  const std::vector<std::string>& notes() const;

  struct Impl;  // defined in scene_renderer.cpp (public so its helper functions can take it)

 private:
  std::unique_ptr<Impl> impl_;
};

// The render layers (reports/render_layers.hpp) read back from `target` (resolved first), rows
// from the top; object.id is -1 where nothing was drawn.
images::LayeredImage readRenderLayers(const Framebuffer& target);

}  // namespace truelight::raster_gl
