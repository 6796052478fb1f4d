#include "truelight/scenes/scene_loader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "json_document.hpp"
#include "truelight/scenes/input_file.hpp"
#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

using detail::joinNames;
using detail::Json;
using detail::Node;

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

// Names of one kind of definition (meshes, materials...) and their indices.
class NameTable {
 public:
  explicit NameTable(std::string kind) : kind_(std::move(kind)) {}

  void add(const std::string& name) {
    index_.emplace(name, static_cast<int>(names_.size()));
    names_.push_back(name);
  }
  // The index `reference` names; fails at `reference` when there is none.
  int resolve(const Node& reference) const {
    const std::string name = reference.string();
    const auto it = index_.find(name);
    if (it == index_.end()) {
      reference.fail("no " + kind_ + " named \"" + name + "\"; defined: " + joinNames(names_));
    }
    return it->second;
  }

 private:
  std::string kind_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> index_;
};

// The members of a name -> definition object, refusing empty names.
std::vector<std::pair<std::string, Node>> namedMembers(const Node& node) {
  auto members = node.members();
  for (const auto& [name, value] : members) {
    if (name.empty()) value.fail("a name must not be empty");
  }
  return members;
}

double positive(const Node& node) {
  const double value = node.number();
  if (!(value > 0.0)) node.fail("must be > 0 (got " + formatNumber(value) + ")");
  return value;
}

double inRange(const Node& node, double min, double max) {
  const double value = node.number();
  if (value < min || value > max) {
    node.fail("must be in [" + formatNumber(min) + ", " + formatNumber(max) + "] (got " +
              formatNumber(value) + ")");
  }
  return value;
}

// A colour component or grey level, >= 0 and at most kLargestColour: the shading multiplies a
// light's colour by a material's and sums 17 lights, which must stay finite in float (a larger
// value would also round to infinity in float before that).
constexpr double kLargestColour = 1e6;

float colourComponent(const Node& node) {
  const double value = node.number();
  if (value < 0.0) node.fail("colours must be >= 0 (got " + formatNumber(value) + ")");
  if (value > kLargestColour) {
    node.fail("colours must be <= " + formatNumber(kLargestColour) + " (got " +
              formatNumber(value) + "): their products in the lighting would overflow float");
  }
  return static_cast<float>(value);
}

// [r, g, b] or one number (grey).
glm::vec3 colour3(const Node& node) {
  if (node.isNumber()) return glm::vec3(colourComponent(node));
  if (!node.json().is_array() || node.size() != 3) {
    node.fail("expected a colour, [r, g, b] or one number (grey), got " +
              detail::describeValue(node.json()));
  }
  return {colourComponent(node.at(std::size_t{0})), colourComponent(node.at(1)),
          colourComponent(node.at(2))};
}

// [r, g, b, a] or one number (grey, alpha 1).
glm::vec4 colour4(const Node& node) {
  if (node.isNumber()) return glm::vec4(glm::vec3(colourComponent(node)), 1.0f);
  if (!node.json().is_array() || node.size() != 4) {
    node.fail("expected a colour, [r, g, b, a] or one number (grey), got " +
              detail::describeValue(node.json()));
  }
  return {colourComponent(node.at(std::size_t{0})), colourComponent(node.at(1)),
          colourComponent(node.at(2)), colourComponent(node.at(3))};
}

glm::vec3 colourOr(const Node& parent, std::string_view key, glm::vec3 fallback) {
  return parent.has(key) ? colour3(parent.at(key)) : fallback;
}

float numberOr(const Node& parent, std::string_view key, float fallback, double min, double max) {
  return parent.has(key) ? static_cast<float>(inRange(parent.at(key), min, max)) : fallback;
}

// A non-zero direction or axis, normalized in double. Dividing by the largest component first
// keeps tiny but non-zero vectors from underflowing to a zero length.
glm::dvec3 unitDirection(const Node& node, const char* what) {
  const glm::dvec3 v = node.dvec3();
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (largest == 0.0) node.fail(std::string(what) + " must be non-zero (got [0, 0, 0])");
  return glm::normalize(v / largest);
}

