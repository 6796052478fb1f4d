// A folder that is built beside its destination and swapped into place whole (a sweep's results
// and charts): readers of the destination see the old folder or the new one, never a mix of the
// two, and a command interrupted while building it leaves the destination as it was. The
// staging folder ".NAME.staging-XXXXXXXXXXXXXXXX" is a sibling of the destination (the same file
// system, so that the swap is a rename), created with mode 0700 and registered with the
// interrupt cleanup until the swap is done.
#pragma once

#include <filesystem>

#include "truelight/files/interrupt_cleanup.hpp"

namespace truelight::files {

class StagedFolder {
 public:
  // `destination` need not exist; a symbolic link there is resolved first (the folder it names
  // is replaced, not the link). Throws FileWriteError.
  explicit StagedFolder(const std::filesystem::path& destination);
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  ~StagedFolder();  // removes the staging folder unless committed

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& destination() const { return destination_; }

  // Puts the staging folder at the destination: exchanged atomically with a folder already there
  // (renameat2 RENAME_EXCHANGE; where the file system cannot, the old one is moved aside first),
  // whose content is then removed. Throws FileWriteError.
  void commit();

 private:
  std::filesystem::path destination_;
  std::filesystem::path staging_;
  TemporaryId id_ = 0;
};

}  // namespace truelight::files
