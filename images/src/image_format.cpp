#include "image_format.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include "truelight/images/layered_image.hpp"

namespace truelight::images::detail {
namespace {

using namespace std::string_view_literals;

// The first bytes of `file`: enough for every signature below.
std::string firstBytes(const std::filesystem::path& file) {
  const auto close = [](std::FILE* f) { std::fclose(f); };
  const std::unique_ptr<std::FILE, decltype(close)> in(std::fopen(file.c_str(), "rb"), close);
  if (!in) throw ImageIoError(file.string() + ": cannot read: " + std::strerror(errno));
  std::string bytes(12, '\0');
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), in.get()));
  if (std::ferror(in.get()) != 0) {
    throw ImageIoError(file.string() + ": cannot read: " + std::strerror(errno));
  }
  if (bytes.empty()) throw ImageIoError(file.string() + ": cannot read: the file is empty");
  return bytes;
}

bool startsWith(std::string_view bytes, std::string_view magic) {
  return bytes.substr(0, magic.size()) == magic;
}

// The formats users may give by mistake, named in the message.
std::string otherFormat(std::string_view b) {
  if (startsWith(b, "\xFF\xD8\xFF"sv)) return "a JPEG file";
  if (startsWith(b, "II*\0"sv) || startsWith(b, "MM\0*"sv)) return "a TIFF file";
  if (startsWith(b, "BM"sv)) return "a BMP file";
  if (startsWith(b, "GIF8"sv)) return "a GIF file";
  if (startsWith(b, "RIFF"sv) && b.substr(8, 4) == "WEBP"sv) return "a WebP file";
  if (startsWith(b, "#?RADIANCE"sv) || startsWith(b, "#?RGBE"sv)) return "a Radiance HDR file";
  if (startsWith(b, "8BPS"sv)) return "a Photoshop file";
  return "";
}

}  // namespace

SniffedFormat sniffImageFormat(const std::filesystem::path& file) {
  const std::string bytes = firstBytes(file);
  if (startsWith(bytes, "\x89PNG\r\n\x1a\n"sv)) return {ImageFormat::kPng, ""};
  if (startsWith(bytes, "\x76\x2f\x31\x01"sv)) return {ImageFormat::kOpenExr, ""};
  return {ImageFormat::kOther, otherFormat(bytes)};
}

std::string unsupportedFormatMessage(const std::filesystem::path& file, const std::string& what) {
  return file.string() + ": unsupported image format" + (what.empty() ? "" : ": " + what) +
         " (truelight reads OpenEXR and PNG)";
}

}  // namespace truelight::images::detail
