// The scene's Material as the shared shading code's std140 Material: the same definition (the
// course's TP2 Material), in the layout both renderers hand to the lighting functions.
#pragma once

#include "truelight/scenes/scene.hpp"
#include "truelight/shading/uniforms.hpp"

namespace truelight::scenes {

inline shading::Material toShadingMaterial(const Material& m) {
  shading::Material out{};
  out.emission = m.emission;
  out.ambient = m.ambient;
  out.diffuse = m.diffuse;
  out.specular = m.specular;
  out.shininess = m.shininess;
  return out;
}

}  // namespace truelight::scenes
