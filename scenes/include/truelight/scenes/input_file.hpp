// Reading a file that a stranger may have written: only a regular file is read (a directory, a
// named pipe or a device such as /dev/zero is refused by what it is, before anything is read),
// and only up to a limit (a larger file is refused from its size, without reading it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {

struct InputFileRules {
  std::string kind;  // "scene", "image", "model": named in messages ("no such image file")
  std::uint64_t maxBytes = 0;
  std::string limitVariable;  // the environment variable that raises maxBytes, for messages
};

// An AssetError ("FILE: problem") that also keeps the problem alone.
class InputFileError : public AssetError {
 public:
  InputFileError(const std::filesystem::path& file, std::string problem)
      : AssetError(file.string() + ": " + problem), problem_(std::move(problem)) {}
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

// The file's bytes. Throws InputFileError: no such file, not a regular file (and what it is
// instead), larger than rules.maxBytes, or unreadable.
std::string readInputFile(const std::filesystem::path& file, const InputFileRules& rules);

}  // namespace truelight::scenes