// A reader's own failure (which the fuzzers look for, and none is known): still reported at the
// key that names the file rather than as a bare library message.
std::string unexpected(const std::filesystem::path& file, const std::exception& error) {
  return file.string() + ": cannot be read (" + error.what() + ")";
}

std::filesystem::path resolvePath(const std::filesystem::path& folder, const Node& node) {
  const std::string text = node.string();
  if (text.empty()) node.fail("a file name must not be empty");
  return (folder / std::filesystem::path(text)).lexically_normal();
}

class SceneReader {
 public:
  SceneReader(std::filesystem::path folder, const LoadOptions& options, const Limits& limits)
      : folder_(std::move(folder)),
        options_(options),
        limits_(limits),
        meshBudget_(limits),
        textureBudget_(limits.textureBytes) {}

  void read(const Node& root, Scene& scene) {
    root.requireKeys({"format", "name", "meshes", "materials", "objects", "lights", "cameras"},
                     {"description", "textures", "cubemaps", "skybox", "variants"});
    const Node format = root.at("format");
    if (format.string() != kSceneFormat) {
      format.fail("unsupported format \"" + format.string() + "\"; expected \"" + kSceneFormat +
                  "\"");
    }
    scene.name = root.at("name").string();
    if (scene.name.empty()) root.at("name").fail("the scene's name must not be empty");
    scene.description = root.stringOr("description", "");
    if (root.has("textures")) readTextures(root.at("textures"), scene);
    if (root.has("cubemaps")) readCubemaps(root.at("cubemaps"), scene);
    readMaterials(root.at("materials"), scene);
    readMeshes(root.at("meshes"), scene);
    readObjects(root.at("objects"), scene);
    readLights(root.at("lights"), scene);
    if (root.has("skybox") && !root.at("skybox").isNull()) {
      scene.skybox = cubemaps_.resolve(root.at("skybox"));
    }
    readCameras(root.at("cameras"), scene);
  }

 private:
  void readTextures(const Node& node, Scene& scene) {
    for (const auto& [name, def] : namedMembers(node)) {
      def.requireKeys({"file"}, {"wrap", "filter", "mipmaps", "lodBias"});
      Texture texture;
      texture.name = name;
      texture.file = resolvePath(folder_, def.at("file"));
      texture.sampler.wrap = readEnum(
          def, "wrap", {{"repeat", Wrap::Repeat}, {"clamp", Wrap::ClampToEdge}}, Wrap::ClampToEdge);
      texture.sampler.filter =
          readEnum(def, "filter", {{"nearest", Filter::Nearest}, {"linear", Filter::Linear}},
                   Filter::Linear);
      texture.sampler.mipmaps = def.booleanOr("mipmaps", false);
      texture.sampler.lodBias = numberOr(def, "lodBias", 0.0f, -16.0, 16.0);
      if (options_.loadImages) {
        try {
          Image image = loadImage(texture.file, textureBudget_, texture.sampler.mipmaps,
                                  limits_.assetFileBytes);
          if (texture.sampler.mipmaps) {
            texture.levels = buildMipChain(std::move(image));
          } else {
            texture.levels.push_back(std::move(image));  // not {image}: that would copy it
          }
        } catch (const AssetError& error) {
          def.at("file").fail(error.what());
        } catch (const std::exception& error) {
          def.at("file").fail(unexpected(texture.file, error));
        }
      }
      textures_.add(name);
      scene.textures.push_back(std::move(texture));
    }
  }

  template <typename E>
  static E readEnum(const Node& def, std::string_view key,
                    std::initializer_list<std::pair<std::string_view, E>> values, E fallback) {
    if (!def.has(key)) return fallback;
    const Node node = def.at(key);
    const std::string text = node.string();
    std::vector<std::string> allowed;
    for (const auto& [name, value] : values) {
      if (name == text) return value;
      allowed.emplace_back("\"" + std::string(name) + "\"");
    }
    node.fail("unknown value \"" + text + "\"; allowed: " + joinNames(allowed));
  }

