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
