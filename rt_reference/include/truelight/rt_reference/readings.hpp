// The accepted readings of the points the TP2 statement leaves open (docs/READINGS.md), as the
// reference renders them and as the gate searches them. A frame is shaded under one reading
// (ReferenceSettings: its members are shading::ShadingConfig's); with readingLayers it also
// writes what the other readings would draw, in three kinds:
//  - a family is a render of its own: the specular model and what the cel bands quantize change
//    the colour everywhere, and the conditioning mask with it;
//  - a linear reading (what scales a spot's ambient term, which terms the texture tints) changes
//    the colour by a sum of the fragments' terms: the layer readingDelta<k> holds the colour
//    under linear reading k minus the frame's (blended as the frame's glass is), exactly;
//  - a local reading (two-sided lighting, the specular gate, clamped terms, the 8-bit clamp of
//    each fragment before blending) changes the colour on known pixels only (back faces, N.L <= 0,
//    a term above 1, glass over colours above 1): readingMin/readingMax bound the colour under
//    every combination of them, and readingLocal<Name> holds the colour with that one reading
//    changed minus the frame's, to tell which one a rasterizer follows.
#pragma once

#include <string>
#include <vector>

namespace truelight::rt {

// Linear readings: index 4 * spotAmbient + textureTint (shading::SPOT_AMBIENT_*, TINT_*).
inline constexpr int kSpotAmbientReadings = 4;
inline constexpr int kTextureTintReadings = 4;
inline constexpr int kLinearReadingCount = kSpotAmbientReadings * kTextureTintReadings;

struct LinearReading {
  int spotAmbient = 0;
  int textureTint = 0;
};

inline LinearReading linearReading(int index) {
  return {index / kTextureTintReadings, index % kTextureTintReadings};
}
inline int linearReadingIndex(const LinearReading& r) {
  return r.spotAmbient * kTextureTintReadings + r.textureTint;
}

enum class LocalReading { TwoSided, SpecularGate, ClampedTerms, ClampedBlend };
inline constexpr int kLocalReadingCount = 4;

// Families: the renders the gate tries, in order (the reference's default first).
struct ReadingFamily {
  int specularModel = 0;  // shading::SPECULAR_*
  int celTerms = 0;       // shading::CEL_SUN_*
};
const std::vector<ReadingFamily>& readingFamilies();

// The layers readingLayers adds (R, G, B each): readingDelta<k> for k = 0 .. 15, readingLocal<Name>
// for each local reading, readingMin and readingMax.
std::string linearReadingLayer(int index);
std::string localReadingLayer(LocalReading reading);
inline constexpr const char* kReadingMinLayer = "readingMin";
inline constexpr const char* kReadingMaxLayer = "readingMax";
std::vector<std::string> readingLayerNames();

// For people: "Blinn", "the sun's diffuse factor only", "scaled by the cone factor", ...
std::string specularModelName(int specularModel);
std::string celTermsName(int celTerms);
std::string spotAmbientName(int spotAmbient);
std::string textureTintName(int textureTint);
std::string localReadingName(LocalReading reading, bool on);

}  // namespace truelight::rt