  void readCubemaps(const Node& node, Scene& scene) {
    static constexpr std::array<std::string_view, 6> kFaces = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (const auto& [name, def] : namedMembers(node)) {
      def.requireKeys({"faces"}, {});
      const Node faces = def.at("faces");
      faces.requireKeys({"+x", "-x", "+y", "-y", "+z", "-z"}, {});
      std::array<std::filesystem::path, 6> files;
      for (std::size_t i = 0; i < kFaces.size(); ++i) {
        files[i] = resolvePath(folder_, faces.at(kFaces[i]));
      }
      Cubemap cubemap;
      cubemap.name = name;
      if (options_.loadImages) {
        try {
          cubemap.faces = loadCubemapFaces(files, textureBudget_, limits_.assetFileBytes);
        } catch (const AssetError& error) {
          faces.fail(error.what());
        } catch (const std::exception& error) {
          faces.fail(unexpected(files[0].parent_path(), error));
        }
      }
      cubemaps_.add(name);
      scene.cubemaps.push_back(std::move(cubemap));
    }
  }

  void readMaterials(const Node& node, Scene& scene) {
    for (const auto& [name, def] : namedMembers(node)) {
      def.requireKeys({}, {"emission", "ambient", "diffuse", "specular", "shininess"});
      Material material;
      material.name = name;
      material.emission = colourOr(def, "emission", material.emission);
      material.ambient = colourOr(def, "ambient", material.ambient);
      material.diffuse = colourOr(def, "diffuse", material.diffuse);
      material.specular = colourOr(def, "specular", material.specular);
      if (def.has("shininess")) {
        const Node shininess = def.at("shininess");
        const double value = shininess.number();
        if (!(value > 0.0) || value > 10000.0) {
          shininess.fail("shininess must be in (0, 10000] (got " + formatNumber(value) + ")");
        }
        material.shininess = static_cast<float>(value);
      }
      materials_.add(name);
      scene.materials.push_back(std::move(material));
    }
  }

  void readMeshes(const Node& node, Scene& scene) {
    for (const auto& [name, def] : namedMembers(node)) {
      def.requireObject();
      const bool isPrimitive = def.has("primitive");
      const bool isFile = def.has("file");
      if (isPrimitive == isFile) {
        def.fail(std::string("a mesh needs exactly one of \"primitive\" or \"file\", got ") +
                 (isFile ? "both" : "neither"));
      }
      Mesh mesh;
      if (isFile) {
        def.requireKeys({"file"}, {});
        const std::filesystem::path file = resolvePath(folder_, def.at("file"));
        if (options_.loadMeshFiles) {
          try {
            mesh = importMesh(file, meshBudget_, limits_.assetFileBytes);
          } catch (const AssetError& error) {
            def.at("file").fail(error.what());
          } catch (const std::exception& error) {
            def.at("file").fail(unexpected(file, error));
          }
        }
      } else {
        mesh = readPrimitive(def);
      }
      mesh.name = name;
      meshes_.add(name);
      scene.meshes.push_back(std::move(mesh));
    }
  }

  // Refuses a primitive that would take the scene's meshes past their limits.
  void reserveVertices(const Node& def, MeshCounts counts) {
    try {
      meshBudget_.take(counts.vertices, counts.triangles, "this primitive");
    } catch (const AssetError& error) {
      def.fail(error.what());
    }
  }

