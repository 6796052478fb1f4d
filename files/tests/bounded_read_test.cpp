#include "truelight/files/bounded_read.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "truelight/test_support/temp_folder.hpp"

namespace truelight::files {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const fs::path& file, std::size_t limit) {
  try {
    readBoundedFile(file, limit, "the suite file");
  } catch (const InputFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoundedRead, ReadsAFileWithinTheLimit) {
  const test_support::TempFolder folder("bounded");
  const fs::path file = folder / "small.json";
  std::ofstream(file) << "{\"a\": 1}";
  EXPECT_EQ(readBoundedFile(file, 8, "x"), "{\"a\": 1}");
  EXPECT_NE(errorOf(file, 7).find("small.json: the suite file is 8 bytes, over the limit of 7"),
            std::string::npos)
      << errorOf(file, 7);
}

TEST(BoundedRead, RefusesWhatIsNotAFileWithoutReadingIt) {
  EXPECT_NE(errorOf("/dev/zero", 1024).find("/dev/zero: the suite file is a character device"),
            std::string::npos)
      << errorOf("/dev/zero", 1024);
  EXPECT_NE(errorOf(fs::temp_directory_path(), 1024).find("is a folder"), std::string::npos);
  const test_support::TempFolder folder("bounded");
  const fs::path fifo = folder / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf(fifo, 1024).find("is a named pipe (FIFO)"), std::string::npos)
      << errorOf(fifo, 1024);
  EXPECT_NE(
      errorOf(folder / "none.json", 1024).find("none.json: cannot read the suite file: No such"),
      std::string::npos);
}

TEST(BoundedRead, ByteCountsAndTheEnvironmentsLimit) {
  EXPECT_EQ(parseByteCount("1048576"), 1048576u);
  EXPECT_EQ(parseByteCount("512K"), 512u << 10);
  EXPECT_EQ(parseByteCount("64M"), std::size_t{64} << 20);
  EXPECT_EQ(parseByteCount("2G"), std::size_t{2} << 30);
  for (const char* bad : {"", "M", "1.5M", "-1", "12T", "1 M", "99999999999999999999"}) {
    EXPECT_THROW(parseByteCount(bad), std::invalid_argument) << bad;
  }
  unsetenv("TRUELIGHT_MAX_JSON_BYTES");
  EXPECT_EQ(maxJsonBytes(), kDefaultMaxJsonBytes);
  setenv("TRUELIGHT_MAX_JSON_BYTES", "16K", 1);
  EXPECT_EQ(maxJsonBytes(), 16u << 10);
  setenv("TRUELIGHT_MAX_JSON_BYTES", "lots", 1);
  EXPECT_THROW(maxJsonBytes(), InputFileError);
  unsetenv("TRUELIGHT_MAX_JSON_BYTES");
  EXPECT_EQ(maxResultsBytes(), kDefaultMaxResultsBytes);
  setenv("TRUELIGHT_MAX_RESULTS_BYTES", "1G", 1);
  EXPECT_EQ(maxResultsBytes(), std::size_t{1} << 30);
  unsetenv("TRUELIGHT_MAX_RESULTS_BYTES");
}

}  // namespace
}  // namespace truelight::files
