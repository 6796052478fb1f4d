// Reading an input file whole, within a limit: only a regular file is read (not a folder, a FIFO,
// a device such as /dev/zero or a socket), and one larger than the limit is refused from its
// size before anything is read; a file that grows while it is read is cut at the limit + 1 byte
// and refused too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace truelight::files {

// An input file that cannot be used: the message names the file and the problem.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The limit for the JSON files truelight reads beside scenes (suites, thresholds, sweep
// configurations): 4 MiB, or the environment's TRUELIGHT_MAX_JSON_BYTES (a byte count, with an
// optional K, M or G suffix).
inline constexpr std::size_t kDefaultMaxJsonBytes = std::size_t{4} << 20;
std::size_t maxJsonBytes();

// The limit for a sweep folder's results.json and charts.json (a sweep of thousands of points
// writes megabytes): 64 MiB, or TRUELIGHT_MAX_RESULTS_BYTES.
inline constexpr std::size_t kDefaultMaxResultsBytes = std::size_t{64} << 20;
std::size_t maxResultsBytes();

// What reading a file within a limit found, for callers that word its problems their own way
// (readBoundedFile below; scenes' input files): the one place that opens, checks and reads.
struct RegularFileRead {
  enum class Outcome { kRead, kCannotOpen, kNotRegular, kTooLarge, kCannotRead };
  Outcome outcome = Outcome::kRead;
  std::string content;  // kRead: the file's bytes
  int error = 0;        // kCannotOpen, kCannotRead: errno
  std::string type;     // kNotRegular: what it is instead ("a folder", "a named pipe (FIFO)", ...)
  // kTooLarge: the size fstat gave, and whether the file grew past the limit while it was read
  // (its size then is more than `size`, how much more unknown).
  std::uint64_t size = 0;
  bool grew = false;
};

// Opens `file` without waiting (a FIFO with no writer), refuses what is not a regular file from
// fstat and a file over `limit` bytes from its size, both before reading anything, then reads it
// whole, refusing it when it grows past `limit` on the way. Throws nothing of its own.
RegularFileRead readRegularFile(const std::filesystem::path& file, std::uint64_t limit);

// A byte count "1048576", "512K", "64M", "2G" (powers of 1024); throws std::invalid_argument.
std::size_t parseByteCount(const std::string& text);

// The content of `file`. `what` says what it is in messages ("the suite file"). Throws
// InputFileError: "FILE: cannot read WHAT: reason", "FILE: WHAT is N bytes, over the limit of L
// bytes (ENV_VAR)", "FILE: WHAT is not a regular file (a folder)".
std::string readBoundedFile(const std::filesystem::path& file, std::size_t limit,
                            const std::string& what);

}  // namespace truelight::files
