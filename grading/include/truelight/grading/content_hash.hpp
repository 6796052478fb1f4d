// SHA-256 (OpenSSL) of bytes, files and loaded scenes: the keys of the reference cache and the
// identity of a probe set in a class summary.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "truelight/scenes/scene.hpp"

namespace truelight::grading {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  std::string hex();  // the digest, lowercase hexadecimal; the object is then spent

 private:
  struct Context;
  std::unique_ptr<Context> context_;
};

std::string sha256Hex(std::string_view bytes);
// Throws std::runtime_error naming a file that cannot be read.
std::string fileSha256(const std::filesystem::path& file);

// What a render of `scene` depends on: its file's bytes, and what the file names and the loader
// read (every texture level and cubemap face, every mesh's vertices and indices).
std::string sceneContentHash(const scenes::Scene& scene);

}  // namespace truelight::grading
