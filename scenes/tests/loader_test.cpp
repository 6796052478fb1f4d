// The scene loader: a valid scene, variants, parent ordering and every validation rule of
// docs/SCENE_FORMAT.md, each checked for the file, the JSON pointer and the problem.
#include <gtest/gtest.h>

#include <string>

#include "test_scenes.hpp"
#include "truelight/scenes/scene_loader.hpp"

namespace truelight::scenes {
namespace {

using test_scenes::baseScene;
using test_scenes::kTestFile;
using test_scenes::loadError;
using test_scenes::loadText;
using test_scenes::patchedScene;

TEST(SceneLoader, ValidSceneLoadsWithItsCountsAndValues) {
  const Scene scene = loadText(baseScene().dump());
  EXPECT_EQ(scene.name, "test");
  EXPECT_EQ(scene.variant, "default");
  EXPECT_EQ(scene.variants, std::vector<std::string>{"night"});
  ASSERT_EQ(scene.meshes.size(), 4u);
  EXPECT_EQ(scene.meshes[0].name, "ground");
  EXPECT_EQ(scene.meshes[1].triangleCount(), 12u);
  EXPECT_EQ(scene.meshes[3].vertices[0].color, glm::vec4(1, 0, 0, 1));
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.textures[0].file, std::filesystem::path("scenes/test/grass.png"));
  EXPECT_EQ(scene.textures[0].sampler.wrap, Wrap::Repeat);
  EXPECT_EQ(scene.textures[0].sampler.filter, Filter::Linear);
  EXPECT_TRUE(scene.textures[0].sampler.mipmaps);
  EXPECT_TRUE(scene.textures[0].levels.empty());  // images not loaded
  ASSERT_EQ(scene.cubemaps.size(), 1u);
  EXPECT_EQ(scene.skybox, 0);
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[0].specular, glm::vec3(0.0f));
  EXPECT_EQ(scene.materials[0].ambient, glm::vec3(1.0f));  // the course's default
  EXPECT_EQ(scene.materials[0].shininess, 10.0f);
  EXPECT_EQ(scene.materials[1].diffuse, glm::vec3(0.5f, 0.6f, 0.7f));
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].texture, 0);
  EXPECT_EQ(scene.objects[1].texture, kNoIndex);
  EXPECT_EQ(scene.objects[2].parent, 1);
  EXPECT_TRUE(scene.objects[2].outlined);
  ASSERT_EQ(scene.objects[2].transform.size(), 2u);
  EXPECT_EQ(scene.objects[2].transform[0].value, glm::dvec3(0.5));
  EXPECT_EQ(scene.objects[2].transform[1].value, glm::dvec3(0, 1, 0));  // normalized
  EXPECT_EQ(scene.objects[2].transform[1].degrees, 90.0);
  EXPECT_EQ(scene.lights.globalAmbient, glm::vec3(0.05f));
  ASSERT_TRUE(scene.lights.sun.has_value());
  EXPECT_EQ(scene.lights.sun->direction, glm::vec3(0, -1, 0));
  ASSERT_EQ(scene.lights.spots.size(), 1u);
  EXPECT_EQ(scene.lights.spots[0].parent, 1);
  EXPECT_EQ(scene.lights.spots[0].openingAngleDegrees, 60.0f);
  ASSERT_EQ(scene.cameras.size(), 2u);
  EXPECT_EQ(scene.findCamera("top"), 1);
  EXPECT_EQ(scene.findCamera("nope"), kNoIndex);
  EXPECT_EQ(scene.findObject("crate"), 2);
  EXPECT_EQ(scene.cameras[1].fovYDegrees, 70.0);  // default
  EXPECT_EQ(scene.cameras[1].pitchDegrees, -90.0);
}

TEST(SceneLoader, VariantPatchesBeforeValidation) {
  const Scene night = loadText(baseScene().dump(), "night");
  EXPECT_EQ(night.variant, "night");
  EXPECT_FALSE(night.lights.sun.has_value());
  EXPECT_EQ(night.materials[1].diffuse, glm::vec3(1, 0, 0));
  EXPECT_EQ(night.materials[1].shininess, 100.0f);  // untouched by the patch
}

