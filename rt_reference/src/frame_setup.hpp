// What a frame fixes before anything is traced: the checks of the request and the scene, each
// surface's look (material, texture, normal matrix, glass rank) and the textures' bounds.
#pragma once

#include <vector>

#include "frame.hpp"
#include "truelight/rt_reference/ray_scene.hpp"
#include "truelight/scenes/scene.hpp"

namespace truelight::rt::detail {

// The material and texture each object is drawn with: its own, or under stale-material /
// stale-texture the previous mesh object's in scene order (the first keeps its own).
struct ObjectLook {
  int material = scenes::kNoIndex;
  int texture = scenes::kNoIndex;
};

std::vector<ObjectLook> objectLooks(const scenes::Scene& scene, Hypothesis h);
std::vector<SurfaceLook> surfaceLooks(const Frame& f, const RayScene& set,
                                      const std::vector<ObjectLook>& objects);
// Back to front by the view-space distance of each glass object's centre (its mesh's
// bounding-box centre through its model matrix); ties keep scene order.
void rankGlass(const Frame& f, std::vector<SurfaceLook>& looks);
// Throws std::invalid_argument (a bad camera or setting) or UnsupportedScene.
void validate(const scenes::Scene& scene, int camera, const ReferenceSettings& settings);
// Per texture, per level: the greatest minus the least texel, channel by channel, and under
// LINEAR filtering the neighbourhood spread table of the levels small enough.
std::vector<std::vector<TexelBounds>> texelBoundsOf(const scenes::Scene& scene);
// Per texture, Frame::greatestLevelBelowZero.
std::vector<double> greatestLevelThresholds(const scenes::Scene& scene);
// What hypothesis h changes on the fragment path (ShadingRecipe).
ShadingRecipe recipeOf(Hypothesis h);
// Sets every member of f that its scene, camera and settings decide (f made with them), before
// anything is traced: the screen's mapping, the shading configuration, the lights, the surfaces'
// looks. The bounds are the scene's (texelBoundsOf, greatestLevelThresholds), kept by the caller.
void setUpFrame(Frame& f, const std::vector<std::vector<TexelBounds>>& texelBounds,
                const std::vector<double>& greatestLevelBelowZero);

}  // namespace truelight::rt::detail
