#include "truelight/scenes/scene_info.hpp"

#include <iomanip>
#include <sstream>

#include "truelight/scenes/world_transform.hpp"

namespace truelight::scenes {
namespace {

template <typename V>
std::string vectorText(const V& v) {
  std::ostringstream out;
  out << std::setprecision(6) << "[";
  for (int i = 0; i < V::length(); ++i) out << (i > 0 ? ", " : "") << v[i];
  out << "]";
  return out.str();
}

template <typename T>
std::string nameAt(const std::vector<T>& items, int index, const char* none) {
  return index == kNoIndex ? none : items.at(index).name;
}

void describeObjects(const Scene& scene, std::ostream& out) {
  std::size_t triangles = 0;
  std::size_t drawn = 0;
  out << "objects (" << scene.objects.size() << ", parents first):\n";
  for (const Object& object : scene.objects) {
    out << "  " << object.name << ": ";
    if (object.mesh == kNoIndex) {
      out << "group";
    } else {
      const Mesh& mesh = scene.meshes.at(object.mesh);
      out << "mesh " << mesh.name << " (" << mesh.triangleCount() << " triangles), material "
          << scene.materials.at(object.material).name << ", texture "
          << nameAt(scene.textures, object.texture, "(white)");
      if (object.visible) {
        triangles += mesh.triangleCount();
        ++drawn;
      }
    }
    if (object.parent != kNoIndex) out << ", parent " << scene.objects.at(object.parent).name;
    if (object.outlined) out << ", outlined";
    if (object.glass) out << ", glass";
    if (!object.visible) out << ", hidden";
    out << "\n";
  }
  out << "totals: " << scene.meshes.size() << " meshes, " << scene.materials.size()
      << " materials, " << drawn << " visible objects with meshes, " << triangles
      << " triangles drawn\n";
}

void describeTextures(const Scene& scene, std::ostream& out) {
  out << "textures (" << scene.textures.size() << "):\n";
  for (const Texture& texture : scene.textures) {
    const Sampler& s = texture.sampler;
    out << "  " << texture.name << ": " << texture.file.generic_string() << ", wrap "
        << (s.wrap == Wrap::Repeat ? "repeat" : "clamp") << ", filter "
        << (s.filter == Filter::Nearest ? "nearest" : "linear") << ", mipmaps "
        << (s.mipmaps ? "on" : "off") << ", lodBias " << s.lodBias;
    if (!texture.levels.empty()) {
      out << ", " << texture.levels[0].width << "x" << texture.levels[0].height << ", "
          << texture.levels.size() << " level(s)";
    }
    out << "\n";
  }
  for (const Cubemap& cubemap : scene.cubemaps) {
    out << "  cubemap " << cubemap.name << ": " << cubemap.faces[0].width << "x"
        << cubemap.faces[0].height << " faces\n";
  }
  out << "skybox: " << nameAt(scene.cubemaps, scene.skybox, "(none)") << "\n";
}

void describeLights(const Scene& scene, std::ostream& out) {
  const Lights& lights = scene.lights;
  out << "lights (world space):\n  globalAmbient " << vectorText(lights.globalAmbient) << "\n";
  if (lights.sun) {
    out << "  sun: direction " << vectorText(lights.sun->direction) << ", ambient "
        << vectorText(lights.sun->ambient) << ", diffuse " << vectorText(lights.sun->diffuse)
        << ", specular " << vectorText(lights.sun->specular) << "\n";
  } else {
    out << "  sun: off\n";
  }
  out << "  enabled spots: " << lights.spots.size() << "\n";
  for (const SpotLight& spot : lights.spots) {
    const WorldSpot world = worldSpot(scene, spot);
    out << "  spot " << spot.name << " (parent " << nameAt(scene.objects, spot.parent, "(world)")
        << "): position " << vectorText(world.position) << ", direction "
        << vectorText(world.direction) << ", exponent " << spot.exponent << ", opening "
        << spot.openingAngleDegrees << " deg, diffuse " << vectorText(spot.diffuse) << "\n";
  }
}

void describeCameras(const Scene& scene, std::ostream& out) {
  out << "cameras (" << scene.cameras.size() << ", the first is the default):\n";
  for (const Camera& camera : scene.cameras) {
    out << "  " << camera.name << ": position " << vectorText(camera.position) << ", yaw "
        << camera.yawDegrees << ", pitch " << camera.pitchDegrees << ", fovY " << camera.fovYDegrees
        << ", near " << camera.near << ", far " << camera.far << "\n";
  }
}

}  // namespace

std::string describeScene(const Scene& scene) {
  std::ostringstream out;
  out << "scene " << scene.name << " (" << scene.file.generic_string() << "), variant "
      << scene.variant;
  if (!scene.variants.empty()) {
    out << " (variants:";
    for (const std::string& name : scene.variants) out << " " << name;
    out << ")";
  }
  out << "\n";
  if (!scene.description.empty()) out << scene.description << "\n";
  describeObjects(scene, out);
  describeTextures(scene, out);
  describeLights(scene, out);
  describeCameras(scene, out);
  return out.str();
}

}  // namespace truelight::scenes
