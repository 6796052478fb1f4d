// Files for the tests of files, images and scenes that read and write real files: a private
// folder per test (several test processes run at once on one machine: ctest runs every test in
// its own), removed with it, and the bytes of a file read back.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

namespace truelight::test_support {

class TempFolder {
 public:
  // A new folder "truelight_PREFIX_XXXXXX" (mkdtemp: unique, mode 0700) in the temporary folder.
  explicit TempFolder(std::string_view prefix = "test") {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("truelight_" + std::string(prefix) + "_XXXXXX"))
            .string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(std::string_view name) const { return path_ / name; }

  // Writes `bytes` to the file `name` in the folder (its folders made first); returns its path.
  std::filesystem::path write(std::string_view name, std::string_view bytes) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

// Every byte of `file` ("" where it cannot be opened).
inline std::string readFileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace truelight::test_support
