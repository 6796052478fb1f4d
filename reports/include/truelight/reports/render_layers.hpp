// The layers of a render, as both renderers write them (`truelight render`), so that the
// comparison can line them up: colour, then the auxiliary layers the rasterizer's own shaders
// write into extra render targets and the reference computes at its hits.
//
// Conventions: row 0 at the top; linear float values; view space is the course's (camera at the
// origin looking down -Z). Where nothing is drawn (the sky), `object.id` is -1 and position,
// normal, uv and lighting are 0.
#pragma once

#include "truelight/reports/layered_image.hpp"

namespace truelight::reports::layers {

inline constexpr const char* kColor = "color";        // R G B A: the final colour
inline constexpr const char* kPosition = "position";  // X Y Z: view-space position
inline constexpr const char* kNormal = "normal";      // X Y Z: view-space normal, normalized
inline constexpr const char* kUv = "uv";              // U V: texture coordinates
inline constexpr const char* kObject = "object";      // id: index into Scene::objects, or -1
inline constexpr const char* kLighting = "lighting";  // R G B: the colour before cel bands
// Written by the reference only:
inline constexpr const char* kMask = "mask";                // bits: conditioning mask (as float)
inline constexpr const char* kGlassSorted = "glassSorted";  // R G B A: glass sorted per pixel

// An image of the given size with the layers both renderers write, all zero but object.id (-1).
LayeredImage makeRenderImage(int width, int height);

}  // namespace truelight::reports::layers
