#include "truelight/files/atomic_file.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace truelight::files {

namespace {

std::string randomHex() {
  unsigned char bytes[8] = {};
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = getrandom(bytes + got, sizeof bytes - got, 0);
    if (n > 0) {
      got += static_cast<std::size_t>(n);
    } else if (errno != EINTR) {
      throw FileWriteError(std::string("no random bytes for a temporary name: ") +
                           std::strerror(errno));
    }
  }
  static const char* const kDigits = "0123456789abcdef";
  std::string hex;
  for (const unsigned char b : bytes) {
    hex += kDigits[b >> 4];
    hex += kDigits[b & 15];
  }
  return hex;
}

// The umask from /proc/self/status (Linux 4.7 and later): umask() itself can only be read by
// setting it, which would race with the threads creating files.
unsigned readUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      return static_cast<unsigned>(std::stoul(line.substr(6), nullptr, 8)) & 0777u;
    }
  }
  return 022;
}

}  // namespace

unsigned processUmask() {
  static const unsigned mask = readUmask();
  return mask;
}

unsigned defaultFileMode() {
  return 0666u & ~processUmask();
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  const std::filesystem::path dir =
      target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
  // A name too long for the folder is shortened; the random part keeps it unique.
  const std::string stem = target_.filename().string().substr(0, 200);
  processUmask();  // read before the lock is taken
  const CleanupLock lock = lockCleanup();
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temporary_ = dir / ("." + stem + "." + randomHex() + ".tmp");
    fd_ = open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd_ < 0 && (errno != EEXIST || attempt >= 16)) {
      throw FileWriteError(target_.string() + ": cannot create a file in " + dir.string() + ": " +
                           std::strerror(errno));
    }
  }
  id_ = addTemporary(lock, temporary_, false);
}

AtomicFile::~AtomicFile() {
  discard();
}

void AtomicFile::discard() noexcept {
  if (fd_ < 0 && id_ == 0) return;
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  const CleanupLock lock = lockCleanup();
  unlink(temporary_.c_str());
  dropTemporary(lock, id_);
  id_ = 0;
}

void AtomicFile::fail(const std::string& what, int error) {
  discard();
  throw FileWriteError(target_.string() + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(std::string_view bytes) {
  if (fd_ < 0) throw FileWriteError(target_.string() + ": written after it was closed");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void AtomicFile::writeAt(std::string_view bytes, std::uint64_t offset) {
  if (fd_ < 0) throw FileWriteError(target_.string() + ": written after it was closed");
  while (!bytes.empty()) {
    const ssize_t n = pwrite(fd_, bytes.data(), bytes.size(), static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : ENOSPC);
    bytes.remove_prefix(static_cast<std::size_t>(n));
    offset += static_cast<std::uint64_t>(n);
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) throw FileWriteError(target_.string() + ": committed twice");
  if (fchmod(fd_, defaultFileMode()) != 0) fail("cannot set its mode", errno);
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) fail("cannot complete it", errno);
  const CleanupLock lock = lockCleanup();
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    unlink(temporary_.c_str());
    dropTemporary(lock, id_);
    id_ = 0;
    throw FileWriteError(target_.string() +
                         ": cannot move the written file into place: " + std::strerror(error));
  }
  dropTemporary(lock, id_);
  id_ = 0;
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.write(bytes);
  file.commit();
}

}  // namespace truelight::files
