// A zip archive as students hand it in, read as untrusted input (libzip). Opening checks every
// entry of the central directory: a name that could leave the folder it is extracted into (`..`,
// an absolute path, a drive letter, a control character), a duplicate, a symbolic link, an
// encrypted entry, more entries or more declared bytes than the limits allow, a ratio of
// declared to compressed size that only a zip bomb has. Reading an entry decompresses it with
// the bytes counted as they come (the declared size is not trusted), up to the per-entry and
// total budgets, and checks its CRC. Every refusal is an ArchiveError naming the archive and the
// entry.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

struct zip;  // libzip's archive handle (zip.h)

namespace truelight::grading {

// The limits docs/GRADING.md lists ("Archives"). The structural ones apply to every entry of the
// archive; the read ones to the entries grading extracts (the shader files).
struct ArchiveLimits {
  std::uint64_t maxArchiveBytes = std::uint64_t{256} << 20;  // the zip file itself
  std::uint64_t maxEntries = 10'000;
  std::uint64_t maxDeclaredEntryBytes = std::uint64_t{512} << 20;  // any entry, as declared
  std::uint64_t maxDeclaredTotalBytes = std::uint64_t{2} << 30;    // all entries, as declared
  // Declared size over compressed size, for entries of at least ratioFloorBytes (deflate reaches
  // about 1000 on runs of one byte; text compresses 3 to 10 times).
  double maxDeclaredRatio = 1000.0;
  std::uint64_t ratioFloorBytes = std::uint64_t{1} << 20;
  // Entries read: each, and all of them together (counted as decompressed), and their ratio.
  std::uint64_t maxReadEntryBytes = std::uint64_t{1} << 20;
  std::uint64_t maxReadTotalBytes = std::uint64_t{16} << 20;
  double maxReadRatio = 200.0;
  std::uint64_t readRatioFloorBytes = std::uint64_t{64} << 10;
};

// What is wrong and where: "ARCHIVE: entry ENTRY: problem" (or "ARCHIVE: problem").
class ArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ArchiveEntry {
  std::uint64_t index = 0;  // libzip's index
  std::string name;         // normalized: '/' separators, no leading "./"
  bool directory = false;   // a name ending in '/'
  std::uint64_t size = 0;   // declared uncompressed size
  std::uint64_t compressedSize = 0;
};

class ZipArchive {
 public:
  // Throws ArchiveError for a file that is missing, larger than maxArchiveBytes, not a zip,
  // corrupt, or holding an entry the limits refuse.
  static ZipArchive openFile(const std::filesystem::path& file, const ArchiveLimits& limits = {});
  // The same on bytes in memory (the fuzz target); `label` names the archive in messages. The
  // bytes must outlive the archive.
  static ZipArchive openMemory(std::string_view bytes, const std::string& label,
                               const ArchiveLimits& limits = {});

  ZipArchive(ZipArchive&&) noexcept;
  ZipArchive& operator=(ZipArchive&&) noexcept;
  ~ZipArchive();

  const std::string& label() const { return label_; }
  // Every entry, in central-directory order, directories included.
  const std::vector<ArchiveEntry>& entries() const { return entries_; }
  // Decompresses one entry (a file). Throws ArchiveError for a read that fails (CRC, data),
  // an unsupported compression method, or bytes beyond a read limit.
  std::string read(const ArchiveEntry& entry);

 private:
  struct Handle;
  ZipArchive(::zip* zip, std::string label, const ArchiveLimits& limits);
  void checkEntries();

  std::unique_ptr<Handle> handle_;
  std::string label_;
  ArchiveLimits limits_;
  std::vector<ArchiveEntry> entries_;
  std::uint64_t bytesRead_ = 0;
};

// The normalized form of an entry name ('\' read as '/', a leading "./" dropped), or an empty
// string with `problem` set where the name could escape the extraction folder or is not a plain
// relative path. Exposed for tests.
std::string normalizeEntryName(std::string_view raw, std::string& problem);

}  // namespace truelight::grading
