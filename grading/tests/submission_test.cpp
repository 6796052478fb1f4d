// Submissions end to end on disk: folders and real zips (libzip's writer), the run's order and
// names, shards, and the copied shader set.
#include "truelight/grading/submission.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "truelight/grading/shader_folder.hpp"
#include "truelight/grading/temp_dir.hpp"
#include "zip_writer.hpp"

namespace truelight::grading {
namespace {

const std::filesystem::path kShaders =
    std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "raster_gl/shaders";

void expectProjectShaders(const std::filesystem::path& dir) {
  for (const char* f : kShaderFiles) {
    EXPECT_EQ(testing::readFile(dir / f), testing::readFile(kShaders / f)) << f;
  }
}

TEST(SubmissionTest, ListsInNameOrderWithUniqueSafeNames) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "b/Alice Smith");
  std::filesystem::create_directories(dir.path() / "a");
  testing::writeZip(dir.path() / "a/Alice Smith.zip", {{"x", "y"}});
  testing::writeZip(dir.path() / "zed.ZIP", {{"x", "y"}});
  std::ofstream(dir.path() / "notes.txt") << "x";
  const auto inputs = listSubmissions(
      {(dir.path() / "zed.ZIP").string(), (dir.path() / "b/Alice Smith").string(),
       (dir.path() / "a/Alice Smith.zip").string(), (dir.path() / "zed.ZIP").string()});
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_EQ(inputs[0].name, "Alice_Smith");
  EXPECT_TRUE(inputs[0].archive);
  EXPECT_EQ(inputs[1].name, "Alice_Smith-2");
  EXPECT_FALSE(inputs[1].archive);
  EXPECT_EQ(inputs[2].name, "zed");
  EXPECT_THROW(listSubmissions({(dir.path() / "notes.txt").string()}), SubmissionError);
  EXPECT_THROW(listSubmissions({(dir.path() / "missing").string()}), SubmissionError);
}

TEST(SubmissionTest, ShardsCoverEverySubmissionOnce) {
  std::vector<SubmissionInput> all;
  for (int i = 0; i < 7; ++i) all.push_back({"s" + std::to_string(i), "p", true});
  std::vector<std::string> seen;
  for (int k = 1; k <= 3; ++k) {
    for (const auto& s : shardOf(all, k, 3)) seen.push_back(s.name);
  }
  std::sort(seen.begin(), seen.end());
  ASSERT_EQ(seen.size(), 7u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(seen[i], "s" + std::to_string(i));
  EXPECT_EQ(shardOf(all, 2, 3).front().name, "s1");
  int k = 0, n = 0;
  EXPECT_TRUE(parseShard("2/4", k, n));
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 4);
  for (const char* bad : {"0/4", "5/4", "2/0", "2/4x", "2-4", "", "/4", "a/b"}) {
    EXPECT_FALSE(parseShard(bad, k, n)) << bad;
  }
}

TEST(SubmissionTest, ExtractsOnlyTheShaderSetOfAZip) {
  TempDir dir, work;
  auto entries = testing::projectShaders("INF2705_remise_TP2/TP2/shaders");
  entries.push_back({"INF2705_remise_TP2/TP2/main.cpp", "int main() {}"});
  entries.push_back({"__MACOSX/INF2705_remise_TP2/TP2/shaders/._phong.fs.glsl", "\x00\x05junk"});
  const auto zip = dir.path() / "INF2705_remise_TP2.zip";
  testing::writeZip(zip, entries);
  const PreparedSubmission p = prepareSubmission({"x", zip, true}, work.path());
  EXPECT_EQ(p.folder, "INF2705_remise_TP2/TP2/shaders");
  expectProjectShaders(p.shaderDir);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(work.path())) {
    files += e.is_regular_file();
  }
  EXPECT_EQ(files, 6u);
}

TEST(SubmissionTest, AHostileEntryAnywhereRefusesTheArchive) {
  TempDir dir, work;
  auto entries = testing::projectShaders("shaders");
  entries.push_back({"../../outside.txt", "x"});
  const auto zip = dir.path() / "evil.zip";
  testing::writeZip(zip, entries);
  try {
    prepareSubmission({"evil", zip, true}, work.path());
    FAIL() << "accepted an archive with a '..' entry";
  } catch (const SubmissionError& e) {
    EXPECT_NE(std::string(e.what()).find(zip.string() + ": entry ../../outside.txt:"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(work.path()));
  EXPECT_FALSE(std::filesystem::exists(dir.path().parent_path() / "outside.txt"));
}

TEST(SubmissionTest, ReadsAFolderWithoutFollowingLinks) {
  TempDir dir, work;
  const auto root = dir.path() / "alice";
  std::filesystem::create_directories(root / "src/shaders");
  for (const char* f : kShaderFiles)
    std::filesystem::copy_file(kShaders / f, root / "src/shaders" / f);
  // A link to a folder with another full set is not walked; a linked shader is no file.
  std::filesystem::create_directories(dir.path() / "elsewhere");
  for (const char* f : kShaderFiles) std::ofstream(dir.path() / "elsewhere" / f) << "other";
  std::filesystem::create_directory_symlink(dir.path() / "elsewhere", root / "shaders");
  PreparedSubmission p = prepareSubmission({"alice", root, false}, work.path());
  EXPECT_EQ(p.folder, "src/shaders");
  expectProjectShaders(p.shaderDir);

  TempDir work2;
  std::filesystem::remove(root / "src/shaders/sky.fs.glsl");
  std::filesystem::create_symlink(kShaders / "sky.fs.glsl", root / "src/shaders/sky.fs.glsl");
  try {
    prepareSubmission({"alice", root, false}, work2.path());
    FAIL() << "followed a linked shader file";
  } catch (const SubmissionError& e) {
    EXPECT_NE(std::string(e.what()).find("missing sky.fs.glsl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace truelight::grading

namespace truelight::grading {
namespace {

// The fuzz target's seed corpus (fuzz/make_corpus.py: Python's zipfile and Info-ZIP's zip, as
// students' tools write them): each seed is graded or refused as the rules say.
TEST(SubmissionTest, SeedCorpusArchivesAreReadOrRefusedAsTheRulesSay) {
  const std::filesystem::path corpus =
      std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "grading/fuzz/corpus";
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"windows_explorer.zip", "found INF2705_remise_TP2/shaders"},
      {"macos_finder.zip", "found INF2705_remise_TP2/shaders"},
      {"infozip_linux.zip", "found INF2705_remise_TP2/shaders"},
      {"stored_nested_build_copy.zip", "found remise/TP2/shaders"},
      {"dotdot.zip", "entry ../../evil.glsl: a '..' component"},
      {"absolute.zip", "entry /tmp/evil.glsl: an absolute path"},
      {"symlink.zip", "entry TP2/shaders/sky.fs.glsl: is a symbolic link"},
      {"missing_sky.zip", "TP2/shaders holds 4 of them, missing sky.vs.glsl, sky.fs.glsl"},
      {"empty.zip", "no shader files (*.glsl) in it"},
  };
  for (const auto& [file, outcome] : expected) {
    TempDir work;
    std::string got;
    try {
      const PreparedSubmission p = prepareSubmission({file, corpus / file, true}, work.path());
      got = "found " + p.folder;
      expectProjectShaders(p.shaderDir);
    } catch (const SubmissionError& e) {
      got = e.what();
    }
    EXPECT_NE(got.find(outcome), std::string::npos) << file << ": " << got;
  }
}

}  // namespace
}  // namespace truelight::grading
