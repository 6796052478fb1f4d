#include "exr_header.hpp"

#include <cstdint>
#include <optional>
#include <string>

#include "message_text.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

constexpr std::uint32_t kTiledFlag = 0x200;
constexpr std::uint32_t kLongNamesFlag = 0x400;
constexpr std::uint32_t kDeepFlag = 0x800;
constexpr std::uint32_t kMultiPartFlag = 0x1000;
constexpr int kMaxAttributes = 1024;
// OpenEXR sizes its line buffers by the channels: more than this many are refused.
constexpr int kMaxChannels = 64;

// The value sizes of OpenEXR's fixed-size attribute types. OpenEXR 3.1 reads such a value
// without looking at its declared size, so a declared size that differs would make it read the
// rest of the header from another place than the walk did.
std::optional<std::size_t> fixedSize(std::string_view type) {
  static const std::pair<std::string_view, std::size_t> kSizes[] = {
      {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
      {"compression", 1}, {"double", 8},   {"envmap", 1},
      {"float", 4},       {"int", 4},      {"keycode", 28},
      {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
      {"m44f", 64},       {"m44d", 128},   {"rational", 8},
      {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
      {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
      {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
  for (const auto& [name, size] : kSizes) {
    if (name == type) return size;
  }
  return std::nullopt;
}

[[noreturn]] void invalid(const std::string& problem) {
  throw AssetError("not a valid EXR: " + problem);
}

std::uint32_t littleEndian32(std::string_view bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (int i = 3; i >= 0; --i) {
    value = (value << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  }
  return value;
}

// Scan lines in one chunk, by compression (OpenEXR's file layout).
int linesPerChunk(int compression) {
  switch (compression) {
    case 0:  // none
    case 1:  // RLE
    case 2:  // ZIPS
      return 1;
    case 3:  // ZIP
    case 5:  // PXR24
      return 16;
    case 4:  // PIZ
    case 6:  // B44
    case 7:  // B44A
    case 8:  // DWAA
      return 32;
    case 9:  // DWAB
      return 256;
    default:
      invalid("unknown compression " + std::to_string(compression));
  }
}

class HeaderWalk {
 public:
  explicit HeaderWalk(std::string_view bytes) : bytes_(bytes) {}

  ExrLayout run() {
    if (bytes_.size() < 8) invalid("the file ends inside its first 8 bytes");
    const std::uint32_t version = littleEndian32(bytes_, 4);
    if ((version & 0xff) != 2) invalid("file format version " + std::to_string(version & 0xff));
    if ((version & kMultiPartFlag) != 0) {
      throw AssetError("multi-part EXR files are not read as textures (save a single part)");
    }
    if ((version & kDeepFlag) != 0) throw AssetError("deep EXR files are not textures");
    tiled_ = (version & kTiledFlag) != 0;
    maxName_ = (version & kLongNamesFlag) != 0 ? 255 : 31;
    at_ = 8;
    for (int count = 0; !atHeaderEnd(); ++count) {
      if (count == kMaxAttributes)
        invalid("more than " + std::to_string(kMaxAttributes) + " attributes");
      readAttribute();
    }
    ++at_;  // the header's terminating 0
    return layout();
  }

 private:
  bool atHeaderEnd() const {
    if (at_ >= bytes_.size()) invalid("the file ends inside its header (truncated?)");
    return bytes_[at_] == '\0';
  }

  std::string_view text() {
    const std::size_t end = bytes_.find('\0', at_);
    if (end == std::string_view::npos) invalid("the file ends inside its header (truncated?)");
    if (end - at_ > maxName_) {
      invalid("an attribute name or type of more than " + std::to_string(maxName_) +
              " characters at byte " + std::to_string(at_));
    }
    const std::string_view value = bytes_.substr(at_, end - at_);
    at_ = end + 1;
    return value;
  }

  void readAttribute() {
    const std::size_t start = at_;
    const std::string_view name = text();
    const std::string_view type = text();
    if (bytes_.size() - at_ < 4) invalid("the file ends inside its header (truncated?)");
    const auto size = static_cast<std::int32_t>(littleEndian32(bytes_, at_));
    at_ += 4;
    if (size < 0 || static_cast<std::size_t>(size) > bytes_.size() - at_) {
      invalid("attribute " + quotedText(name) + " at byte " + std::to_string(start) + " declares " +
              std::to_string(size) + " bytes, but the file has " +
              std::to_string(bytes_.size() - at_) + " after it (truncated?)");
    }
    const std::string_view value = bytes_.substr(at_, static_cast<std::size_t>(size));
    at_ += static_cast<std::size_t>(size);
    checkValue(name, type, value);
    if (name == "dataWindow") {
      if (type != "box2i" || value.size() != 16) invalid("dataWindow is not a box2i");
      for (int i = 0; i < 4; ++i) {
        window_[i] =
            static_cast<std::int32_t>(littleEndian32(value, 4 * static_cast<std::size_t>(i)));
      }
      hasWindow_ = true;
    } else if (name == "compression") {
      if (type != "compression" || value.size() != 1) invalid("compression is not a compression");
      compression_ = static_cast<unsigned char>(value[0]);
    } else if (name == "tiles") {
      if (type != "tiledesc" || value.size() != 9) invalid("tiles is not a tiledesc");
      tileWidth_ = littleEndian32(value, 0);
      tileHeight_ = littleEndian32(value, 4);
      hasTiles_ = true;
    }
  }

  // The value must be exactly what OpenEXR will read for its type, and hold no length that
  // OpenEXR would allocate before reading.
  void checkValue(std::string_view name, std::string_view type, std::string_view value) const {
    const auto bad = [&](const std::string& problem) {
      invalid("attribute " + quotedText(name) + " (" + quotedText(type) + "): " + problem);
    };
    if (const auto size = fixedSize(type)) {
      if (value.size() != *size) {
        bad("declares " + std::to_string(value.size()) + " bytes; its type has " +
            std::to_string(*size));
      }
    } else if (type == "chlist") {
      checkChannelList(value, bad);
    } else if (type == "stringvector") {
      // Each string: a 4-byte length, then the characters.
      for (std::size_t at = 0; at < value.size();) {
        if (value.size() - at < 4) bad("a string's length is cut");
        const auto length = static_cast<std::int32_t>(littleEndian32(value, at));
        at += 4;
        if (length < 0 || static_cast<std::size_t>(length) > value.size() - at) {
          bad("a string of " + std::to_string(length) + " bytes in " +
              std::to_string(value.size() - at) + " left");
        }
        at += static_cast<std::size_t>(length);
      }
    } else if (type == "preview") {
      if (value.size() < 8) bad("its size is cut");
      const std::uint64_t texels =
          std::uint64_t{littleEndian32(value, 0)} * littleEndian32(value, 4);
      if (texels * 4 != value.size() - 8) bad("its pixels do not match its size");
    } else if (type == "idmanifest") {
      bad("ID manifests are not read");  // a compressed value that OpenEXR inflates
    }
  }

  // Names, each followed by 16 bytes (type, linearity, reserved, x and y sampling), then 0.
  template <typename Bad>
  void checkChannelList(std::string_view value, const Bad& bad) const {
    std::size_t at = 0;
    for (int count = 0;; ++count) {
      if (at >= value.size()) bad("the channel list is cut");
      if (value[at] == '\0') {
        if (at + 1 != value.size()) bad("bytes after the channel list");
        return;
      }
      if (count == kMaxChannels) bad("more than " + std::to_string(kMaxChannels) + " channels");
      const std::size_t end = value.find('\0', at);
      if (end == std::string_view::npos || end - at > maxName_) bad("a channel name is cut");
      at = end + 1;
      if (value.size() - at < 16) bad("a channel is cut");
      at += 16;
    }
  }

  ExrLayout layout() const {
    if (!hasWindow_) invalid("the header has no dataWindow");
    const std::int64_t width = std::int64_t{window_[2]} - window_[0] + 1;
    const std::int64_t height = std::int64_t{window_[3]} - window_[1] + 1;
    if (width <= 0 || height <= 0) invalid("an empty data window");
    // Every chunk has an 8-byte entry in the offset table that follows the header.
    std::uint64_t chunks = 0;
    if (tiled_) {
      if (!hasTiles_ || tileWidth_ == 0 || tileHeight_ == 0) invalid("a tiled file without tiles");
      chunks = ((static_cast<std::uint64_t>(width) + tileWidth_ - 1) / tileWidth_) *
               ((static_cast<std::uint64_t>(height) + tileHeight_ - 1) / tileHeight_);
    } else {
      const int lines = linesPerChunk(compression_);
      chunks = (static_cast<std::uint64_t>(height) + static_cast<std::uint64_t>(lines) - 1) /
               static_cast<std::uint64_t>(lines);
    }
    if (chunks > (bytes_.size() - at_) / 8) {
      invalid("its " + std::to_string(width) + "x" + std::to_string(height) +
              " data window needs an offset table of " + std::to_string(chunks) +
              " chunks, longer than the file (truncated?)");
    }
    const auto clamp = [](std::int64_t v) {
      return static_cast<int>(std::min<std::int64_t>(v, 1 << 30));
    };
    return {clamp(width), clamp(height)};
  }

  std::string_view bytes_;
  std::size_t at_ = 0;
  std::size_t maxName_ = 31;
  bool tiled_ = false;
  bool hasWindow_ = false;
  bool hasTiles_ = false;
  std::int32_t window_[4] = {0, 0, 0, 0};
  int compression_ = 0;
  std::uint32_t tileWidth_ = 0;
  std::uint32_t tileHeight_ = 0;
};

}  // namespace

ExrLayout checkExrHeader(std::string_view bytes) {
  return HeaderWalk(bytes).run();
}

}  // namespace truelight::scenes::detail
