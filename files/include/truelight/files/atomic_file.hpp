// Every file truelight writes is written this way: into a temporary file of its own in the
// destination's folder, created with O_CREAT | O_EXCL | O_NOFOLLOW and mode 0600 (a file or a
// symbolic link already at that name is never opened, followed or shared with another run),
// then given the umask's mode and renamed onto the destination, which replaces whatever is
// there, a symbolic link included, without following it. Until then the temporary is
// registered with the interrupt cleanup (interrupt_cleanup.hpp); an error or an exception
// removes it. Readers of the destination see the old file or the new one, never a part.
// (Atomic against interruption and errors, not against a power cut: nothing is fsync'ed.)
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "truelight/files/interrupt_cleanup.hpp"

namespace truelight::files {

// A file could not be written; the message names it and the reason.
class FileWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // Creates the temporary ".NAME.XXXXXXXXXXXXXXXX.tmp" (16 random hex digits) beside `target`.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary unless committed

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporaryPath() const { return temporary_; }
  int descriptor() const { return fd_; }

  void write(std::string_view bytes);
  // Writes at `offset` without moving the file position (OpenEXR seeks back to its offsets).
  void writeAt(std::string_view bytes, std::uint64_t offset);
  // Closes the temporary and renames it onto the target. Throws FileWriteError (and removes it).
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what, int error);
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int fd_ = -1;
  TemporaryId id_ = 0;
};

// The whole of `bytes` written to `target` through an AtomicFile.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

// The process's umask, read once without changing it; the mode new files get (0666 without it).
unsigned processUmask();
unsigned defaultFileMode();

}  // namespace truelight::files
