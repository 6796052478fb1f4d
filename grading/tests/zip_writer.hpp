// Real zip files for the tests, written by libzip's own writer: names as given (even hostile
// ones, which libzip writes as they are), Unix modes (links), compression and encryption.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace truelight::grading::testing {

struct ZipEntrySpec {
  std::string name;
  std::string bytes;
  bool directory = false;
  std::uint32_t unixMode = 0;  // 0: none written
  bool store = false;          // no compression
  bool encrypt = false;        // AES-256 with a password
};

// Writes the entries into a new zip file (replacing one there).
void writeZip(const std::filesystem::path& file, const std::vector<ZipEntrySpec>& entries);

// The six shader files of raster_gl/shaders under `folder/` ("" : the top).
std::vector<ZipEntrySpec> projectShaders(const std::string& folder);

std::string readFile(const std::filesystem::path& file);

}  // namespace truelight::grading::testing
