// The limits of docs/SCENE_FORMAT.md "Limits" through loadScene: the scene file itself (size,
// what kind of file it is), the bytes of its images and the vertices and triangles of its meshes,
// each set by LoadOptions or by its environment variable, and refused before the memory is
// taken, with the file, the JSON pointer and the limit in the message.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <limits>

#include "image_writers.hpp"
#include "test_files.hpp"
#include "truelight/scenes/scene_loader.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

using test_files::TempFolder;

std::string sceneText(const std::string& textures, const std::string& meshes = R"(
    "box": {"primitive": "box", "size": [1, 1, 1]})") {
  return R"({"format": "truelight-scene/1", "name": "limits", "meshes": {)" + meshes +
         R"(}, "textures": {)" + textures + R"(}, "materials": {"m": {}},
    "objects": {"o": {"mesh": "box", "material": "m"}}, "lights": {},
    "cameras": {"c": {"position": [0, 0, 3]}}})";
}

std::string loadError(const std::filesystem::path& file, const LoadOptions& options = {}) {
  try {
    loadScene(file, "default", options);
  } catch (const SceneError& error) {
    return error.what();
  }
  return "";
}

LoadOptions withLimits(const Limits& limits) {
  LoadOptions options;
  options.limits = limits;
  return options;
}

void writeGrey(const std::filesystem::path& file, int width, int height) {
  image_writers::writeWithOiio(
      file, width, height, 1, OIIO::TypeDesc::UINT8,
      std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 9));
}

TEST(SceneLimits, SceneFilesMustBeRegularFiles) {
  const TempFolder folder;
  std::filesystem::create_directory(folder / "scene.json");
  ASSERT_EQ(::mkfifo((folder / "pipe.json").c_str(), 0600), 0);
  EXPECT_EQ(loadError(folder / "scene.json"),
            (folder / "scene.json").string() +
                ": is a folder, not a scene file (only regular files are read)");
  EXPECT_NE(loadError(folder / "pipe.json").find("is a named pipe (FIFO), not a scene file"),
            std::string::npos);
  EXPECT_EQ(loadError("/dev/zero"),
            "/dev/zero: is a character device, not a scene file (only regular files are read)");
  EXPECT_EQ(loadError(folder / "none.json"),
            (folder / "none.json").string() + ": no such scene file");
}

TEST(SceneLimits, LargeSceneFilesAreRefusedUnread) {
  const TempFolder folder;
  const auto file = folder.write("big.json", sceneText("") + std::string(5000, ' '));
  Limits limits;
  limits.sceneFileBytes = 4096;
  EXPECT_NE(loadError(file, withLimits(limits))
                .find(": is 5.1 KiB, over the limit of 4 KiB for scene files "
                      "(TRUELIGHT_MAX_SCENE_BYTES raises it)"),
            std::string::npos)
      << loadError(file, withLimits(limits));
  limits.sceneFileBytes = 8192;
  EXPECT_EQ(loadError(file, withLimits(limits)), "");
}

