// What every raster_gl GL test shares: a headless context (the test skips, with the reason,
// where none can be made), every GL error and KHR_debug error a failure, small scenes built in
// code, and the image a failing image test got written next to the test (EXR) for inspection.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "truelight/images/layered_image.hpp"
#include "truelight/raster_gl/egl_context.hpp"
#include "truelight/raster_gl/framebuffer.hpp"
#include "truelight/raster_gl/gl_error.hpp"
#include "truelight/raster_gl/scene_renderer.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::raster_gl::testing {

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      EglContextOptions options;
      options.debugOutput = true;
      context_.emplace(options);
    } catch (const EnvironmentError& e) {
      GTEST_SKIP() << "no OpenGL 3.3 context: " << e.what();
    }
  }

  void TearDown() override {
    if (!context_) return;
    const GLenum error = glGetError();
    EXPECT_EQ(error, static_cast<GLenum>(GL_NO_ERROR)) << glErrorName(error);
    for (const GlDebugMessage& m : context_->takeDebugMessages()) {
      if (expectDriverErrors_) continue;
      EXPECT_NE(m.type, static_cast<GLenum>(GL_DEBUG_TYPE_ERROR)) << m.text;
    }
    if (HasFailure() && image_) {
      const std::string name =
          std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".exr";
      images::writeExr(name, *image_);
      std::cerr << "the image this test got: " << std::filesystem::absolute(name) << "\n";
    }
  }

  // Renders `scene` from camera 0 at width x height and keeps the layers for TearDown.
  const images::LayeredImage& render(const scenes::Scene& scene, int width, int height,
                                     RendererOptions options = {}, FrameStats* stats = nullptr) {
    SceneRenderer renderer(scene, std::move(options));
    Framebuffer target(width, height, false, "test target");
    const FrameStats frame = renderer.draw(target, CameraPose::from(scene.cameras.at(0)));
    if (stats != nullptr) *stats = frame;
    image_.emplace(readRenderLayers(target));
    return *image_;
  }

  std::optional<EglContext> context_;
  // Set by the tests that feed the driver a broken shader on purpose: its compile error is then
  // reported through KHR_debug too.
  bool expectDriverErrors_ = false;
  std::optional<images::LayeredImage> image_;
};

inline glm::vec4 pixel(const images::LayeredImage& image, const std::string& layer, int x, int y,
                       int channels = 4) {
  static const char* kNames[] = {"R", "G", "B", "A"};
  static const char* kXyz[] = {"X", "Y", "Z"};
  glm::vec4 value(0.0f);
  const std::size_t p = static_cast<std::size_t>(y) * image.width() + x;
  for (int c = 0; c < channels; ++c) {
    const std::string channel =
        layer + "." + (layer == "position" || layer == "normal" ? kXyz[c] : kNames[c]);
    value[c] = image.channel(channel)[p];
  }
  return value;
}

inline float objectId(const images::LayeredImage& image, int x, int y) {
  return image.channel("object.id")[static_cast<std::size_t>(y) * image.width() + x];
}

// A 1x1 texture of one colour.
inline scenes::Texture solidTexture(const std::string& name, glm::vec4 rgba) {
  scenes::Texture texture;
  texture.name = name;
  scenes::Image image;
  image.width = image.height = 1;
  image.texels = {rgba.r, rgba.g, rgba.b, rgba.a};
  texture.levels.push_back(image);
  return texture;
}

inline scenes::Material material(const std::string& name, glm::vec3 emission, glm::vec3 ambient,
                                 glm::vec3 diffuse, glm::vec3 specular, float shininess = 10.0f) {
  scenes::Material m;
  m.name = name;
  m.emission = emission;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  return m;
}

inline scenes::TransformStep translate(glm::dvec3 t) {
  scenes::TransformStep step;
  step.kind = scenes::TransformStep::Kind::Translate;
  step.value = t;
  return step;
}

inline scenes::TransformStep rotate(glm::dvec3 axis, double degrees) {
  scenes::TransformStep step;
  step.kind = scenes::TransformStep::Kind::Rotate;
  step.value = axis;
  step.degrees = degrees;
  return step;
}

inline scenes::Object object(const std::string& name, int mesh, int material,
                             std::vector<scenes::TransformStep> transform, int texture = -1) {
  scenes::Object o;
  o.name = name;
  o.mesh = mesh;
  o.material = material;
  o.texture = texture;
  o.transform = std::move(transform);
  return o;
}

// A camera at (0, 0, distance) looking down -Z.
inline scenes::Camera frontCamera(double distance = 5.0, double fovY = 40.0) {
  scenes::Camera camera;
  camera.name = "front";
  camera.position = {0.0, 0.0, distance};
  camera.fovYDegrees = fovY;
  return camera;
}

// A plane facing +Z, towards frontCamera (the scene's plane faces +Y: turned by 90 degrees about
// X), moved to depth z.
inline scenes::Object facingPlane(const std::string& name, int mesh, int material, double z,
                                  int texture = -1) {
  return object(name, mesh, material, {rotate({1, 0, 0}, 90.0), translate({0, 0, z})}, texture);
}

// A shader folder written for a test (a foreign TP2 set).
inline std::filesystem::path writeShaderSet(
    const std::string& name, const std::vector<std::pair<std::string, std::string>>& files) {
  const std::filesystem::path dir = std::filesystem::absolute("shader_sets") / name;
  std::filesystem::create_directories(dir);
  for (const auto& [file, text] : files) std::ofstream(dir / file) << text;
  return dir;
}

}  // namespace truelight::raster_gl::testing