TEST(SceneLoader, VariantCanAddAndRemoveObjects) {
  // Built by hand: merging a patch that holds null into the scene would drop the null.
  nlohmann::ordered_json scene = baseScene();
  scene["variants"]["bare"] = nlohmann::ordered_json::parse(
      R"({"objects": {"ground": null, "extra": {"mesh": "ball", "material": "matte"}}})");
  const Scene bare = loadText(scene.dump(), "bare");
  ASSERT_EQ(bare.objects.size(), 3u);
  EXPECT_EQ(bare.findObject("ground"), kNoIndex);
  EXPECT_EQ(bare.objects.back().name, "extra");
}

TEST(SceneLoader, BadVariantPatchNamesTheVariant) {
  const std::string text =
      patchedScene(R"({"variants": {"broken": {"materials": {"shiny": {"shininess": 0}}}}})");
  EXPECT_NO_THROW(loadText(text));
  const std::string message = loadError(text, "broken");
  EXPECT_TRUE(message.starts_with(std::string(kTestFile) +
                                  " (variant broken): /materials/shiny/shininess: "))
      << message;
  EXPECT_NE(message.find("(0, 10000]"), std::string::npos) << message;
}

TEST(SceneLoader, UnknownVariantListsTheAvailableOnes) {
  const std::string message = loadError(baseScene().dump(), "dusk");
  EXPECT_EQ(message, std::string(kTestFile) +
                         ": /variants: unknown variant \"dusk\"; available: default, night");
}

TEST(SceneLoader, ParentsComeBeforeChildren) {
  // File order: c (child of b), a, b (child of a), d. Expected: a, b, c, d (c pulls in its
  // ancestors, outermost first), and the spot on b follows b.
  const std::string text = patchedScene(R"({
    "objects": null})");
  nlohmann::ordered_json scene = nlohmann::ordered_json::parse(text);
  scene["objects"] = nlohmann::ordered_json::parse(R"({
    "c": {"parent": "b"}, "a": {}, "b": {"parent": "a"}, "d": {"mesh": "ball", "material": "matte"}
  })");
  scene["lights"]["spots"]["lampSpot"]["parent"] = "b";
  const Scene loaded = loadText(scene.dump());
  ASSERT_EQ(loaded.objects.size(), 4u);
  EXPECT_EQ(loaded.objects[0].name, "a");
  EXPECT_EQ(loaded.objects[1].name, "b");
  EXPECT_EQ(loaded.objects[2].name, "c");
  EXPECT_EQ(loaded.objects[3].name, "d");
  EXPECT_EQ(loaded.objects[0].parent, kNoIndex);
  EXPECT_EQ(loaded.objects[1].parent, 0);
  EXPECT_EQ(loaded.objects[2].parent, 1);
  EXPECT_EQ(loaded.lights.spots[0].parent, 1);
  EXPECT_EQ(loaded.objects[0].mesh, kNoIndex);  // group nodes
}

TEST(SceneLoader, DisabledSpotsAreValidatedButDropped) {
  const Scene scene = loadText(patchedScene(R"({"lights": {"spots": {"off": {
      "position": [0, 1, 0], "direction": [0, -1, 0], "enabled": false}}}})"));
  ASSERT_EQ(scene.lights.spots.size(), 1u);
  EXPECT_EQ(scene.lights.spots[0].name, "lampSpot");
}

TEST(SceneLoader, SixteenSpotsAreAllowedAndDisabledOnesDoNotCount) {
  nlohmann::ordered_json scene = baseScene();
  for (int i = 0; i < 16; ++i) {
    scene["lights"]["spots"]["s" + std::to_string(i)] = {
        {"position", {0, 1, 0}}, {"direction", {0, -1, 0}}, {"enabled", i != 0}};
  }
  EXPECT_EQ(loadText(scene.dump()).lights.spots.size(), 16u);
  scene["lights"]["spots"]["s0"]["enabled"] = true;
  const std::string message = loadError(scene.dump());
  EXPECT_TRUE(message.starts_with(std::string(kTestFile) + ": /lights/spots/s15: more than 16"))
      << message;
}

