#include "truelight/scenes/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string_view>

#include "truelight/scenes/limits.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

const char* whatItIs(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a named pipe (FIFO)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string readInputFile(const std::filesystem::path& file, const InputFileRules& rules) {
  const auto fail = [&](const std::string& problem) -> std::string {
    throw InputFileError(file, problem);
  };
  // O_NONBLOCK: opening a named pipe would otherwise wait for a writer before fstat can refuse it.
  const FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.get() < 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) return fail("no such " + rules.kind + " file");
    return fail("cannot open the " + rules.kind + " file: " + std::strerror(error));
  }
  struct stat status {};
  if (::fstat(fd.get(), &status) != 0) {
    return fail("cannot read the " + rules.kind + " file: " + std::strerror(errno));
  }
  if (!S_ISREG(status.st_mode)) {
    const bool vowel = !rules.kind.empty() &&
                       std::string_view("aeiou").find(rules.kind[0]) != std::string_view::npos;
    return fail(std::string("is ") + whatItIs(status.st_mode) + ", not " + (vowel ? "an " : "a ") +
                rules.kind + " file (only regular files are read)");
  }
  const auto tooLarge = [&](const std::string& size) {
    return fail("is " + size + ", over the limit of " + byteCountText(rules.maxBytes) + " for " +
                rules.kind + " files (" + rules.limitVariable + " raises it)");
  };
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (size > rules.maxBytes) return tooLarge(byteCountText(size));
  std::string bytes(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  // One byte more than the size fstat gave tells a file that grows while it is read.
  char extra = 0;
  while (true) {
    char* target = done < bytes.size() ? bytes.data() + done : &extra;
    const std::size_t wanted = done < bytes.size() ? bytes.size() - done : 1;
    const ssize_t got = ::read(fd.get(), target, wanted);
    if (got < 0) {
      if (errno == EINTR) continue;
      return fail("cannot read the " + rules.kind + " file: " + std::strerror(errno));
    }
    if (got == 0) break;
    if (done >= bytes.size()) {
      if (bytes.size() + 1 > rules.maxBytes) return tooLarge("more than " + byteCountText(size));
      bytes.push_back(extra);
    }
    done += static_cast<std::size_t>(got);
  }
  bytes.resize(done);
  return bytes;
}

}  // namespace truelight::scenes
