#include "truelight/rt_reference/hypothesis.hpp"

#include <array>
#include <charconv>
#include <stdexcept>
#include <utility>

namespace truelight::rt {

namespace {

constexpr const char* kCelLevelsPrefix = "cel-levels-";

constexpr std::array<std::pair<Hypothesis, const char*>, 15> kNames = {{
    {Hypothesis::None, "none"},
    {Hypothesis::ObserverWorldPosition, "observer-world"},
    {Hypothesis::NoNormalMatrix, "no-normal-matrix"},
    {Hypothesis::NormalizedPerVertex, "normalized-per-vertex"},
    {Hypothesis::Gouraud, "gouraud"},
    {Hypothesis::NoSpotCutoff, "no-spot-cutoff"},
    {Hypothesis::OpeningAngleRadians, "opening-angle-radians"},
    {Hypothesis::SpotDirectionWorld, "spot-direction-world"},
    {Hypothesis::LightsIgnoreParent, "lights-ignore-parent"},
    {Hypothesis::NoAttenuation, "no-attenuation"},
    {Hypothesis::NoCel, "no-cel"},
    {Hypothesis::StaleMaterial, "stale-material"},
    {Hypothesis::StaleTexture, "stale-texture"},
    {Hypothesis::NoTexture, "no-texture"},
    {Hypothesis::Blinn, "blinn"},
}};

}  // namespace

std::vector<std::string> hypothesisNames() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : kNames) names.emplace_back(name);
  names.emplace_back(std::string(kCelLevelsPrefix) + "N");
  return names;
}

HypothesisSetting parseHypothesis(const std::string& name) {
  for (const auto& [kind, text] : kNames) {
    if (name == text) return {kind, 0};
  }
  const std::string prefix = kCelLevelsPrefix;
  if (name.rfind(prefix, 0) == 0) {
    int levels = 0;
    const char* begin = name.data() + prefix.size();
    const char* end = name.data() + name.size();
    const auto [last, ec] = std::from_chars(begin, end, levels);
    if (ec == std::errc() && last == end && begin != end && levels >= 1 && levels <= 256) {
      return {Hypothesis::CelLevels, levels};
    }
  }
  std::string list;
  for (const std::string& n : hypothesisNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("--hypothesis '" + name + "': unknown (one of " + list +
                              "; N in 1..256)");
}

std::string hypothesisName(const HypothesisSetting& setting) {
  if (setting.kind == Hypothesis::CelLevels) {
    return kCelLevelsPrefix + std::to_string(setting.celLevels);
  }
  for (const auto& [kind, text] : kNames) {
    if (kind == setting.kind) return text;
  }
  return "none";
}

}  // namespace truelight::rt