TEST(SceneLoader, ColoursMayBeOneGreyNumber) {
  const Scene scene = loadText(patchedScene(R"({"materials": {"matte": {"diffuse": 0.25}},
      "meshes": {"ball": {"color": 0.5}}})"));
  EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0.25f));
  EXPECT_EQ(scene.meshes[3].vertices[0].color, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
}

TEST(SceneLoader, SkyboxMayBeNull) {
  EXPECT_EQ(loadText(patchedScene(R"({"skybox": null})")).skybox, kNoIndex);
}

TEST(SceneLoader, SyntaxErrorsGiveLineAndColumn) {
  const std::string message = loadError("{\n  \"format\": \"truelight-scene/1\",\n  \"name\": }");
  EXPECT_TRUE(message.starts_with(std::string(kTestFile) + ":3:11: ")) << message;
  EXPECT_NE(message.find("syntax error"), std::string::npos) << message;
}

TEST(SceneLoader, OverflowingNumbersAreRefusedWithTheirPlace) {
  std::string text = baseScene().dump(2);
  const std::string from = "\"shininess\": 100";
  text.replace(text.find(from), from.size(), "\"shininess\": 1e999");
  const std::string message = loadError(text);
  EXPECT_NE(message.find(std::string(kTestFile) + ":"), std::string::npos) << message;
  EXPECT_NE(message.find(": /materials/shiny/shininess: number overflow parsing '1e999'"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("finite"), std::string::npos) << message;
}

TEST(SceneLoader, DuplicateKeysAreRefused) {
  std::string text = baseScene().dump(2);
  const std::string from = "\"specular\": 0";
  text.replace(text.find(from), from.size(), "\"specular\": 0, \"specular\": 1");
  EXPECT_EQ(loadError(text), std::string(kTestFile) +
                                 ": /materials/matte/specular: duplicate key \"specular\" (JSON "
                                 "keeps only one: remove or rename one)");
  EXPECT_NE(loadError(R"({"name": "a", "name": "b"})").find(": /name: duplicate key"),
            std::string::npos);
}

TEST(SceneLoader, DeepNestingIsRefused) {
  const std::string text = "{\"variants\": " + std::string(100, '[') + std::string(100, ']') + "}";
  const std::string message = loadError(text);
  EXPECT_NE(message.find("nested deeper than 64"), std::string::npos) << message;
}

TEST(SceneLoader, MissingFileIsAnError) {
  try {
    loadScene("no/such/scene.json");
    FAIL() << "expected a SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(std::string(error.what()), "no/such/scene.json: no such scene file");
  }
}

TEST(SceneLoader, ErrorCarriesItsParts) {
  try {
    loadText(patchedScene(R"({"cameras": {"main": {"fovY": 180}}})"));
    FAIL() << "expected a SceneError";
  } catch (const SceneError& error) {
    EXPECT_EQ(error.location(), kTestFile);
    EXPECT_EQ(error.pointer(), "/cameras/main/fovY");
    EXPECT_EQ(error.problem(), "fovY must be in (0, 180) degrees (got 180)");
  }
}

// One rule: a merge patch onto baseScene() and what the error must say.
struct RuleCase {
  const char* name;
  const char* patch;
  const char* pointer;
  const char* problem;  // a part of the problem text
};

void PrintTo(const RuleCase& rule, std::ostream* out) {
  *out << rule.name;
}

class ValidationRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ValidationRule, ReportsFilePointerAndProblem) {
  const RuleCase& rule = GetParam();
  const std::string message = loadError(patchedScene(rule.patch));
  const std::string prefix = std::string(kTestFile) + ": " + rule.pointer + ": ";
  EXPECT_TRUE(message.starts_with(prefix)) << "expected prefix: " << prefix << "\ngot: " << message;
  EXPECT_NE(message.find(rule.problem), std::string::npos)
      << "expected problem: " << rule.problem << "\ngot: " << message;
}

