#include "truelight/rt_reference/readings.hpp"

#include "truelight/shading/lighting.hpp"

namespace truelight::rt {

namespace sh = shading;

const std::vector<ReadingFamily>& readingFamilies() {
  // The default first, then the course example's cel bands (on its diffuse only) and Blinn: the
  // order in which the gate is likeliest to find a student's set.
  static const std::vector<ReadingFamily> families{
      {sh::SPECULAR_PHONG, sh::CEL_SUN_DIFFUSE_SPECULAR},
      {sh::SPECULAR_BLINN, sh::CEL_SUN_DIFFUSE_SPECULAR},
      {sh::SPECULAR_PHONG, sh::CEL_SUN_DIFFUSE},
      {sh::SPECULAR_BLINN, sh::CEL_SUN_DIFFUSE},
      {sh::SPECULAR_PHONG, sh::CEL_SUN_DIFFUSE_COLOR},
      {sh::SPECULAR_BLINN, sh::CEL_SUN_DIFFUSE_COLOR},
  };
  return families;
}

std::string linearReadingLayer(int index) {
  return "readingDelta" + std::to_string(index);
}

std::string localReadingLayer(LocalReading reading) {
  switch (reading) {
    case LocalReading::TwoSided:
      return "readingLocalTwoSided";
    case LocalReading::SpecularGate:
      return "readingLocalSpecularGate";
    case LocalReading::ClampedTerms:
      return "readingLocalClampedTerms";
    case LocalReading::ClampedBlend:
      return "readingLocalClampedBlend";
  }
  return "readingLocal";
}

std::vector<std::string> readingLayerNames() {
  std::vector<std::string> names;
  for (int k = 0; k < kLinearReadingCount; ++k) names.push_back(linearReadingLayer(k));
  for (int k = 0; k < kLocalReadingCount; ++k) {
    names.push_back(localReadingLayer(static_cast<LocalReading>(k)));
  }
  names.emplace_back(kReadingMinLayer);
  names.emplace_back(kReadingMaxLayer);
  return names;
}

std::string specularModelName(int specularModel) {
  return specularModel == sh::SPECULAR_BLINN ? "Blinn" : "Phong";
}

std::string celTermsName(int celTerms) {
  switch (celTerms) {
    case sh::CEL_SUN_DIFFUSE:
      return "cel bands on the sun's diffuse factor only";
    case sh::CEL_SUN_DIFFUSE_COLOR:
      return "cel bands on the sun's diffuse colour only";
    default:
      return "cel bands on the sun's diffuse and specular factors";
  }
}

std::string spotAmbientName(int spotAmbient) {
  switch (spotAmbient) {
    case sh::SPOT_AMBIENT_UNSCALED:
      return "spot ambient unscaled";
    case sh::SPOT_AMBIENT_CONE_ATTENUATED:
      return "spot ambient scaled by the cone factor and the attenuation";
    case sh::SPOT_AMBIENT_ATTENUATED:
      return "spot ambient scaled by the attenuation";
    default:
      return "spot ambient scaled by the cone factor";
  }
}

std::string textureTintName(int textureTint) {
  switch (textureTint) {
    case sh::TINT_DIFFUSE:
      return "texture on the diffuse term only";
    case sh::TINT_AMBIENT_DIFFUSE_SPECULAR:
      return "texture on the ambient, diffuse and specular terms";
    case sh::TINT_DIFFUSE_SPECULAR:
      return "texture on the diffuse and specular terms";
    default:
      return "texture on the ambient and diffuse terms";
  }
}

std::string localReadingName(LocalReading reading, bool on) {
  switch (reading) {
    case LocalReading::TwoSided:
      return on ? "two-sided lighting" : "one-sided lighting";
    case LocalReading::SpecularGate:
      return on ? "specular gated by its own dot product only" : "specular gated by N.L";
    case LocalReading::ClampedTerms:
      return on ? "each light's terms clamped to [0, 1]" : "terms unclamped";
    case LocalReading::ClampedBlend:
      return on ? "colour clamped before blending" : "colour unclamped before blending";
  }
  return "";
}

}  // namespace truelight::rt
