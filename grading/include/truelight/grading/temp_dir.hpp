// A private temporary folder (mode 0700, made by mkdtemp under the system's temporary folder),
// removed with everything in it when the object goes away.
#pragma once

#include <filesystem>
#include <string>

namespace truelight::grading {

class TempDir {
 public:
  // Throws std::runtime_error naming the folder where none can be made.
  explicit TempDir(const std::string& prefix = "truelight-grade");
  ~TempDir();
  TempDir(TempDir&& other) noexcept;
  TempDir& operator=(TempDir&& other) noexcept;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  void remove() noexcept;
  std::filesystem::path path_;
};

}  // namespace truelight::grading