  Mesh readPrimitive(const Node& def) {
    const Node primitive = def.at("primitive");
    const std::string kind = primitive.string();
    const auto color = [&] {
      return def.has("color") ? colour4(def.at("color")) : glm::vec4(1.0f);
    };
    const auto count = [&](std::string_view key, int fallback, int min) {
      return def.integerOr(key, fallback, min, kMaxCount);
    };
    const auto radius = [&] { return static_cast<float>(positive(def.at("radius"))); };
    const auto height = [&] { return static_cast<float>(positive(def.at("height"))); };
    if (kind == "plane") {
      def.requireKeys({"primitive", "size"}, {"uvRepeat", "subdivisions", "color"});
      const glm::vec2 size = positiveVec2(def.at("size"));
      const glm::vec2 uvRepeat =
          def.has("uvRepeat") ? positiveVec2(def.at("uvRepeat")) : glm::vec2(1.0f);
      const glm::ivec2 subdivisions =
          def.has("subdivisions") ? def.at("subdivisions").ivec2(1, kMaxCount) : glm::ivec2(1);
      reserveVertices(def, planeCounts(subdivisions));
      return makePlane(size, uvRepeat, subdivisions, color());
    }
    if (kind == "box") {
      def.requireKeys({"primitive", "size"}, {"subdivisions", "color"});
      const glm::dvec3 size = def.at("size").dvec3();
      for (std::size_t i = 0; i < 3; ++i) positive(def.at("size").at(i));
      const int subdivisions = count("subdivisions", 1, 1);
      reserveVertices(def, boxCounts(subdivisions));
      return makeBox(glm::vec3(size), subdivisions, color());
    }
    if (kind == "cylinder") {
      def.requireKeys({"primitive", "radius", "height"}, {"segments", "caps", "color"});
      const float r = radius();
      const float h = height();
      const int segments = count("segments", 24, 3);
      const bool caps = def.booleanOr("caps", true);
      reserveVertices(def, cylinderCounts(segments, caps));
      return makeCylinder(r, h, segments, caps, color());
    }
    if (kind == "cone") {
      def.requireKeys({"primitive", "radius", "height"}, {"segments", "cap", "color"});
      const float r = radius();
      const float h = height();
      const int segments = count("segments", 24, 3);
      const bool cap = def.booleanOr("cap", true);
      reserveVertices(def, coneCounts(segments, cap));
      return makeCone(r, h, segments, cap, color());
    }
    if (kind == "sphere") {
      def.requireKeys({"primitive", "radius"}, {"segments", "rings", "color"});
      const float r = radius();
      const int segments = count("segments", 24, 3);
      const int rings = count("rings", 12, 2);
      reserveVertices(def, sphereCounts(segments, rings));
      return makeSphere(r, segments, rings, color());
    }
    primitive.fail("unknown primitive \"" + kind +
                   "\"; allowed: \"plane\", \"box\", \"cylinder\", \"cone\", \"sphere\"");
  }

  static glm::vec2 positiveVec2(const Node& node) {
    const glm::vec2 value = node.vec2();
    positive(node.at(std::size_t{0}));
    positive(node.at(1));
    return value;
  }

  // An object as written, before parents are ordered.
  struct PendingObject {
    Object object;
    std::string parentName;
    bool hasParent = false;
    int parent = kNoIndex;  // index in file order
    Node parentNode;        // the object itself while it has no parent
  };

  void readObjects(const Node& node, Scene& scene) {
    std::vector<PendingObject> pending;
    std::unordered_map<std::string, int> fileIndex;
    std::vector<std::string> names;
    for (const auto& [name, def] : namedMembers(node)) {
      def.requireKeys({}, {"mesh", "material", "texture", "transform", "parent", "outlined",
                           "glass", "visible"});
      Object object;
      object.name = name;
      if (def.has("mesh")) {
        object.mesh = meshes_.resolve(def.at("mesh"));
        if (!def.has("material")) {
          Node(def.json(), def.pointer() + "/material", def.location())
              .fail("missing required key \"material\" (an object with a mesh needs one)");
        }
        object.material = materials_.resolve(def.at("material"));
        if (def.has("texture")) object.texture = textures_.resolve(def.at("texture"));
      } else {
        for (const std::string_view key : {"material", "texture"}) {
          if (def.has(key)) {
            def.at(key).fail("a group node (an object without \"mesh\") cannot have a " +
                             std::string(key));
          }
        }
      }
      if (def.has("transform")) object.transform = readTransform(def.at("transform"));
      object.outlined = def.booleanOr("outlined", false);
      object.glass = def.booleanOr("glass", false);
      object.visible = def.booleanOr("visible", true);
      PendingObject entry{std::move(object), {}, def.has("parent"), kNoIndex, def};
      if (entry.hasParent) {
        entry.parentNode = def.at("parent");
        entry.parentName = entry.parentNode.string();
      }
      fileIndex.emplace(name, static_cast<int>(pending.size()));
      names.push_back(name);
      pending.push_back(std::move(entry));
    }
    for (PendingObject& entry : pending) {
      if (!entry.hasParent) continue;
      const auto it = fileIndex.find(entry.parentName);
      if (it == fileIndex.end()) {
        entry.parentNode.fail("no object named \"" + entry.parentName +
                              "\"; defined: " + joinNames(names));
      }
      entry.parent = it->second;
    }
    refuseParentCycles(pending);
    placeParentsFirst(pending, scene);
  }

