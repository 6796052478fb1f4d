#include "truelight/raster_gl/fault.hpp"

#include <stdexcept>
#include <utility>

namespace truelight::raster_gl {

namespace {

const std::pair<FaultKind, const char*> kNames[] = {
    {FaultKind::GlassUnsorted, "glass-unsorted"},
    {FaultKind::NoOutlineStencil, "no-outline-stencil"},
    {FaultKind::NoNormalMatrix, "no-normal-matrix"},
    {FaultKind::LightsIgnoreParent, "lights-ignore-parent"},
    {FaultKind::SpotDirectionWorld, "spot-direction-world"},
    {FaultKind::OpeningAngleRadians, "opening-angle-radians"},
    {FaultKind::NoSpotCutoff, "no-spot-cutoff"},
    {FaultKind::NoCel, "no-cel"},
    {FaultKind::StaleMaterial, "stale-material"},
    {FaultKind::StaleTexture, "stale-texture"},
    {FaultKind::NoTexture, "no-texture"},
};

constexpr const char* kCelPrefix = "cel-levels-";

}  // namespace

std::vector<std::string> faultNames() {
  std::vector<std::string> names{"none"};
  for (const auto& [kind, name] : kNames) names.emplace_back(name);
  names.emplace_back(std::string(kCelPrefix) + "N");
  return names;
}

Fault parseFault(const std::string& name) {
  if (name.empty() || name == "none") return {};
  for (const auto& [kind, text] : kNames) {
    if (name == text) return {kind, 0};
  }
  const std::string prefix = kCelPrefix;
  if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size() &&
      name.size() <= prefix.size() + 3 &&
      name.find_first_not_of("0123456789", prefix.size()) == std::string::npos) {
    const int levels = std::stoi(name.substr(prefix.size()));
    if (levels >= 1) return {FaultKind::CelLevels, levels};
  }
  std::string list;
  for (const std::string& n : faultNames()) list += " " + n;
  throw std::invalid_argument("unknown fault '" + name + "' (faults:" + list + ")");
}

}  // namespace truelight::raster_gl
