// Which format an image file holds, told by its first bytes (never by its name's extension),
// and the message for the formats truelight does not read.
#pragma once

#include <filesystem>
#include <string>

namespace truelight::images::detail {

enum class ImageFormat { kPng, kOpenExr, kOther };

struct SniffedFormat {
  ImageFormat format = ImageFormat::kOther;
  // For kOther, what the first bytes tell ("a JPEG file"), or "" for nothing known.
  std::string name;
};

// Throws ImageIoError naming `file` when it cannot be opened or read, or is empty.
SniffedFormat sniffImageFormat(const std::filesystem::path& file);

// "FILE: unsupported image format: WHAT (truelight reads OpenEXR and PNG)", without ": WHAT"
// when `what` is empty.
std::string unsupportedFormatMessage(const std::filesystem::path& file, const std::string& what);

}  // namespace truelight::images::detail
