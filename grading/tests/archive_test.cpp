// The zip reader on real archives written by libzip: plain ones read back byte for byte, and
// each hostile or broken kind refused with a message naming the archive and the entry.
#include "truelight/grading/archive.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "truelight/grading/temp_dir.hpp"
#include "zip_writer.hpp"

namespace truelight::grading {
namespace {

using testing::writeZip;
using testing::ZipEntrySpec;

class ArchiveTest : public ::testing::Test {
 protected:
  std::filesystem::path zipWith(const std::vector<ZipEntrySpec>& entries) {
    const std::filesystem::path file = dir_.path() / ("a" + std::to_string(++n_) + ".zip");
    writeZip(file, entries);
    return file;
  }
  // The message of the ArchiveError that opening (and reading every file of) `file` throws.
  static std::string refusal(const std::filesystem::path& file, const ArchiveLimits& limits = {}) {
    try {
      ZipArchive archive = ZipArchive::openFile(file, limits);
      for (const ArchiveEntry& e : archive.entries()) {
        if (!e.directory) archive.read(e);
      }
    } catch (const ArchiveError& e) {
      return e.what();
    }
    return "";
  }
  TempDir dir_;
  int n_ = 0;
};

TEST_F(ArchiveTest, ReadsEntriesBackByteForByte) {
  const std::string text = "#version 330 core\nvoid main() {}\n";
  const auto file = zipWith({{"remise/", "", true},
                             {"remise/shaders/phong.fs.glsl", text},
                             {"remise/main.cpp", std::string(100000, 'x'), false, 0, true}});
  ZipArchive archive = ZipArchive::openFile(file);
  ASSERT_EQ(archive.entries().size(), 3u);
  EXPECT_TRUE(archive.entries()[0].directory);
  EXPECT_EQ(archive.entries()[1].name, "remise/shaders/phong.fs.glsl");
  EXPECT_EQ(archive.read(archive.entries()[1]), text);
  EXPECT_EQ(archive.read(archive.entries()[2]), std::string(100000, 'x'));
}

TEST_F(ArchiveTest, RefusesNamesThatLeaveTheFolder) {
  for (const std::string name : {"../evil.glsl", "a/../../evil.glsl", "/etc/evil.glsl",
                                 "C:/evil.glsl", "a\\..\\evil.glsl", "a//b.glsl", "a/./b.glsl"}) {
    const auto file = zipWith({{"ok.glsl", "x"}, {name, "y"}});
    const std::string message = refusal(file);
    EXPECT_NE(message.find(file.string() + ": entry " + name + ": "), std::string::npos)
        << name << " -> " << message;
    EXPECT_NE(message.find("refused"), std::string::npos) << message;
  }
}

TEST_F(ArchiveTest, NormalizesBackslashesAndLeadingDot) {
  std::string problem;
  EXPECT_EQ(normalizeEntryName("remise\\shaders\\sky.vs.glsl", problem),
            "remise/shaders/sky.vs.glsl");
  EXPECT_TRUE(problem.empty());
  EXPECT_EQ(normalizeEntryName("./shaders/sky.vs.glsl", problem), "shaders/sky.vs.glsl");
  EXPECT_EQ(normalizeEntryName("a\x01z", problem), "");
  EXPECT_NE(problem.find("control"), std::string::npos);
}

TEST_F(ArchiveTest, RefusesSymbolicLinks) {
  const auto file = zipWith({{"shaders/phong.fs.glsl", "/etc/passwd", false, S_IFLNK | 0777}});
  const std::string message = refusal(file);
  EXPECT_NE(message.find("entry shaders/phong.fs.glsl: is a symbolic link"), std::string::npos)
      << message;
}

TEST_F(ArchiveTest, AcceptsPlainUnixModes) {
  const auto file = zipWith({{"shaders/", "", true, S_IFDIR | 0755},
                             {"shaders/phong.fs.glsl", "x", false, S_IFREG | 0644},
                             {"shaders/sky.fs.glsl", "x", false, 0600}});
  EXPECT_EQ(refusal(file), "");
  const auto fifo = zipWith({{"shaders/pipe.glsl", "", false, S_IFIFO | 0644}});
  EXPECT_NE(refusal(fifo).find("entry shaders/pipe.glsl: is not a plain file"), std::string::npos);
}

TEST_F(ArchiveTest, RefusesEncryptedEntries) {
  const auto file = zipWith({{"shaders/phong.fs.glsl", "void main() {}", false, 0, false, true}});
  const std::string message = refusal(file);
  EXPECT_NE(message.find("entry shaders/phong.fs.glsl: is encrypted"), std::string::npos)
      << message;
}

TEST_F(ArchiveTest, RefusesDuplicates) {
  const auto file = zipWith({{"a.glsl", "x"}, {"./a.glsl", "y"}});
  EXPECT_NE(refusal(file).find("entry ./a.glsl: appears twice"), std::string::npos)
      << refusal(file);
}

TEST_F(ArchiveTest, RefusesTooManyEntries) {
  std::vector<ZipEntrySpec> many;
  for (int i = 0; i < 12; ++i) many.push_back({"f" + std::to_string(i), "x"});
  ArchiveLimits limits;
  limits.maxEntries = 11;
  const std::string message = refusal(zipWith(many), limits);
  EXPECT_NE(message.find("12 entries, over the limit of 11"), std::string::npos) << message;
}

TEST_F(ArchiveTest, RefusesADeclaredZipBombWithTheDefaultLimits) {
  // 64 MiB of zeros deflate to about 64 KiB: a ratio over 1000, which no source file has.
  const auto file = zipWith({{"bomb.bin", std::string(std::size_t{64} << 20, '\0')}});
  const std::string message = refusal(file);
  EXPECT_NE(message.find("entry bomb.bin: declares 64 MiB from"), std::string::npos) << message;
  EXPECT_NE(message.find("zip bomb"), std::string::npos) << message;
}

TEST_F(ArchiveTest, RefusesDeclaredSizesOverTheEntryAndTotalLimits) {
  ArchiveLimits limits;
  limits.maxDeclaredEntryBytes = 1000;
  EXPECT_NE(refusal(zipWith({{"big.txt", std::string(1001, 'a')}}), limits)
                .find("entry big.txt: declares 1001 bytes, over the limit of 1000 bytes"),
            std::string::npos);
  limits = {};
  limits.maxDeclaredTotalBytes = 1500;
  const std::string message = refusal(
      zipWith({{"a.txt", std::string(1000, 'a')}, {"b.txt", std::string(1000, 'b')}}), limits);
  EXPECT_NE(message.find("entry b.txt: brings the declared total to over"), std::string::npos)
      << message;
}

TEST_F(ArchiveTest, CountsTheBytesAsTheyAreDecompressed) {
  ArchiveLimits limits;
  limits.maxReadEntryBytes = 4096;
  ZipArchive archive = ZipArchive::openFile(zipWith({{"a.glsl", std::string(5000, 'a')}}), limits);
  try {
    archive.read(archive.entries()[0]);
    FAIL() << "read past the limit";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("entry a.glsl: declares 4 KiB, over the limit"),
              std::string::npos)
        << e.what();
  }
  limits = {};
  limits.maxReadTotalBytes = 1500;
  archive = ZipArchive::openFile(
      zipWith({{"a", std::string(1000, 'a')}, {"b", std::string(1000, 'b')}}), limits);
  archive.read(archive.entries()[0]);
  try {
    archive.read(archive.entries()[1]);
    FAIL() << "read past the total";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("entry b: takes the files read to over"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ArchiveTest, RefusesAReadRatioOnlyABombHas) {
  // 256 KiB of one byte: under the declared-ratio floor (1 MiB), over the read-ratio floor.
  ZipArchive archive = ZipArchive::openFile(zipWith({{"r.glsl", std::string(256 << 10, 'r')}}));
  try {
    archive.read(archive.entries()[0]);
    FAIL() << "read a 256 KiB run of one byte";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("times its compressed size"), std::string::npos)
        << e.what();
  }
}

TEST_F(ArchiveTest, RefusesCorruptArchives) {
  const std::string text(20000, 'q');
  std::string shader;
  for (int i = 0; i < 400; ++i)
    shader += "vec3 v" + std::to_string(i) + " = vec3(" + std::to_string(i * 7 % 13) + ");\n";
  const auto file = zipWith({{"s/phong.fs.glsl", shader}});
  std::string bytes = testing::readFile(file);
  // A byte of the compressed data changed: the CRC (or the inflater) refuses it.
  std::string flipped = bytes;
  flipped[60] = static_cast<char>(flipped[60] ^ 0x55);
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << flipped; }
  std::string message = refusal(file);
  EXPECT_NE(message.find(file.string() + ": entry s/phong.fs.glsl: corrupt data"),
            std::string::npos)
      << message;
  // Cut short: no central directory.
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2); }
  message = refusal(file);
  EXPECT_NE(message.find(file.string() + ": not a readable zip archive"), std::string::npos)
      << message;
  // Not a zip at all, and no file.
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << "#version 330 core\n"; }
  EXPECT_NE(refusal(file).find("not a readable zip archive"), std::string::npos);
  EXPECT_NE(refusal(dir_.path() / "missing.zip").find("no such file"), std::string::npos);
}

TEST_F(ArchiveTest, RefusesAnArchiveOverItsSizeLimitBeforeReadingIt) {
  ArchiveLimits limits;
  limits.maxArchiveBytes = 100;
  const auto file = zipWith({{"a.txt", std::string(1000, 'a'), false, 0, true}});
  EXPECT_NE(refusal(file, limits).find("over the limit of 100 bytes for an archive"),
            std::string::npos);
}

TEST(TempDirTest, IsPrivateAndRemovedWithItsContents) {
  std::filesystem::path path;
  {
    TempDir dir;
    path = dir.path();
    std::filesystem::create_directories(path / "a/b");
    std::ofstream(path / "a/b/c.txt") << "x";
    struct stat st {};
    ASSERT_EQ(stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
}  // namespace truelight::grading
