#include "truelight/files/bounded_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <utility>

namespace truelight::files {

namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::size_t parseByteCount(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const std::string suffix = text.substr(digits);
  int shift = 0;
  if (suffix == "K" || suffix == "k") {
    shift = 10;
  } else if (suffix == "M" || suffix == "m") {
    shift = 20;
  } else if (suffix == "G" || suffix == "g") {
    shift = 30;
  } else if (!suffix.empty()) {
    throw std::invalid_argument("'" + text +
                                "': expected a byte count such as 1048576, 512K, 64M, 2G");
  }
  if (digits == 0 || digits > 15) {
    throw std::invalid_argument("'" + text +
                                "': expected a byte count such as 1048576, 512K, 64M, 2G");
  }
  const unsigned long long value = std::stoull(text.substr(0, digits));
  if (value > (std::numeric_limits<std::size_t>::max() >> shift)) {
    throw std::invalid_argument("'" + text + "': too large");
  }
  return static_cast<std::size_t>(value) << shift;
}

namespace {

std::size_t limitFromEnvironment(const char* variable, std::size_t fallback) {
  const char* value = std::getenv(variable);
  if (value == nullptr || *value == '\0') return fallback;
  try {
    return parseByteCount(value);
  } catch (const std::invalid_argument& e) {
    throw InputFileError(std::string(variable) + " " + e.what());
  }
}

}  // namespace

std::size_t maxJsonBytes() {
  return limitFromEnvironment("TRUELIGHT_MAX_JSON_BYTES", kDefaultMaxJsonBytes);
}

std::size_t maxResultsBytes() {
  return limitFromEnvironment("TRUELIGHT_MAX_RESULTS_BYTES", kDefaultMaxResultsBytes);
}

RegularFileRead readRegularFile(const std::filesystem::path& file, std::uint64_t limit) {
  RegularFileRead r;
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one.
  const Descriptor fd(open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  struct stat info {};
  if (fd.get() < 0 || fstat(fd.get(), &info) != 0) {
    r.outcome = RegularFileRead::Outcome::kCannotOpen;
    r.error = errno;
    return r;
  }
  if (!S_ISREG(info.st_mode)) {
    r.outcome = RegularFileRead::Outcome::kNotRegular;
    r.type = kindOf(info.st_mode);
    return r;
  }
  r.size = static_cast<std::uint64_t>(info.st_size);
  if (r.size > limit) {
    r.outcome = RegularFileRead::Outcome::kTooLarge;
    return r;
  }
  // The size fstat gave, and one byte more: a file that grows while it is read shows it.
  r.content.assign(static_cast<std::size_t>(r.size) + 1, '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == r.content.size()) {
      if (got > limit) {
        r.outcome = RegularFileRead::Outcome::kTooLarge;
        r.grew = true;
        r.content.clear();
        return r;
      }
      // got <= limit here, so limit + 1 does not wrap.
      r.content.resize(std::min<std::uint64_t>(limit + 1, std::max<std::size_t>(got * 2, 4096)));
    }
    const ssize_t n = read(fd.get(), r.content.data() + got, r.content.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      r.outcome = RegularFileRead::Outcome::kCannotRead;
      r.error = errno;
      r.content.clear();
      return r;
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  r.content.resize(got);
  if (got > limit) {
    r.outcome = RegularFileRead::Outcome::kTooLarge;
    r.grew = true;
    r.content.clear();
  }
  return r;
}

std::string readBoundedFile(const std::filesystem::path& file, std::size_t limit,
                            const std::string& what) {
  RegularFileRead r = readRegularFile(file, limit);
  const std::string name = file.string();
  switch (r.outcome) {
    case RegularFileRead::Outcome::kRead:
      return std::move(r.content);
    case RegularFileRead::Outcome::kCannotOpen:
    case RegularFileRead::Outcome::kCannotRead:
      throw InputFileError(name + ": cannot read " + what + ": " + std::strerror(r.error));
    case RegularFileRead::Outcome::kNotRegular:
      throw InputFileError(name + ": " + what + " is " + r.type + ", not a file");
    case RegularFileRead::Outcome::kTooLarge:
      break;
  }
  const std::string size = r.grew ? "more than " + std::to_string(limit) : std::to_string(r.size);
  throw InputFileError(name + ": " + what + " is " + size + " bytes, over the limit of " +
                       std::to_string(limit) + " bytes (docs/SECURITY.md says how to raise it)");
}

}  // namespace truelight::files
