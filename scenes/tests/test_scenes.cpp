#include "test_scenes.hpp"

namespace truelight::scenes::test_scenes {

nlohmann::ordered_json baseScene() {
  return nlohmann::ordered_json::parse(R"json({
  "format": "truelight-scene/1",
  "name": "test",
  "description": "A small scene for the loader's tests.",
  "meshes": {
    "ground": {"primitive": "plane", "size": [10, 10], "uvRepeat": [4, 4]},
    "crate": {"primitive": "box", "size": [1, 1, 1]},
    "pole": {"primitive": "cylinder", "radius": 0.1, "height": 3},
    "ball": {"primitive": "sphere", "radius": 0.5, "color": [1, 0, 0, 1]}
  },
  "textures": {"grass": {"file": "grass.png", "wrap": "repeat", "mipmaps": true}},
  "cubemaps": {
    "sky": {"faces": {"+x": "px.png", "-x": "nx.png", "+y": "py.png", "-y": "ny.png",
                      "+z": "pz.png", "-z": "nz.png"}}
  },
  "materials": {"matte": {"specular": 0}, "shiny": {"diffuse": [0.5, 0.6, 0.7], "shininess": 100}},
  "objects": {
    "ground": {"mesh": "ground", "material": "matte", "texture": "grass"},
    "lamp": {"mesh": "pole", "material": "shiny", "transform": [{"translate": [2, 0, 0]}]},
    "crate": {"mesh": "crate", "material": "shiny", "parent": "lamp", "outlined": true,
              "transform": [{"scale": 0.5}, {"rotate": {"axis": [0, 2, 0], "degrees": 90}}]}
  },
  "lights": {
    "globalAmbient": 0.05,
    "sun": {"direction": [0, -2, 0], "ambient": 0.2, "diffuse": 1, "specular": 0.5},
    "spots": {
      "lampSpot": {"parent": "lamp", "position": [0, 3, 0], "direction": [0, -1, 0],
                   "exponent": 6, "openingAngle": 60, "diffuse": 0.8}
    }
  },
  "skybox": "sky",
  "cameras": {
    "main": {"position": [0, 2, 6], "yaw": 0, "pitch": -10, "fovY": 70, "near": 0.1, "far": 100},
    "top": {"position": [0, 20, 0], "pitch": -90}
  },
  "variants": {
    "night": {"lights": {"sun": null}, "materials": {"shiny": {"diffuse": [1, 0, 0]}}}
  }
})json");
}

std::string patchedScene(const std::string& mergePatch) {
  nlohmann::ordered_json scene = baseScene();
  scene.merge_patch(nlohmann::ordered_json::parse(mergePatch));
  return scene.dump(2);
}

Scene loadText(const std::string& text, const std::string& variant) {
  LoadOptions options;
  options.loadImages = false;
  options.loadMeshFiles = false;
  return loadSceneFromString(text, kTestFile, variant, options);
}

std::string loadError(const std::string& text, const std::string& variant) {
  try {
    loadText(text, variant);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "";
}

}  // namespace truelight::scenes::test_scenes
