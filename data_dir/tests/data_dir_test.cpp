// Finding the data folder: the environment variable, the folder beside the executable, the
// marker file, the messages when neither holds; and the build tree's folder, which must hold every
// data path the installation ships (cmake/TruelightData.cmake).
#include "truelight/data_dir/data_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace truelight::data_dir {
namespace {

namespace fs = std::filesystem;

class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("truelight_data_dir_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "prefix" / "bin");
  }
  void TearDown() override { fs::remove_all(root_); }

  // A data folder with its marker, at `relative` under the test's folder.
  fs::path makeDataDir(const fs::path& relative) {
    const fs::path folder = root_ / relative;
    fs::create_directories(folder);
    std::ofstream(folder / kMarkerFile) << "truelight test data\n";
    return folder;
  }

  fs::path executable() const { return root_ / "prefix" / "bin" / "truelight"; }

  std::string errorOf(const std::optional<std::string>& overrideDir) const {
    try {
      findDataDir(overrideDir, executable());
    } catch (const DataDirError& e) {
      return e.what();
    }
    return "";
  }

  fs::path root_;
};

TEST_F(DataDirTest, FindsTheFolderBesideTheExecutable) {
  const fs::path data = makeDataDir(fs::path("prefix") / "share" / "truelight");
  EXPECT_EQ(findDataDir(std::nullopt, executable()), data);
  EXPECT_EQ(findDataDir(std::string(), executable()), data) << "an empty variable is unset";
}

TEST_F(DataDirTest, TheEnvironmentVariableWins) {
  makeDataDir(fs::path("prefix") / "share" / "truelight");
  const fs::path other = makeDataDir("elsewhere");
  EXPECT_EQ(findDataDir(other.string(), executable()), other);
}

TEST_F(DataDirTest, AFolderWithoutTheMarkerIsRefusedByName) {
  makeDataDir(fs::path("prefix") / "share" / "truelight");
  fs::create_directories(root_ / "unmarked");
  const std::string message = errorOf((root_ / "unmarked").string());
  EXPECT_NE(message.find(std::string(kEnvironmentVariable) + "=" + (root_ / "unmarked").string()),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(kMarkerFile), std::string::npos) << message;
}

TEST_F(DataDirTest, NoFolderBesideTheExecutableSaysWhereItLooked) {
  fs::create_directories(root_ / "prefix" / "share" / "truelight");  // no marker
  const std::string message = errorOf(std::nullopt);
  EXPECT_NE(message.find((root_ / "prefix" / "share" / "truelight").string()), std::string::npos)
      << message;
  EXPECT_NE(message.find(executable().string()), std::string::npos) << message;
  EXPECT_NE(message.find(kEnvironmentVariable), std::string::npos) << message;
}

TEST_F(DataDirTest, TheRelativePathIsTheInstalledLayout) {
  EXPECT_EQ(std::string(TRUELIGHT_DATA_FROM_BIN), "../share/truelight");
}

// This test runs from the build tree (data_dir/data_dir_test): its data folder is the build
// folder's share/truelight, whose links lead to this source tree, and holds every path that
// `cmake --install` ships.
TEST(DataDirBuildTree, HoldsEveryInstalledPathFromTheSourceTree) {
  ::unsetenv(kEnvironmentVariable);
  const fs::path data = dataDir();
  EXPECT_EQ(data.filename(), "truelight");
  EXPECT_TRUE(fs::equivalent(data / "raster_gl" / "shaders",
                             fs::path(TRUELIGHT_SOURCE_DIR) / "raster_gl" / "shaders"));
  std::stringstream paths(TRUELIGHT_DATA_PATHS);
  std::string path;
  int count = 0;
  while (std::getline(paths, path, '|')) {
    EXPECT_TRUE(fs::equivalent(data / path, fs::path(TRUELIGHT_SOURCE_DIR) / path)) << path;
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(DataDirBuildTree, ReadsTheEnvironmentVariable) {
  const fs::path folder = fs::temp_directory_path() / "truelight_data_dir_environment";
  fs::create_directories(folder);
  ::setenv(kEnvironmentVariable, folder.string().c_str(), 1);
  EXPECT_THROW(dataDir(), DataDirError) << "no marker yet";
  std::ofstream(folder / kMarkerFile) << "test\n";
  EXPECT_EQ(dataDir(), folder);
  ::unsetenv(kEnvironmentVariable);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace truelight::data_dir
