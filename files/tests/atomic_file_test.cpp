#include "truelight/files/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "truelight/test_support/temp_folder.hpp"

namespace truelight::files {
namespace {

namespace fs = std::filesystem;

using test_support::readFileBytes;

class AtomicFileTest : public ::testing::Test {
 protected:
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  const test_support::TempFolder folder_{"atomic"};
  const fs::path dir_ = folder_.path();
};

TEST_F(AtomicFileTest, WritesThroughAPrivateTemporaryThenRenames) {
  AtomicFile file(dir_ / "out.txt");
  const fs::path temporary = file.temporaryPath();
  EXPECT_EQ(temporary.parent_path(), dir_);
  EXPECT_TRUE(temporary.filename().string().starts_with(".out.txt."));
  struct stat info {};
  ASSERT_EQ(stat(temporary.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u) << "the temporary is readable by others";
  EXPECT_FALSE(fs::exists(dir_ / "out.txt")) << "the target appears before it is complete";
  const std::vector<fs::path> registered = registeredTemporaries();
  EXPECT_NE(std::find(registered.begin(), registered.end(), temporary), registered.end());
  file.write("hello ");
  file.writeAt("world", 6);
  file.commit();
  EXPECT_EQ(readFileBytes(dir_ / "out.txt"), "hello world");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.txt"});
  ASSERT_EQ(stat((dir_ / "out.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, defaultFileMode());
  const std::vector<fs::path> after = registeredTemporaries();
  EXPECT_EQ(std::find(after.begin(), after.end(), temporary), after.end());
}

TEST_F(AtomicFileTest, AnAbandonedFileLeavesNothingAndTheOldOneIntact) {
  writeFileAtomically(dir_ / "keep.txt", "old");
  {
    AtomicFile file(dir_ / "keep.txt");
    file.write("new, never committed");
  }
  EXPECT_EQ(readFileBytes(dir_ / "keep.txt"), "old");
  EXPECT_EQ(entries(), std::vector<std::string>{"keep.txt"});
}

TEST_F(AtomicFileTest, ASymlinkAtTheTargetIsReplacedNotFollowed) {
  const fs::path victim = dir_ / "victim.txt";
  writeFileAtomically(victim, "precious");
  fs::create_symlink(victim, dir_ / "report.json");
  writeFileAtomically(dir_ / "report.json", "ours");
  EXPECT_EQ(readFileBytes(victim), "precious");
  EXPECT_FALSE(fs::is_symlink(dir_ / "report.json"));
  EXPECT_EQ(readFileBytes(dir_ / "report.json"), "ours");
}

TEST_F(AtomicFileTest, TemporariesAreUniqueAcrossThreads) {
  std::vector<std::thread> threads;
  std::vector<std::string> names(16);
  for (int t = 0; t < 16; ++t) {
    threads.emplace_back([&, t] {
      AtomicFile file(dir_ / "same.txt");
      names[t] = file.temporaryPath().filename();
      file.write(std::to_string(t));
      file.commit();
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 16u);
  EXPECT_EQ(entries(), std::vector<std::string>{"same.txt"});
}

TEST_F(AtomicFileTest, ATargetThatIsAFolderFailsAndLeavesNothing) {
  fs::create_directories(dir_ / "taken" / "inside");
  EXPECT_THROW(writeFileAtomically(dir_ / "taken", "x"), FileWriteError);
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
}

TEST_F(AtomicFileTest, AMissingFolderIsNamedInTheError) {
  try {
    writeFileAtomically(dir_ / "no" / "such" / "file.txt", "x");
    FAIL() << "no error";
  } catch (const FileWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("file.txt: cannot create a file in"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace truelight::files
