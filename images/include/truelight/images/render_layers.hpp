// The layers of a render, as both renderers write them (`truelight render`), so that the
// comparison can line them up: colour, then the auxiliary layers the rasterizer's own shaders
// write into extra render targets and the reference computes at its hits.
//
// Conventions: row 0 at the top; linear float values; view space is the course's (camera at the
// origin looking down -Z). Where nothing is drawn (the sky), `object.id` is -1 and position,
// normal, uv and lighting are 0.
#pragma once

#include "truelight/images/layered_image.hpp"

namespace truelight::images::layers {

inline constexpr const char* kColor = "color";        // R G B A: the final colour
inline constexpr const char* kPosition = "position";  // X Y Z: view-space position
inline constexpr const char* kNormal = "normal";      // X Y Z: view-space normal, normalized
inline constexpr const char* kUv = "uv";              // U V: texture coordinates
inline constexpr const char* kObject = "object";      // id: index into Scene::objects, or -1
inline constexpr const char* kLighting = "lighting";  // R G B: the colour before cel bands
// Written by the reference only:
inline constexpr const char* kMask = "mask";                // bits: conditioning mask (as float)
inline constexpr const char* kGlassSorted = "glassSorted";  // R G B A: glass sorted per pixel
// R G B A: per channel, the least / greatest colour over the levels of detail that GL lets an
// implementation use at that fragment (approximate scale factor, 2x2-quad derivatives, lambda
// to 1/256, filtering weights to 8 bits, the precision of its float interpolation of the texture
// coordinates), the same lighting applied, and where a light with a
// specular colour is at the terminator (mask bit kTerminator) of per-fragment lighting, over its
// terms on both sides of it (not under the per-vertex hypothesis);
// a rasterizer's colour anywhere between the two is right. Under glass, each glass fragment's
// range blended.
inline constexpr const char* kColorLodMin = "colorLodMin";
inline constexpr const char* kColorLodMax = "colorLodMax";
// R G B A: the mean of N x N stratified samples per pixel (`--spp N`, N > 1 only).
inline constexpr const char* kColorSupersampled = "colorSupersampled";

// The bits of mask.Y (a float holding their sum): why the exact answer at a pixel is
// ill-conditioned (a tiny perturbation changes it a lot). A pixel with no bit set is stable.
namespace mask {
inline constexpr unsigned kEdge = 1u << 0;           // centre within 0.01 px of an edge that
                                                     // changes the visible surface
inline constexpr unsigned kDepth = 1u << 1;          // two surfaces (or two sides of one)
                                                     // within 2 steps of a 24-bit depth buffer
inline constexpr unsigned kSpotCone = 1u << 2;       // |cos gamma - cos delta| < 1e-4 (OpenGL spot)
inline constexpr unsigned kCelBand = 1u << 3;        // a sun factor within tolerance of a cel band
inline constexpr unsigned kNearestTexel = 1u << 4;   // a NEAREST lookup near a texel boundary
inline constexpr unsigned kOutline = 1u << 5;        // near an edge of an outline shell
inline constexpr unsigned kTerminator = 1u << 6;     // N.L within 1e-4 of 0 for a light that
                                                     // reaches the point (specular switches)
inline constexpr unsigned kGlass = 1u << 7;          // glass blended here (aux layers: opaque only)
inline constexpr unsigned kCubeSeam = 1u << 8;       // sky within one texel of a cubemap face edge
inline constexpr unsigned kSpecularPower = 1u << 9;  // shininess x specular term x 2^-22 > 1e-4:
                                                     // x^s magnifies float rounding (s >= 419)
// What mask.Y holds, in words: the header attribute `layer.mask.Y` of every EXR with the mask.
inline constexpr const char* kMeaning =
    "the reference's conditioning bits, as a float: 0 stable; else the sum of 1 edge, 2 depth "
    "tie, 4 spot cone, 8 cel band, 16 nearest texel, 32 outline, 64 terminator, 128 glass, "
    "256 cube seam, 512 specular power (docs/REPORTS.md)";
static_assert(kEdge == 1 && kDepth == 2 && kSpotCone == 4 && kCelBand == 8 && kNearestTexel == 16 &&
                  kOutline == 32 && kTerminator == 64 && kGlass == 128 && kCubeSeam == 256 &&
                  kSpecularPower == 512,
              "kMeaning lists the bits above");
}  // namespace mask

// An image of the given size with the layers both renderers write, all zero but object.id (-1).
LayeredImage makeRenderImage(int width, int height);
// makeRenderImage plus the reference's own layers (mask, glassSorted, colorLodMin/Max, and
// colorSupersampled when `supersampled`).
LayeredImage makeReferenceImage(int width, int height, bool supersampled);

}  // namespace truelight::images::layers
