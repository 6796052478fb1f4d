// Files for the tests that read real files: a private folder per test (several test processes
// run at once on one machine), a file's bytes, and helpers to lay out binary data.
#pragma once

#include <cstring>
#include <string>

#include "truelight/test_support/temp_folder.hpp"

namespace truelight::scenes::test_files {

// A private folder per test, removed with it, and a file's bytes (shared with the tests of
// files and images).
using test_support::readFileBytes;
using test_support::TempFolder;

// The header of the smallest ASCII PLY model: 3 vertices (x, y, z) and `faceCount` faces with
// `indexType` indices.
inline std::string asciiTriangleHeader(int faceCount = 1, const std::string& indexType = "int") {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face " +
         std::to_string(faceCount) + "\nproperty list uchar " + indexType +
         " vertex_indices\nend_header\n";
}

inline const std::string kAsciiTriangleVertices = "0 0 0\n1 0 0\n0 1 0\n";

// That model whole: its vertices (0 0 0), (1 0 0), (0 1 0), then `faces` (the face lines, as
// written).
inline std::string asciiTrianglePly(int faceCount, const std::string& faces,
                                    const std::string& indexType = "int") {
  return asciiTriangleHeader(faceCount, indexType) + kAsciiTriangleVertices + faces;
}

// Appends the bytes of `value` as this (little-endian) machine holds them.
template <typename T>
void put(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

// Appends the bytes of `value` most significant first.
template <typename T>
void putBigEndian(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  for (std::size_t i = sizeof(T); i-- > 0;) bytes += raw[i];
}

}  // namespace truelight::scenes::test_files