  static void refuseParentCycles(const std::vector<PendingObject>& pending) {
    enum class State { Unvisited, OnPath, Done };
    std::vector<State> state(pending.size(), State::Unvisited);
    for (std::size_t start = 0; start < pending.size(); ++start) {
      std::vector<int> path;
      int current = static_cast<int>(start);
      while (current != kNoIndex && state[current] == State::Unvisited) {
        state[current] = State::OnPath;
        path.push_back(current);
        current = pending[current].parent;
      }
      if (current != kNoIndex && state[current] == State::OnPath) {
        const auto first = std::find(path.begin(), path.end(), current);
        std::string cycle;
        for (auto it = first; it != path.end(); ++it) cycle += pending[*it].object.name + " -> ";
        cycle += pending[current].object.name;
        pending[current].parentNode.fail("parent cycle: " + cycle);
      }
      for (const int index : path) state[index] = State::Done;
    }
  }

  // File order, except that an object whose ancestors come later pulls them in just before it.
  static void placeParentsFirst(std::vector<PendingObject>& pending, Scene& scene) {
    std::vector<int> sceneIndex(pending.size(), kNoIndex);
    std::vector<int> order;
    order.reserve(pending.size());
    for (std::size_t i = 0; i < pending.size(); ++i) {
      std::vector<int> chain;
      for (int current = static_cast<int>(i);
           current != kNoIndex && sceneIndex[current] == kNoIndex;
           current = pending[current].parent) {
        chain.push_back(current);
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        sceneIndex[*it] = static_cast<int>(order.size());
        order.push_back(*it);
      }
    }
    for (const int index : order) {
      Object object = std::move(pending[index].object);
      object.parent =
          pending[index].parent == kNoIndex ? kNoIndex : sceneIndex[pending[index].parent];
      scene.objects.push_back(std::move(object));
    }
  }

  static std::vector<TransformStep> readTransform(const Node& node) {
    node.requireArray();
    std::vector<TransformStep> steps;
    for (std::size_t i = 0; i < node.size(); ++i) steps.push_back(readStep(node.at(i)));
    return steps;
  }

  static TransformStep readStep(const Node& node) {
    node.requireObject();
    if (node.size() != 1) {
      node.fail(
          "a transform step has exactly one key, \"scale\", \"rotate\" or \"translate\" "
          "(got " +
          std::to_string(node.size()) + ")");
    }
    node.requireKeys({}, {"scale", "rotate", "translate"});
    TransformStep step;
    if (node.has("scale")) {
      const Node scale = node.at("scale");
      step.kind = TransformStep::Kind::Scale;
      if (scale.isNumber()) {
        step.value = glm::dvec3(nonZeroScale(scale));
      } else {
        scale.dvec3();
        for (std::size_t i = 0; i < 3; ++i)
          step.value[static_cast<int>(i)] = nonZeroScale(scale.at(i));
      }
    } else if (node.has("rotate")) {
      const Node rotate = node.at("rotate");
      rotate.requireKeys({"axis", "degrees"}, {});
      step.kind = TransformStep::Kind::Rotate;
      step.value = unitDirection(rotate.at("axis"), "the rotation axis");
      step.degrees = rotate.at("degrees").number();
    } else {
      step.kind = TransformStep::Kind::Translate;
      step.value = node.at("translate").dvec3();
    }
    return step;
  }

