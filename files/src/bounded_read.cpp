#include "truelight/files/bounded_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace truelight::files {

namespace {

const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a pipe";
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

std::string readBoundedFile(const std::filesystem::path& file, std::size_t limit,
                            const std::string& what) {
  // O_NONBLOCK: opening a FIFO with no writer would otherwise wait for one.
  const Descriptor fd(open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
  if (fd.get() < 0) {
    throw InputFileError(file.string() + ": cannot read " + what + ": " + std::strerror(errno));
  }
  struct stat info {};
  if (fstat(fd.get(), &info) != 0) {
    throw InputFileError(file.string() + ": cannot read " + what + ": " + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputFileError(file.string() + ": " + what + " is " + kindOf(info.st_mode) +
                         ", not a file");
  }
  const auto tooLarge = [&](const std::string& size) {
    return InputFileError(file.string() + ": " + what + " is " + size +
                          " bytes, over the limit of " + std::to_string(limit) +
                          " bytes (docs/SECURITY.md says how to raise it)");
  };
  if (static_cast<unsigned long long>(info.st_size) > limit) {
    throw tooLarge(std::to_string(info.st_size));
  }
  std::string content(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == content.size()) {
      if (content.size() > limit) throw tooLarge("more than " + std::to_string(limit));
      content.resize(std::min(limit + 1, std::max<std::size_t>(content.size() * 2, 4096)));
    }
    const ssize_t n = read(fd.get(), content.data() + got, content.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw InputFileError(file.string() + ": cannot read " + what + ": " + std::strerror(errno));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  content.resize(got);
  if (got > limit) throw tooLarge("more than " + std::to_string(limit));
  return content;
}

}  // namespace truelight::files
