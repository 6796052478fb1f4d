#include "scene_commands.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "exit_codes.hpp"
#include "truelight/files/atomic_file.hpp"
#include "truelight/scenes/scene_info.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "truelight/scenes/world_transform.hpp"

namespace truelight::apps {

namespace {

struct SceneInfoOptions {
  std::string file;
  std::string variant = "default";
};

int runSceneInfo(const SceneInfoOptions& options) {
  const scenes::Scene scene = scenes::loadScene(options.file, options.variant);
  std::cout << scenes::describeScene(scene);
  return kExitSuccess;
}

struct ExportObjOptions {
  std::string file;
  std::string variant = "default";
  std::string out;
};

// Writes every visible mesh object's triangles in world space (positions only), one OBJ group
// per object: the geometry that Embree's own `viewer` loads for the ray-casting yardstick.
void writeWorldObj(const scenes::Scene& scene, std::ostream& out) {
  out << "# truelight scene export-obj: " << scene.name << " (variant " << scene.variant
      << "), world space\n";
  std::size_t base = 1;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
    const scenes::Object& object = scene.objects[i];
    if (object.mesh == scenes::kNoIndex || !object.visible) continue;
    const scenes::Mesh& mesh = scene.meshes[object.mesh];
    const glm::dmat4 world = scenes::worldFromObject(scene, i);
    out << "g " << object.name << "\n";
    for (const scenes::Vertex& v : mesh.vertices) {
      const glm::dvec4 p = world * glm::dvec4(glm::dvec3(v.position), 1.0);
      out << "v " << p.x << ' ' << p.y << ' ' << p.z << "\n";
    }
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      out << "f " << base + mesh.indices[t] << ' ' << base + mesh.indices[t + 1] << ' '
          << base + mesh.indices[t + 2] << "\n";
    }
    base += mesh.vertices.size();
  }
}

int runExportObj(const ExportObjOptions& options) {
  const scenes::Scene scene = scenes::loadScene(options.file, options.variant);
  std::ostringstream obj;
  obj.precision(9);
  writeWorldObj(scene, obj);
  files::writeFileAtomically(options.out, obj.str());
  return kExitSuccess;
}

}  // namespace

void addSceneCommands(CLI::App& app, std::function<int()>& run) {
  CLI::App* sceneGroup = app.add_subcommand("scene", "Inspect scene files");
  sceneGroup->require_subcommand(1);
  // Neither renders nor reads truelight's data: 0 or 2 only (inherited by info and export-obj).
  sceneGroup->footer(exitCodesFooter({kExitSuccess, kExitBadInput}));

  auto options = std::make_shared<SceneInfoOptions>();
  CLI::App* info = sceneGroup->add_subcommand(
      "info", "Print a scene's objects, triangle counts, world-space lights and cameras");
  info->add_option("FILE", options->file, "The scene file (JSON)")->required();
  info->add_option("--variant", options->variant, "The variant to apply (default, night, ...)")
      ->capture_default_str();
  info->callback([options, &run] { run = [options] { return runSceneInfo(*options); }; });

  auto exportOptions = std::make_shared<ExportObjOptions>();
  CLI::App* exportObj = sceneGroup->add_subcommand(
      "export-obj",
      "Write the scene's triangles in world space as an OBJ file (for Embree's viewer)");
  exportObj->add_option("FILE", exportOptions->file, "The scene file (JSON)")->required();
  exportObj->add_option("--variant", exportOptions->variant, "The variant to apply")
      ->capture_default_str();
  exportObj->add_option("--out", exportOptions->out, "The OBJ file to write")->required();
  exportObj->callback(
      [exportOptions, &run] { run = [exportOptions] { return runExportObj(*exportOptions); }; });
}

}  // namespace truelight::apps
