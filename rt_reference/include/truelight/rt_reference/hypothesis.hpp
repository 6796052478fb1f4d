// Known mistakes the reference can render on purpose (`--hypothesis NAME`), so that a report can
// name the most likely cause of a difference. They live in the reference's C++ code around the
// shared lighting functions, never in the shared GLSL.
#pragma once

#include <string>
#include <vector>

namespace truelight::rt {

enum class Hypothesis {
  None,
  ObserverWorldPosition,  // "observer-world": O = normalize(-worldPos), spaces mixed
  NoNormalMatrix,         // "no-normal-matrix": normals through mat3(modelView)
  NormalizedPerVertex,  // "normalized-per-vertex": unit per vertex, interpolated, not renormalized
  Gouraud,              // "gouraud": lighting per vertex, interpolated; texture per fragment
  NoSpotCutoff,         // "no-spot-cutoff": every cone opened to 90 degrees
  OpeningAngleRadians,  // "opening-angle-radians": radians handed where degrees are expected
  SpotDirectionWorld,   // "spot-direction-world": spot directions left in world space
  LightsIgnoreParent,   // "lights-ignore-parent": spot position/direction used as world values
  NoAttenuation,        // "no-attenuation": no distance attenuation of the spots
  NoCel,                // "no-cel": no cel bands
  CelLevels,            // "cel-levels-N": N bands instead of the configured number
  StaleMaterial,        // "stale-material": each object gets the previous object's material
  StaleTexture,         // "stale-texture": each object gets the previous object's texture
  NoTexture,            // "no-texture": every texture read as white
  Blinn,                // "blinn": Blinn instead of Phong (a valid choice, not a fault)
};

struct HypothesisSetting {
  Hypothesis kind = Hypothesis::None;
  int celLevels = 0;  // CelLevels only
};

// The names `--hypothesis` takes ("none" included), "cel-levels-N" written with N.
std::vector<std::string> hypothesisNames();
// Throws std::invalid_argument naming the value and listing the names.
HypothesisSetting parseHypothesis(const std::string& name);
std::string hypothesisName(const HypothesisSetting& setting);

}  // namespace truelight::rt
