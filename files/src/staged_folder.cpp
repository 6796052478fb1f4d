#include "truelight/files/staged_folder.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "truelight/files/atomic_file.hpp"

namespace truelight::files {

namespace fs = std::filesystem;

namespace {

std::string randomSuffix() {
  unsigned long long value = 0;
  while (getrandom(&value, sizeof value, 0) != static_cast<ssize_t>(sizeof value)) {
    if (errno != EINTR)
      throw FileWriteError(std::string("no random bytes: ") + std::strerror(errno));
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", value);
  return text;
}

// A new, empty folder ".NAME.KIND-XXXX" beside `destination`, mode 0700. The caller holds the lock.
fs::path makeSibling(const fs::path& destination, const char* kind) {
  const fs::path dir = destination.has_parent_path() ? destination.parent_path() : fs::path(".");
  const std::string stem = destination.filename().string().substr(0, 200);
  for (int attempt = 0;; ++attempt) {
    fs::path candidate = dir / ("." + stem + "." + kind + "-" + randomSuffix());
    if (mkdir(candidate.c_str(), 0700) == 0) return candidate;
    if (errno != EEXIST || attempt >= 16) {
      throw FileWriteError(destination.string() + ": cannot create a folder in " + dir.string() +
                           ": " + std::strerror(errno));
    }
  }
}

// The destination itself, or the folder a symbolic link there names.
fs::path resolveDestination(const fs::path& destination) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(destination, ec))) {
    const fs::path resolved = fs::canonical(destination, ec);
    if (ec) {
      throw FileWriteError(destination.string() + ": a symbolic link to nowhere: " + ec.message());
    }
    return resolved;
  }
  return destination;
}

}  // namespace

StagedFolder::StagedFolder(const fs::path& destination)
    : destination_(resolveDestination(destination)) {
  if (destination_.filename().empty() || destination_.filename() == "." ||
      destination_.filename() == "..") {
    destination_ = fs::absolute(destination_).lexically_normal();
    if (destination_.filename().empty()) destination_ = destination_.parent_path();
  }
  processUmask();  // read before the lock is taken
  const CleanupLock lock = lockCleanup();
  staging_ = makeSibling(destination_, "staging");
  id_ = addTemporary(lock, staging_, true);
}

StagedFolder::~StagedFolder() {
  if (id_ == 0) return;
  const CleanupLock lock = lockCleanup();
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  dropTemporary(lock, id_);
}

void StagedFolder::commit() {
  if (id_ == 0) throw FileWriteError(destination_.string() + ": committed twice");
  if (chmod(staging_.c_str(), 0777u & ~processUmask()) != 0) {
    throw FileWriteError(staging_.string() + ": cannot set its mode: " + std::strerror(errno));
  }
  const CleanupLock lock = lockCleanup();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(destination_, ec))) {
    if (std::rename(staging_.c_str(), destination_.c_str()) != 0) {
      throw FileWriteError(destination_.string() +
                           ": cannot move the new folder into place: " + std::strerror(errno));
    }
    dropTemporary(lock, id_);
    id_ = 0;
    return;
  }
  // After the exchange the staging path names the old folder: still registered, so an
  // interruption while it is being removed removes the rest.
  if (renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) != 0) {
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) {
      throw FileWriteError(destination_.string() +
                           ": cannot swap the new folder into place: " + std::strerror(errno));
    }
    const fs::path aside = makeSibling(destination_, "old");
    const TemporaryId asideId = addTemporary(lock, aside, true);
    if (std::rename(destination_.c_str(), aside.c_str()) != 0 ||
        std::rename(staging_.c_str(), destination_.c_str()) != 0) {
      throw FileWriteError(destination_.string() +
                           ": cannot move the new folder into place: " + std::strerror(errno));
    }
    fs::remove_all(aside, ec);
    dropTemporary(lock, asideId);
    dropTemporary(lock, id_);
    id_ = 0;
    return;
  }
  fs::remove_all(staging_, ec);
  dropTemporary(lock, id_);
  id_ = 0;
}

}  // namespace truelight::files
