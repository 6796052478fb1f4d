// `truelight view`: the scene in a GLFW window, drawn by the same SceneRenderer as the headless
// command, with a Dear ImGui panel. Camera as in the course: W/S forward and back, A/D sideways,
// Q/E down and up (world Y), the mouse with the left button held turns (yaw, pitch); shift moves
// faster. N toggles day/night, C cel bands, O outlines, F12 (or P) saves a screenshot.
#pragma once

#include <filesystem>
#include <string>

#include "truelight/raster_gl/scene_renderer.hpp"

namespace truelight::raster_gl {

struct ViewerOptions {
  std::filesystem::path sceneFile;
  std::string variant = "default";  // the night switch toggles between this and "night"
  int camera = 0;
  int width = 1280;
  int height = 720;
  RendererOptions renderer;
  // Non-empty: render `screenshotFrames` frames, save the window's picture (PNG, panel
  // included) there and exit.
  std::filesystem::path screenshot;
  int screenshotFrames = 5;
};

// Runs until the window is closed (or the screenshot is saved). Throws EnvironmentError when no
// window can be opened (no display, no GL 4.5), ShaderError/BlockLayoutError/SceneError for bad
// input.
void runViewer(const ViewerOptions& options);

}  // namespace truelight::raster_gl