const RuleCase kRules[] = {
    // Unknown keys, naming the key and the allowed ones.
    {"UnknownTopLevelKey", R"({"colour": 1})", "/colour",
     "unknown key \"colour\"; allowed: format, name, meshes, materials"},
    {"UnknownObjectKey", R"({"objects": {"crate": {"colour": 1}}})", "/objects/crate/colour",
     "unknown key \"colour\"; allowed: mesh, material, texture, transform, parent, outlined, "
     "glass, visible"},
    {"UnknownMaterialKey", R"({"materials": {"matte": {"shine": 1}}})", "/materials/matte/shine",
     "unknown key \"shine\""},
    {"UnknownPrimitiveKey", R"({"meshes": {"crate": {"radius": 1}}})", "/meshes/crate/radius",
     "allowed: primitive, size, subdivisions, color"},
    {"UnknownTextureKey", R"({"textures": {"grass": {"wrapS": "repeat"}}})",
     "/textures/grass/wrapS", "unknown key"},
    {"UnknownSunKey", R"({"lights": {"sun": {"colour": 1}}})", "/lights/sun/colour", "unknown key"},
    {"UnknownSpotKey", R"({"lights": {"spots": {"lampSpot": {"cutoff": 1}}}})",
     "/lights/spots/lampSpot/cutoff", "unknown key"},
    {"UnknownLightsKey", R"({"lights": {"point": {}}})", "/lights/point",
     "allowed: globalAmbient, sun, spots"},
    {"UnknownCameraKey", R"({"cameras": {"main": {"roll": 1}}})", "/cameras/main/roll",
     "unknown key"},
    {"UnknownCubemapFace", R"({"cubemaps": {"sky": {"faces": {"+w": "a.png"}}}})",
     "/cubemaps/sky/faces/+w", "unknown key"},
    {"UnknownRotateKey",
     R"({"objects": {"crate": {"transform": [{"rotate": {"axis": [0, 1, 0], "angle": 1}}]}}})",
     "/objects/crate/transform/0/rotate/angle", "unknown key \"angle\""},
    {"UnknownTransformStep", R"({"objects": {"crate": {"transform": [{"shear": 1}]}}})",
     "/objects/crate/transform/0/shear", "allowed: scale, rotate, translate"},
    {"TransformStepWithTwoKeys",
     R"({"objects": {"crate": {"transform": [{"scale": 1, "translate": [0, 0, 0]}]}}})",
     "/objects/crate/transform/0", "exactly one key"},
    // Missing required keys.
    {"MissingFormat", R"({"format": null})", "/format", "missing required key \"format\""},
    {"MissingName", R"({"name": null})", "/name", "missing required key"},
    {"MissingMeshes", R"({"meshes": null})", "/meshes", "missing required key"},
    {"MissingMaterials", R"({"materials": null})", "/materials", "missing required key"},
    {"MissingObjects", R"({"objects": null})", "/objects", "missing required key"},
    {"MissingLights", R"({"lights": null})", "/lights", "missing required key"},
    {"MissingCameras", R"({"cameras": null})", "/cameras", "missing required key"},
    {"MissingMaterialOnMeshObject", R"({"objects": {"crate": {"material": null}}})",
     "/objects/crate/material", "missing required key \"material\""},
    {"MissingPlaneSize", R"({"meshes": {"ground": {"size": null}}})", "/meshes/ground/size",
     "missing required key"},
    {"MissingSphereRadius", R"({"meshes": {"ball": {"radius": null}}})", "/meshes/ball/radius",
     "missing required key"},
    {"MissingTextureFile", R"({"textures": {"grass": {"file": null}}})", "/textures/grass/file",
     "missing required key"},
    {"MissingCubemapFace", R"({"cubemaps": {"sky": {"faces": {"-z": null}}}})",
     "/cubemaps/sky/faces/-z", "missing required key"},
    {"MissingSpotPosition", R"({"lights": {"spots": {"lampSpot": {"position": null}}}})",
     "/lights/spots/lampSpot/position", "missing required key"},
    {"MissingSunDirection", R"({"lights": {"sun": {"direction": null}}})", "/lights/sun/direction",
     "missing required key"},
    {"MissingCameraPosition", R"({"cameras": {"main": {"position": null}}})",
     "/cameras/main/position", "missing required key"},
    {"MissingRotateDegrees",
     R"({"objects": {"crate": {"transform": [{"rotate": {"axis": [0, 1, 0]}}]}}})",
     "/objects/crate/transform/0/rotate/degrees", "missing required key"},
    {"MeshWithNeitherPrimitiveNorFile", R"({"meshes": {"crate": {"primitive": null}}})",
     "/meshes/crate", "exactly one of \"primitive\" or \"file\", got neither"},
    {"MeshWithBothPrimitiveAndFile", R"({"meshes": {"crate": {"file": "a.ply"}}})", "/meshes/crate",
     "got both"},
    // Wrong types.
    {"FormatNotString", R"({"format": 1})", "/format", "expected a string, got 1"},
    {"WrongFormat", R"({"format": "truelight-scene/2"})", "/format", "unsupported format"},
    {"OutlinedNotBool", R"({"objects": {"crate": {"outlined": "yes"}}})", "/objects/crate/outlined",
     "expected true or false, got string \"yes\""},
    {"MeshesNotObject", R"({"meshes": [1]})", "/meshes", "expected an object, got array"},
    {"SizeWrongLength", R"({"meshes": {"crate": {"size": [1, 1]}}})", "/meshes/crate/size",
     "expected an array of 3 numbers"},
    {"SizeComponentNotNumber", R"({"meshes": {"crate": {"size": [1, "1", 1]}}})",
     "/meshes/crate/size/1", "expected a number, got string"},
    {"SegmentsNotInteger", R"({"meshes": {"pole": {"segments": 3.5}}})", "/meshes/pole/segments",
     "expected an integer"},
    {"TransformNotArray", R"({"objects": {"crate": {"transform": {}}}})",
     "/objects/crate/transform", "expected an array"},
    {"ColourWrongLength", R"({"materials": {"matte": {"diffuse": [1, 1]}}})",
     "/materials/matte/diffuse", "expected a colour"},
    {"VertexColourWrongLength", R"({"meshes": {"ball": {"color": [1, 1, 1]}}})",
     "/meshes/ball/color", "[r, g, b, a]"},
    {"WrapUnknown", R"({"textures": {"grass": {"wrap": "mirror"}}})", "/textures/grass/wrap",
     "unknown value \"mirror\"; allowed: \"repeat\", \"clamp\""},
    {"FilterUnknown", R"({"textures": {"grass": {"filter": "cubic"}}})", "/textures/grass/filter",
     "allowed: \"nearest\", \"linear\""},
    {"UnknownPrimitive", R"({"meshes": {"crate": {"primitive": "torus"}}})",
     "/meshes/crate/primitive", "unknown primitive \"torus\""},
    {"VariantNotObject", R"({"variants": {"night": 3}})", "/variants/night",
     "a variant must be an object"},
    {"VariantNamedDefault", R"({"variants": {"default": {}}})", "/variants/default",
     "\"default\" names the unpatched scene"},
    {"EmptyName", R"({"materials": {"": {}}})", "/materials/", "a name must not be empty"},
    {"EmptyFileName", R"({"textures": {"grass": {"file": ""}}})", "/textures/grass/file",
     "must not be empty"},
    // References to names that do not exist.
    {"UnknownMesh", R"({"objects": {"crate": {"mesh": "crates"}}})", "/objects/crate/mesh",
     "no mesh named \"crates\"; defined: ground, crate, pole, ball"},
    {"UnknownMaterial", R"({"objects": {"crate": {"material": "gold"}}})",
     "/objects/crate/material", "no material named \"gold\"; defined: matte, shiny"},
    {"UnknownTexture", R"({"objects": {"crate": {"texture": "wood"}}})", "/objects/crate/texture",
     "no texture named \"wood\"; defined: grass"},
    {"UnknownParent", R"({"objects": {"crate": {"parent": "lamp2"}}})", "/objects/crate/parent",
     "no object named \"lamp2\"; defined: ground, lamp, crate"},
    {"UnknownSpotParent", R"({"lights": {"spots": {"lampSpot": {"parent": "pole"}}}})",
     "/lights/spots/lampSpot/parent", "no object named \"pole\""},
    {"UnknownSkybox", R"({"skybox": "night"})", "/skybox", "no cubemap named \"night\""},
    {"MaterialOnGroupNode", R"({"objects": {"crate": {"mesh": null}}})", "/objects/crate/material",
     "a group node"},
    // Parent cycles.
    {"ParentCycle", R"({"objects": {"lamp": {"parent": "crate"}, "crate": {"parent": "lamp"}}})",
     "/objects/lamp/parent", "parent cycle: lamp -> crate -> lamp"},
    {"SelfParent", R"({"objects": {"ground": {"parent": "ground"}}})", "/objects/ground/parent",
     "parent cycle: ground -> ground"},
    // Numbers too large for a float (a JSON number cannot be NaN; 1e999 has its own test).
    {"NumberBeyondFloat", R"({"cameras": {"main": {"yaw": 1e300}}})", "/cameras/main/yaw",
     "numbers must fit a float"},
    // Impossible values.
    {"ZeroScale", R"({"objects": {"crate": {"transform": [{"scale": 0}]}}})",
     "/objects/crate/transform/0/scale", "scale must be non-zero (got 0)"},
    {"ZeroScaleComponent", R"({"objects": {"crate": {"transform": [{"scale": [4, 0, 1]}]}}})",
     "/objects/crate/transform/0/scale/1", "scale must be non-zero (got 0)"},
    {"DenormalScale", R"({"objects": {"crate": {"transform": [{"scale": 1e-40}]}}})",
     "/objects/crate/transform/0/scale", "scale must be non-zero"},
    {"ZeroAxis",
     R"({"objects": {"crate": {"transform": [{"rotate": {"axis": [0, 0, 0], "degrees": 9}}]}}})",
     "/objects/crate/transform/0/rotate/axis", "the rotation axis must be non-zero"},
    {"ZeroSunDirection", R"({"lights": {"sun": {"direction": [0, 0, 0]}}})",
     "/lights/sun/direction", "must be non-zero"},
    {"ZeroSpotDirection", R"({"lights": {"spots": {"lampSpot": {"direction": [0, 0, 0]}}}})",
     "/lights/spots/lampSpot/direction", "must be non-zero"},
    {"NegativePlaneSize", R"({"meshes": {"ground": {"size": [-1, 10]}}})", "/meshes/ground/size/0",
     "must be > 0 (got -1)"},
    {"ZeroBoxSize", R"({"meshes": {"crate": {"size": [1, 0, 1]}}})", "/meshes/crate/size/1",
     "must be > 0 (got 0)"},
    {"ZeroRadius", R"({"meshes": {"ball": {"radius": 0}}})", "/meshes/ball/radius", "must be > 0"},
    {"NegativeHeight", R"({"meshes": {"pole": {"height": -3}}})", "/meshes/pole/height",
     "must be > 0"},
    {"ZeroUvRepeat", R"({"meshes": {"ground": {"uvRepeat": [0, 1]}}})", "/meshes/ground/uvRepeat/0",
     "must be > 0"},
    {"TooFewSegments", R"({"meshes": {"pole": {"segments": 2}}})", "/meshes/pole/segments",
     "expected an integer in [3, 4096] (got 2)"},
    {"TooManySegments", R"({"meshes": {"pole": {"segments": 4097}}})", "/meshes/pole/segments",
     "in [3, 4096] (got 4097)"},
    {"HugeSegments", R"({"meshes": {"pole": {"segments": 18446744073709551615}}})",
     "/meshes/pole/segments", "in [3, 4096]"},
    {"TooFewRings", R"({"meshes": {"ball": {"rings": 1}}})", "/meshes/ball/rings",
     "in [2, 4096] (got 1)"},
    {"ZeroSubdivisions", R"({"meshes": {"crate": {"subdivisions": 0}}})",
     "/meshes/crate/subdivisions", "in [1, 4096] (got 0)"},
    {"ZeroPlaneSubdivisions", R"({"meshes": {"ground": {"subdivisions": [2, 0]}}})",
     "/meshes/ground/subdivisions/1", "in [1, 4096] (got 0)"},
    {"TooManyVertices", R"({"meshes": {"ball": {"segments": 4096, "rings": 4096}}})",
     "/meshes/ball", "past their limit"},
    {"ZeroShininess", R"({"materials": {"matte": {"shininess": 0}}})", "/materials/matte/shininess",
     "shininess must be in (0, 10000] (got 0)"},
    {"HugeShininess", R"({"materials": {"matte": {"shininess": 10001}}})",
     "/materials/matte/shininess", "(got 10001)"},
    {"NegativeColour", R"({"materials": {"matte": {"diffuse": [1, -0.5, 1]}}})",
     "/materials/matte/diffuse/1", "colours must be >= 0 (got -0.5)"},
    {"NegativeGreyAmbient", R"({"lights": {"globalAmbient": -1}})", "/lights/globalAmbient",
     "colours must be >= 0"},
    {"HugeColour", R"({"materials": {"matte": {"specular": [1, 1, 2e6]}}})",
     "/materials/matte/specular/2", "colours must be <= 1000000 (got 2000000)"},
    {"LodBiasTooLarge", R"({"textures": {"grass": {"lodBias": 17}}})", "/textures/grass/lodBias",
     "must be in [-16, 16] (got 17)"},
    {"ZeroFovY", R"({"cameras": {"main": {"fovY": 0}}})", "/cameras/main/fovY",
     "fovY must be in (0, 180) degrees (got 0)"},
    {"FovY180", R"({"cameras": {"main": {"fovY": 180}}})", "/cameras/main/fovY", "(got 180)"},
    {"ZeroNear", R"({"cameras": {"main": {"near": 0}}})", "/cameras/main/near",
     "near must be > 0 (got 0)"},
    {"FarNotBeyondNear", R"({"cameras": {"main": {"near": 5, "far": 5}}})", "/cameras/main/far",
     "far must be greater than near (got near 5, far 5)"},
    {"NoCameras", R"({"cameras": {"main": null, "top": null}})", "/cameras",
     "at least one camera is required"},
    {"ZeroOpeningAngle", R"({"lights": {"spots": {"lampSpot": {"openingAngle": 0}}}})",
     "/lights/spots/lampSpot/openingAngle", "openingAngle must be in (0, 90] degrees (got 0)"},
    {"OpeningAngleOver90", R"({"lights": {"spots": {"lampSpot": {"openingAngle": 90.5}}}})",
     "/lights/spots/lampSpot/openingAngle", "(got 90.5)"},
    {"ExponentTooLarge", R"({"lights": {"spots": {"lampSpot": {"exponent": 129}}}})",
     "/lights/spots/lampSpot/exponent", "must be in [0, 128] (got 129)"},
};

INSTANTIATE_TEST_SUITE_P(SceneLoader, ValidationRule, ::testing::ValuesIn(kRules),
                         [](const ::testing::TestParamInfo<RuleCase>& rule) {
                           return std::string(rule.param.name);
                         });

TEST(SceneLoader, OpeningAngleOf90IsAllowed) {
  EXPECT_NO_THROW(
      loadText(patchedScene(R"({"lights": {"spots": {"lampSpot": {"openingAngle": 90}}}})")));
}

TEST(SceneLoader, VariantCannotDefineVariants) {
  // Checked once the variant is chosen.
  const std::string text = patchedScene(R"({"variants": {"nested": {"variants": {"x": {}}}}})");
  EXPECT_EQ(
      loadError(text, "nested"),
      std::string(kTestFile) + " (variant nested): /variants: a variant cannot define variants");
}

}  // namespace
}  // namespace truelight::scenes