  // Zero, or so small that it is zero as a normal float, would flatten the object.
  static double nonZeroScale(const Node& node) {
    const double value = node.number();
    if (std::abs(value) < static_cast<double>(std::numeric_limits<float>::min())) {
      node.fail("scale must be non-zero (got " + formatNumber(value) + ")");
    }
    return value;
  }

  void readLights(const Node& node, Scene& scene) {
    node.requireKeys({}, {"globalAmbient", "sun", "spots"});
    scene.lights.globalAmbient = colourOr(node, "globalAmbient", glm::vec3(0.0f));
    if (node.has("sun") && !node.at("sun").isNull()) {
      const Node sun = node.at("sun");
      sun.requireKeys({"direction"}, {"ambient", "diffuse", "specular"});
      DirectionalLight light;
      light.direction = glm::vec3(unitDirection(sun.at("direction"), "the sun's direction"));
      light.ambient = colourOr(sun, "ambient", light.ambient);
      light.diffuse = colourOr(sun, "diffuse", light.diffuse);
      light.specular = colourOr(sun, "specular", light.specular);
      scene.lights.sun = light;
    }
    if (!node.has("spots")) return;
    NameTable objects("object");
    for (const Object& object : scene.objects) objects.add(object.name);
    int enabled = 0;
    for (const auto& [name, def] : namedMembers(node.at("spots"))) {
      def.requireKeys({"position", "direction"}, {"parent", "ambient", "diffuse", "specular",
                                                  "exponent", "openingAngle", "enabled"});
      SpotLight spot;
      spot.name = name;
      if (def.has("parent")) spot.parent = objects.resolve(def.at("parent"));
      spot.position = glm::vec3(def.at("position").dvec3());
      spot.direction = glm::vec3(unitDirection(def.at("direction"), "a spot's direction"));
      spot.ambient = colourOr(def, "ambient", spot.ambient);
      spot.diffuse = colourOr(def, "diffuse", spot.diffuse);
      spot.specular = colourOr(def, "specular", spot.specular);
      spot.exponent = numberOr(def, "exponent", spot.exponent, 0.0, 128.0);
      if (def.has("openingAngle")) {
        const Node angle = def.at("openingAngle");
        const double degrees = angle.number();
        if (!(degrees > 0.0) || degrees > 90.0) {
          angle.fail("openingAngle must be in (0, 90] degrees (got " + formatNumber(degrees) + ")");
        }
        spot.openingAngleDegrees = static_cast<float>(degrees);
      }
      if (!def.booleanOr("enabled", true)) continue;
      if (++enabled > kMaxSpotLights) {
        def.fail("more than " + std::to_string(kMaxSpotLights) +
                 " enabled spotlights (this is number " + std::to_string(enabled) +
                 "); disable some with \"enabled\": false");
      }
      scene.lights.spots.push_back(std::move(spot));
    }
  }

