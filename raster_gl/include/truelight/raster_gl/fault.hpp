// Deliberate mistakes the rasterizer can make on request (`truelight render --fault NAME`), for
// the mutant tests: each breaks one course requirement the comparison must catch. Where a
// mistake is one the reference can also render (rt_reference/hypothesis.hpp), it has the same
// name and the same meaning, so that a report's diagnosis can be checked against it. They are
// made on the C++ side (what is handed to the shaders), never in the shaders.
#pragma once

#include <string>
#include <vector>

namespace truelight::raster_gl {

enum class FaultKind {
  None,
  GlassUnsorted,        // "glass-unsorted": glass drawn in scene order (E5)
  NoOutlineStencil,     // "no-outline-stencil": outlines drawn without the stencil test (E6)
  NoNormalMatrix,       // "no-normal-matrix": normals through mat3(modelView) (E10)
  LightsIgnoreParent,   // "lights-ignore-parent": spot position/direction used as world (E16)
  SpotDirectionWorld,   // "spot-direction-world": the shader's view-space spot direction is
                        //   the world one (handed through inverse(mat3(view)))
  OpeningAngleRadians,  // "opening-angle-radians": radians handed where degrees are expected
  NoSpotCutoff,         // "no-spot-cutoff": every cone opened to 90 degrees
  NoCel,                // "no-cel": no cel bands
  CelLevels,            // "cel-levels-N": N bands
  StaleMaterial,        // "stale-material": each object gets the previous object's material
  StaleTexture,         // "stale-texture": each object gets the previous object's texture
  NoTexture,            // "no-texture": every texture white
};

struct Fault {
  FaultKind kind = FaultKind::None;
  int celLevels = 0;  // CelLevels only
};

// The names --fault takes, "cel-levels-N" written with N; "" and "none" are no fault.
std::vector<std::string> faultNames();
// Throws std::invalid_argument naming the value and listing the names.
Fault parseFault(const std::string& name);

}  // namespace truelight::raster_gl
