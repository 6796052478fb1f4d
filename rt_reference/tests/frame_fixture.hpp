// A frame set up as the renderer sets it up (frame_setup.hpp), on a scene built in code, with
// its real Embree scenes: for the tests of the reference's pieces that need a frame but no
// render.
#pragma once

#include <utility>
#include <vector>

#include "frame.hpp"
#include "frame_setup.hpp"
#include "truelight/rt_reference/camera_model.hpp"
#include "truelight/rt_reference/embree_device.hpp"
#include "truelight/rt_reference/ray_scene.hpp"
#include "truelight/rt_reference/reference_renderer.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::rt::testing {

class FrameFixture {
 public:
  FrameFixture(scenes::Scene scene, int width, int height, ReferenceSettings settings = {})
      : scene_(std::move(scene)),
        settings_(std::move(settings)),
        camera_(scene_.cameras[0], width, height),
        opaque_(device_, scene_, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Opaque),
        shells_(device_, scene_, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::OutlineShells),
        glass_(device_, scene_, RTC_BUILD_QUALITY_MEDIUM, SurfaceSet::Glass),
        texelBounds_(detail::texelBoundsOf(scene_)),
        thresholds_(detail::greatestLevelThresholds(scene_)),
        frame_(scene_, camera_, settings_, opaque_, shells_, glass_) {
    detail::validate(scene_, 0, settings_);
    detail::setUpFrame(frame_, texelBounds_, thresholds_);
  }
  FrameFixture(const FrameFixture&) = delete;
  FrameFixture& operator=(const FrameFixture&) = delete;

  const detail::Frame& frame() const { return frame_; }
  const CameraModel& camera() const { return camera_; }

 private:
  scenes::Scene scene_;
  ReferenceSettings settings_;
  CameraModel camera_;
  EmbreeDevice device_;
  RayScene opaque_, shells_, glass_;
  std::vector<std::vector<detail::TexelBounds>> texelBounds_;
  std::vector<double> thresholds_;
  detail::Frame frame_;
};

}  // namespace truelight::rt::testing