  static void readCameras(const Node& node, Scene& scene) {
    const auto members = namedMembers(node);
    if (members.empty()) node.fail("at least one camera is required");
    for (const auto& [name, def] : members) {
      def.requireKeys({"position"}, {"yaw", "pitch", "fovY", "near", "far"});
      Camera camera;
      camera.name = name;
      camera.position = def.at("position").dvec3();
      if (def.has("yaw")) camera.yawDegrees = def.at("yaw").number();
      if (def.has("pitch")) camera.pitchDegrees = def.at("pitch").number();
      if (def.has("fovY")) {
        const Node fovY = def.at("fovY");
        camera.fovYDegrees = fovY.number();
        if (!(camera.fovYDegrees > 0.0) || !(camera.fovYDegrees < 180.0)) {
          fovY.fail("fovY must be in (0, 180) degrees (got " + formatNumber(camera.fovYDegrees) +
                    ")");
        }
      }
      if (def.has("near")) camera.near = def.at("near").number();
      if (def.has("far")) camera.far = def.at("far").number();
      const Node nearNode = def.has("near") ? def.at("near") : def;
      if (!(camera.near > 0.0)) {
        nearNode.fail("near must be > 0 (got " + formatNumber(camera.near) + ")");
      }
      if (!(camera.far > camera.near)) {
        (def.has("far") ? def.at("far") : nearNode)
            .fail("far must be greater than near (got near " + formatNumber(camera.near) +
                  ", far " + formatNumber(camera.far) + ")");
      }
      scene.cameras.push_back(std::move(camera));
    }
  }

  std::filesystem::path folder_;
  LoadOptions options_;
  Limits limits_;
  MeshBudget meshBudget_;
  TextureBudget textureBudget_;
  NameTable meshes_{"mesh"};
  NameTable materials_{"material"};
  NameTable textures_{"texture"};
  NameTable cubemaps_{"cubemap"};
};

// The variant names in file order; each must be an object (a merge patch).
std::vector<std::string> readVariantNames(const Json& document, const std::string& file) {
  std::vector<std::string> names;
  if (!document.contains("variants")) return names;
  const Node variants(document.at("variants"), "/variants", file);
  for (const auto& [name, patch] : variants.members()) {
    if (name == "default") patch.fail("\"default\" names the unpatched scene; choose another name");
    if (name.empty()) patch.fail("a variant's name must not be empty");
    if (!patch.json().is_object()) {
      patch.fail("a variant must be an object (a JSON merge patch), got " +
                 detail::describeValue(patch.json()));
    }
    names.push_back(name);
  }
  return names;
}

}  // namespace

Scene loadSceneFromString(const std::string& text, const std::filesystem::path& virtualPath,
                          const std::string& variant, const LoadOptions& options) {
  const std::string file = virtualPath.string();
  Json document = detail::parseJson(text, file);
  if (!document.is_object()) {
    throw SceneError(file, "",
                     "a scene must be a JSON object, got " + detail::describeValue(document));
  }
  Scene scene;
  scene.file = virtualPath;
  scene.variant = variant;
  scene.variants = readVariantNames(document, file);
  std::string location = file;
  if (variant != "default") {
    if (std::find(scene.variants.begin(), scene.variants.end(), variant) == scene.variants.end()) {
      std::vector<std::string> available{"default"};
      available.insert(available.end(), scene.variants.begin(), scene.variants.end());
      throw SceneError(file, "/variants",
                       "unknown variant \"" + variant + "\"; available: " + joinNames(available));
    }
    Json patch = std::move(document.at("variants").at(variant));
    document.erase("variants");
    location = file + " (variant " + variant + ")";
    if (patch.contains("variants")) {
      throw SceneError(location, "/variants", "a variant cannot define variants");
    }
    document.merge_patch(patch);
  } else {
    document.erase("variants");
  }
  if (!document.is_object()) {
    throw SceneError(location, "", "the patched scene is not a JSON object");
  }
  const Limits limits = options.limits ? *options.limits : limitsFromEnvironment();
  SceneReader(virtualPath.parent_path(), options, limits).read(Node(document, "", location), scene);
  return scene;
}

Scene loadScene(const std::filesystem::path& file, const std::string& variant,
                const LoadOptions& options) {
  LoadOptions resolved = options;
  if (!resolved.limits) resolved.limits = limitsFromEnvironment();
  std::string text;
  try {
    text = readInputFile(file,
                         {"scene", resolved.limits->sceneFileBytes, "TRUELIGHT_MAX_SCENE_BYTES"});
  } catch (const InputFileError& error) {
    throw SceneError(file.string(), "", error.problem());
  }
  return loadSceneFromString(text, file, variant, resolved);
}

}  // namespace truelight::scenes
