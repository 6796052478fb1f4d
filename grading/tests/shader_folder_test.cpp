// The rule that picks a submission's shader folder (shader_folder.hpp), on lists of paths.
#include "truelight/grading/shader_folder.hpp"

#include <gtest/gtest.h>

#include <map>

namespace truelight::grading {
namespace {

std::vector<std::string> sixIn(const std::string& folder) {
  std::vector<std::string> out;
  for (const char* f : kShaderFiles) out.push_back((folder.empty() ? "" : folder + "/") + f);
  return out;
}

std::vector<std::string> join(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Every file's bytes are its folder's name unless `same` says two folders hold one set.
std::function<std::string(const std::string&)> bytesByFolder(
    std::map<std::string, std::string> same = {}) {
  return [same](const std::string& path) {
    std::string folder = path.substr(0, path.rfind('/') + 1);
    if (const auto it = same.find(folder); it != same.end()) folder = it->second;
    return folder + path.substr(path.rfind('/') + 1);
  };
}

TEST(ShaderFolderTest, FindsTheSixAtAnyDepthAndCopiesSiblingGlsl) {
  const auto search = findShaderFolder(
      join({{"INF2705_remise_TP2/main.cpp", "INF2705_remise_TP2/shaders/common.glsl",
             "INF2705_remise_TP2/shaders/readme.txt"},
            sixIn("INF2705_remise_TP2/shaders")}),
      bytesByFolder());
  ASSERT_TRUE(search.found) << search.problem;
  EXPECT_EQ(search.chosen.folder, "INF2705_remise_TP2/shaders");
  ASSERT_EQ(search.chosen.files.size(), 7u);
  EXPECT_EQ(search.chosen.files[6].first, "common.glsl");
  EXPECT_TRUE(search.chosen.note.empty());
}

TEST(ShaderFolderTest, IgnoresMacMetadataAndHiddenFolders) {
  const auto search =
      findShaderFolder(join({sixIn("__MACOSX/TP2/shaders"),
                             sixIn("TP2/.git/shaders"),
                             {"TP2/shaders/.DS_Store", "__MACOSX/TP2/shaders/._phong.fs.glsl"},
                             sixIn("TP2/shaders")}),
                       bytesByFolder());
  ASSERT_TRUE(search.found) << search.problem;
  EXPECT_EQ(search.chosen.folder, "TP2/shaders");
  EXPECT_TRUE(search.chosen.note.empty()) << search.chosen.note;
}

TEST(ShaderFolderTest, MatchesNamesIgnoringCaseAndCopiesThemUnderTheirTp2Names) {
  const auto search = findShaderFolder({"s/Phong.vs.glsl", "s/PHONG.FS.GLSL", "s/edge.vs.glsl",
                                        "s/edge.fs.glsl", "s/Sky.vs.glsl", "s/sky.fs.glsl"},
                                       bytesByFolder());
  ASSERT_TRUE(search.found) << search.problem;
  EXPECT_EQ(search.chosen.files[1].first, "phong.fs.glsl");
  EXPECT_EQ(search.chosen.files[1].second, "s/PHONG.FS.GLSL");
}

TEST(ShaderFolderTest, PrefersSourcesOverBuildCopiesThenShallowThenNamedShaders) {
  auto search =
      findShaderFolder(join({sixIn("build/shaders"), sixIn("TP2/src/glsl")}), bytesByFolder());
  ASSERT_TRUE(search.found);
  EXPECT_EQ(search.chosen.folder, "TP2/src/glsl");
  EXPECT_NE(search.chosen.note.find("build/shaders left aside (a build output folder)"),
            std::string::npos)
      << search.chosen.note;
  search = findShaderFolder(join({sixIn("a/b/shaders"), sixIn("a/shaders")}), bytesByFolder());
  EXPECT_EQ(search.chosen.folder, "a/shaders");
  search = findShaderFolder(join({sixIn("a/glsl"), sixIn("a/shaders")}), bytesByFolder());
  EXPECT_EQ(search.chosen.folder, "a/shaders");
  search =
      findShaderFolder(join({sixIn("cmake-build-debug/shaders"), sixIn("x/y/z")}), bytesByFolder());
  EXPECT_EQ(search.chosen.folder, "x/y/z");
}

TEST(ShaderFolderTest, TiesAreOneSetOnlyWhenTheBytesAreTheSame) {
  const auto files = join({sixIn("copy1/shaders"), sixIn("copy2/shaders")});
  auto search = findShaderFolder(files, bytesByFolder());
  EXPECT_FALSE(search.found);
  EXPECT_NE(search.problem.find("two folders hold different TP2 shader sets (copy1/shaders and "
                                "copy2/shaders)"),
            std::string::npos)
      << search.problem;
  search = findShaderFolder(files, bytesByFolder({{"copy2/shaders/", "copy1/shaders/"}}));
  ASSERT_TRUE(search.found) << search.problem;
  EXPECT_EQ(search.chosen.folder, "copy1/shaders");
  EXPECT_NE(search.chosen.note.find("copy2/shaders holds the same files"), std::string::npos);
}

TEST(ShaderFolderTest, SaysWhatIsMissing) {
  auto search = findShaderFolder({"TP2/shaders/phong.vs.glsl", "TP2/shaders/phong.fs.glsl",
                                  "TP2/shaders/edge.vs.glsl", "TP2/shaders/edge.fs.glsl"},
                                 bytesByFolder());
  EXPECT_FALSE(search.found);
  EXPECT_EQ(search.problem,
            "no folder holds the six TP2 shader files: TP2/shaders holds 4 of them, missing "
            "sky.vs.glsl, sky.fs.glsl");
  search = findShaderFolder({"main.cpp", "car.cpp"}, bytesByFolder());
  EXPECT_EQ(search.problem, "no shader files (*.glsl) in it");
  search = findShaderFolder({"shaders/celShading.vs.glsl"}, bytesByFolder());
  EXPECT_NE(search.problem.find("no folder holds any of the TP2 shader files"), std::string::npos);
}

TEST(ShaderFolderTest, RefusesTwoSpellingsOfOneFile) {
  auto files = sixIn("s");
  files.push_back("s/Phong.fs.glsl");
  const auto search = findShaderFolder(files, bytesByFolder());
  EXPECT_FALSE(search.found);
  EXPECT_NE(search.problem.find("under several spellings"), std::string::npos) << search.problem;
}

}  // namespace
}  // namespace truelight::grading
