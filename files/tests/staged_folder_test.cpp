#include "truelight/files/staged_folder.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "truelight/files/atomic_file.hpp"
#include "truelight/test_support/temp_folder.hpp"

namespace truelight::files {
namespace {

namespace fs = std::filesystem;

using test_support::readFileBytes;

class StagedFolderTest : public ::testing::Test {
 protected:
  int count() const {
    return static_cast<int>(std::distance(fs::directory_iterator(root_), fs::directory_iterator()));
  }
  const test_support::TempFolder folder_{"staged"};
  const fs::path root_ = folder_.path();
};

TEST_F(StagedFolderTest, ANewFolderAppearsWhole) {
  StagedFolder staged(root_ / "sweep");
  EXPECT_EQ(staged.path().parent_path(), root_);
  EXPECT_TRUE(staged.path().filename().string().starts_with(".sweep.staging-"));
  writeFileAtomically(staged.path() / "results.json", "new");
  EXPECT_FALSE(fs::exists(root_ / "sweep"));
  staged.commit();
  EXPECT_EQ(readFileBytes(root_ / "sweep" / "results.json"), "new");
  EXPECT_EQ(count(), 1);
}

TEST_F(StagedFolderTest, AnOldFolderIsReplacedWholeOrNotAtAll) {
  fs::create_directories(root_ / "sweep");
  writeFileAtomically(root_ / "sweep" / "results.json", "old");
  writeFileAtomically(root_ / "sweep" / "stale.svg", "old chart");
  {
    StagedFolder abandoned(root_ / "sweep");
    writeFileAtomically(abandoned.path() / "results.json", "half");
  }
  EXPECT_EQ(readFileBytes(root_ / "sweep" / "results.json"), "old");
  EXPECT_EQ(count(), 1) << "the abandoned staging folder is left behind";
  StagedFolder staged(root_ / "sweep");
  writeFileAtomically(staged.path() / "results.json", "new");
  staged.commit();
  EXPECT_EQ(readFileBytes(root_ / "sweep" / "results.json"), "new");
  EXPECT_FALSE(fs::exists(root_ / "sweep" / "stale.svg"));
  EXPECT_EQ(count(), 1);
}

TEST_F(StagedFolderTest, ALinkedDestinationReplacesTheFolderItNames) {
  fs::create_directories(root_ / "real");
  writeFileAtomically(root_ / "real" / "results.json", "old");
  fs::create_directory_symlink(root_ / "real", root_ / "link");
  StagedFolder staged(root_ / "link");
  writeFileAtomically(staged.path() / "results.json", "new");
  staged.commit();
  EXPECT_TRUE(fs::is_symlink(root_ / "link"));
  EXPECT_EQ(readFileBytes(root_ / "link" / "results.json"), "new");
  EXPECT_EQ(count(), 2);
}

}  // namespace
}  // namespace truelight::files