class Environment {
 public:
  Environment(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;
  ~Environment() { ::unsetenv(name_); }

 private:
  const char* name_;
};

TEST(SceneLimits, EnvironmentVariablesReplaceTheDefaults) {
  const TempFolder folder;
  const auto file = folder.write("scene.json", sceneText(""));
  {
    const Environment small("TRUELIGHT_MAX_SCENE_BYTES", "100");
    EXPECT_NE(loadError(file).find("over the limit of 100 bytes for scene files"),
              std::string::npos)
        << loadError(file);
  }
  EXPECT_EQ(loadError(file), "");
  const Environment vertices("TRUELIGHT_MAX_VERTICES", "23");
  EXPECT_NE(loadError(file).find("/meshes/box: this primitive has 24 vertices, which takes the "
                                 "scene's meshes past their limit of 23 vertices"),
            std::string::npos)
      << loadError(file);
  const Limits limits = limitsFromEnvironment();
  EXPECT_EQ(limits.vertices, 23u);
  EXPECT_EQ(limits.textureBytes, Limits{}.textureBytes);
}

TEST(SceneLimits, BadEnvironmentValuesAreRefused) {
  for (const char* value :
       {"", "abc", "0", "-5", "5X", "5KB", "1.5G", "99999999999999999999", "17179869184G"}) {
    const Environment bad("TRUELIGHT_MAX_TEXTURE_BYTES", value);
    try {
      limitsFromEnvironment();
      ADD_FAILURE() << "accepted \"" << value << "\"";
    } catch (const SceneError& error) {
      EXPECT_EQ(std::string(error.what()),
                std::string("environment variable TRUELIGHT_MAX_TEXTURE_BYTES: expected a positive "
                            "integer, optionally followed by K, M or G (got \"") +
                    value + "\")");
    }
  }
  const Environment good("TRUELIGHT_MAX_TEXTURE_BYTES", "3g");
  EXPECT_EQ(limitsFromEnvironment().textureBytes, std::uint64_t{3} << 30);
}

// The scene's images share one budget, mip chains included, taken from each header before its
// texels are decoded.
TEST(SceneLimits, TexturesShareOneBudget) {
  const TempFolder folder;
  writeGrey(folder / "a.png", 64, 64);
  writeGrey(folder / "b.png", 64, 64);
  const auto file =
      folder.write("scene.json",
                   sceneText(R"("a": {"file": "a.png"}, "b": {"file": "b.png", "mipmaps": true})"));
  Limits limits;
  limits.textureBytes = 64 * 64 * 16 * 2;  // both level 0s, not b's mip chain
  EXPECT_EQ(loadError(file, withLimits(limits)),
            file.string() + ": /textures/b/file: " + (folder / "b.png").string() +
                ": the image is 64x64, which takes 85.3 KiB as RGBA float with its mip chain; the "
                "scene's images may take 64 KiB more (the limit for all of them is 128 KiB; "
                "TRUELIGHT_MAX_TEXTURE_BYTES raises it)");
  limits.textureBytes = heldBytes(64, 64, false) + heldBytes(64, 64, true);
  EXPECT_EQ(loadError(file, withLimits(limits)), "");
}

TEST(SceneLimits, OneTexelTextureWithMipmapsHasOneLevel) {
  const TempFolder folder;
  writeGrey(folder / "dot.png", 1, 1);
  const auto file =
      folder.write("scene.json", sceneText(R"("dot": {"file": "dot.png", "mipmaps": true})"));
  const Scene scene = loadScene(file);
  ASSERT_EQ(scene.textures.size(), 1u);
  ASSERT_EQ(scene.textures[0].levels.size(), 1u);
  EXPECT_EQ(scene.textures[0].levels[0].width, 1);
  EXPECT_EQ(scene.textures[0].levels[0].height, 1);
  EXPECT_EQ(scene.textures[0].levels[0].texel(0, 0),
            glm::vec4(glm::vec3(9.0f * (1.0f / 255.0f)), 1.0f));
}

TEST(SceneLimits, ModelFilesCountAgainstTheMeshBudget) {
  const TempFolder folder;
  folder.write("tri.ply", test_files::asciiTrianglePly(1, "3 0 1 2\n"));
  const auto file =
      folder.write("scene.json", sceneText("", R"("box": {"primitive": "box", "size": [1, 1, 1]},
                                     "tri": {"file": "tri.ply"})"));
  Limits limits;
  limits.triangles = 12;  // the box's
  EXPECT_EQ(loadError(file, withLimits(limits)),
            file.string() + ": /meshes/tri/file: " + (folder / "tri.ply").string() +
                ": line 13 (face 0 of 1, counting from 0): the faces so far make 1 triangles; the "
                "scene's meshes may have 0 more "
                "(TRUELIGHT_MAX_TRIANGLES raises the limit)");
  limits.triangles = 13;
  limits.vertices = 24 + 2;
  EXPECT_NE(loadError(file, withLimits(limits))
                .find("tri.ply: the header declares 3 vertices; the scene's meshes may have 2 "
                      "more (TRUELIGHT_MAX_VERTICES raises the limit)"),
            std::string::npos)
      << loadError(file, withLimits(limits));
  // Flat normals give each triangle its own 3 vertices: 2 triangles over 3 file vertices take 6.
  folder.write("tri.ply", test_files::asciiTrianglePly(2, "3 0 1 2\n3 0 2 1\n"));
  limits.triangles = 14;
  limits.vertices = 24 + 5;
  EXPECT_NE(loadError(file, withLimits(limits))
                .find("tri.ply: the model has 6 vertices, which takes the scene's meshes past "
                      "their limit of 29 vertices in all (5 were left; TRUELIGHT_MAX_VERTICES "
                      "raises the limit)"),
            std::string::npos)
      << loadError(file, withLimits(limits));
  limits.vertices = 24 + 6;
  EXPECT_EQ(loadError(file, withLimits(limits)), "");
  limits.assetFileBytes = 100;
  EXPECT_NE(loadError(file, withLimits(limits)).find("over the limit of 100 bytes for model files"),
            std::string::npos);
}

// An ASCII PLY whose face index is out of range (which crashes assimp's importer) is a scene
// error at the mesh's key.
TEST(SceneLimits, BadModelIsReportedAtItsKey) {
  const TempFolder folder;
  folder.write("bad.ply", test_files::asciiTrianglePly(1, "3 0 1 -1\n"));
  const auto file =
      folder.write("scene.json", sceneText("", R"("box": {"primitive": "box", "size": [1, 1, 1]},
                                     "bad": {"file": "bad.ply"})"));
  EXPECT_EQ(loadError(file), file.string() +
                                 ": /meshes/bad/file: " + (folder / "bad.ply").string() +
                                 ": line 13 (face 0 of 1, counting from 0): vertex index -1 is "
                                 "outside [0, 3) (the file declares 3 vertices)");
}

}  // namespace
}  // namespace truelight::scenes
