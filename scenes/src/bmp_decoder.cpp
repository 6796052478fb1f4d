// BMP, read by the project itself (the format is a header and rows of pixels): the Windows
// BITMAPINFOHEADER and its V2 to V5 extensions and the OS/2 BITMAPCOREHEADER; 1, 4 and 8-bit
// palettes, 16 and 32-bit pixels with channel masks (BI_BITFIELDS) or the default layouts, and
// 24-bit BGR. Compressed BMPs (RLE, embedded JPEG or PNG) are refused.
#include <array>
#include <bit>
#include <vector>

#include "image_decoders.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

constexpr std::uint32_t kRgb = 0;
constexpr std::uint32_t kRle8 = 1;
constexpr std::uint32_t kRle4 = 2;
constexpr std::uint32_t kBitFields = 3;
constexpr std::uint32_t kJpeg = 4;
constexpr std::uint32_t kPng = 5;
constexpr std::uint32_t kAlphaBitFields = 6;

[[noreturn]] void invalid(const std::string& problem) {
  throw AssetError("not a valid BMP: " + problem);
}

// Little-endian fields at byte offsets, each checked to lie inside the file.
class Fields {
 public:
  explicit Fields(std::string_view bytes) : bytes_(bytes) {}
  std::uint8_t u8(std::size_t at) const {
    need(at, 1);
    return static_cast<std::uint8_t>(bytes_[at]);
  }
  std::uint32_t u16(std::size_t at) const {
    need(at, 2);
    return static_cast<std::uint32_t>(u8(at) | (u8(at + 1) << 8));
  }
  std::uint32_t u32(std::size_t at) const { return u16(at) | (u16(at + 2) << 16); }
  std::int32_t i32(std::size_t at) const { return static_cast<std::int32_t>(u32(at)); }
  std::size_t size() const { return bytes_.size(); }
  void need(std::size_t at, std::uint64_t count) const {
    if (at > bytes_.size() || bytes_.size() - at < count) {
      invalid("the file ends inside its header or palette (truncated?)");
    }
  }

 private:
  std::string_view bytes_;
};

// One channel given by a mask of contiguous bits; an empty mask is a channel the file lacks.
struct Channel {
  std::uint32_t mask = 0;
  int shift = 0;
  float scale = 0.0f;  // 1 / the largest value

  static Channel of(std::uint32_t mask, const char* name) {
    Channel channel;
    channel.mask = mask;
    if (mask == 0) return channel;
    channel.shift = std::countr_zero(mask);
    const std::uint32_t bits = mask >> channel.shift;
    if ((bits & (bits + 1)) != 0) invalid(std::string("the ") + name + " mask is not contiguous");
    channel.scale = 1.0f / static_cast<float>(bits);
    return channel;
  }
  float operator()(std::uint32_t pixel) const {
    return static_cast<float>((pixel & mask) >> shift) * scale;
  }
};

struct Layout {
  int width = 0;
  int height = 0;
  bool topDown = false;
  int bitsPerPixel = 0;
  std::size_t pixelOffset = 0;
  std::size_t rowBytes = 0;
  std::array<Channel, 4> masks;  // R, G, B, A
  std::vector<std::array<float, 3>> palette;
};

void setMasks(Layout& layout, std::array<std::uint32_t, 4> masks) {
  static constexpr const char* kNames[] = {"red", "green", "blue", "alpha"};
  for (int c = 0; c < 4; ++c) layout.masks[c] = Channel::of(masks[c], kNames[c]);
  for (int c = 0; c < 3; ++c) {
    if (masks[c] == 0) invalid(std::string("the ") + kNames[c] + " mask is empty");
  }
  if ((masks[0] & masks[1]) != 0 || (masks[0] & masks[2]) != 0 || (masks[1] & masks[2]) != 0 ||
      ((masks[0] | masks[1] | masks[2]) & masks[3]) != 0) {
    invalid("its channel masks overlap");
  }
}

void readPalette(const Fields& fields, Layout& layout, std::size_t at, std::uint32_t used,
                 int entryBytes) {
  const std::uint32_t full = 1u << layout.bitsPerPixel;
  const std::uint32_t count = used == 0 || used > full ? full : used;
  fields.need(at, std::uint64_t{count} * entryBytes);
  layout.palette.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t entry = at + std::size_t{i} * entryBytes;
    for (int c = 0; c < 3; ++c) {
      layout.palette[i][c] = static_cast<float>(fields.u8(entry + 2 - c)) * (1.0f / 255.0f);
    }
  }
}

void checkCompression(std::uint32_t compression, int bitsPerPixel) {
  if (compression == kRle8 || compression == kRle4) {
    throw AssetError("RLE-compressed BMP images are not read (save it uncompressed)");
  }
  if (compression == kJpeg || compression == kPng) {
    throw AssetError("BMP images holding a JPEG or PNG are not read (save it as PNG)");
  }
  const bool masked = compression == kBitFields || compression == kAlphaBitFields;
  if (compression != kRgb && !masked) invalid("unknown compression " + std::to_string(compression));
  if (masked && bitsPerPixel != 16 && bitsPerPixel != 32) {
    invalid("channel masks on a " + std::to_string(bitsPerPixel) + "-bit image");
  }
}

Layout readLayout(const Fields& fields) {
  Layout layout;
  layout.pixelOffset = fields.u32(10);
  const std::uint32_t headerBytes = fields.u32(14);
  std::int64_t height = 0;
  std::uint32_t compression = kRgb;
  std::uint32_t used = 0;
  if (headerBytes == 12) {
    layout.width = static_cast<int>(fields.u16(18));
    height = fields.u16(20);
    if (fields.u16(22) != 1) invalid("its plane count is not 1");
    layout.bitsPerPixel = static_cast<int>(fields.u16(24));
  } else if (headerBytes == 40 || headerBytes == 52 || headerBytes == 56 || headerBytes == 108 ||
             headerBytes == 124) {
    const std::int32_t width = fields.i32(18);
    if (width <= 0) invalid("its width is " + std::to_string(width));
    layout.width = width;
    height = fields.i32(22);
    if (fields.u16(26) != 1) invalid("its plane count is not 1");
    layout.bitsPerPixel = static_cast<int>(fields.u16(28));
    compression = fields.u32(30);
    used = fields.u32(46);
  } else {
    invalid("a header of " + std::to_string(headerBytes) + " bytes (not a Windows or OS/2 one)");
  }
  const int bits = layout.bitsPerPixel;
  if (bits != 1 && bits != 4 && bits != 8 && bits != 16 && bits != 24 && bits != 32) {
    invalid(std::to_string(bits) + " bits a pixel");
  }
  checkCompression(compression, bits);
  if (height == 0 || layout.width == 0) invalid("it has no pixels");
  layout.topDown = height < 0;
  const std::int64_t rows = height < 0 ? -height : height;
  layout.height = static_cast<int>(std::min<std::int64_t>(rows, 1 << 30));
  const std::size_t afterHeader = 14 + std::size_t{headerBytes};
  if (compression == kBitFields || compression == kAlphaBitFields) {
    // A BITMAPINFOHEADER keeps its masks after it; the longer headers hold them.
    const bool alpha = compression == kAlphaBitFields || headerBytes >= 56;
    fields.need(54, alpha ? 16 : 12);
    setMasks(layout, {fields.u32(54), fields.u32(58), fields.u32(62), alpha ? fields.u32(66) : 0});
  } else if (bits == 16) {
    setMasks(layout, {0x7c00, 0x03e0, 0x001f, 0});
  } else if (bits == 32) {
    setMasks(layout, {0x00ff0000, 0x0000ff00, 0x000000ff, 0xff000000});
  }
  if (bits <= 8) readPalette(fields, layout, afterHeader, used, headerBytes == 12 ? 3 : 4);
  return layout;
}

// The byte offset of image row y (0 at the top).
std::size_t rowStart(const Layout& layout, int y) {
  const int fileRow = layout.topDown ? y : layout.height - 1 - y;
  return layout.pixelOffset + static_cast<std::size_t>(fileRow) * layout.rowBytes;
}

std::uint32_t pixelAt(const unsigned char* row, int x, int bits) {
  if (bits == 16) return static_cast<std::uint32_t>(row[2 * x] | (row[2 * x + 1] << 8));
  const unsigned char* p = row + 4 * static_cast<std::size_t>(x);
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

// In a 32-bit BI_RGB file the fourth byte is "unused": many writers store alpha there, others
// leave it 0. It is alpha unless every pixel has 0 there (then the image is opaque).
bool fourthByteIsAlpha(const unsigned char* data, const Layout& layout) {
  for (int y = 0; y < layout.height; ++y) {
    const unsigned char* row = data + rowStart(layout, y);
    for (int x = 0; x < layout.width; ++x) {
      if (row[4 * static_cast<std::size_t>(x) + 3] != 0) return true;
    }
  }
  return false;
}

void decodeRow(const Layout& layout, const unsigned char* row, int y, bool alpha, float* out) {
  const int bits = layout.bitsPerPixel;
  for (int x = 0; x < layout.width; ++x, out += 4) {
    if (bits <= 8) {
      const int perByte = 8 / bits;
      const int shift = 8 - bits * (1 + x % perByte);
      const std::uint32_t index = (row[x / perByte] >> shift) & ((1u << bits) - 1);
      if (index >= layout.palette.size()) {
        invalid("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") uses colour " +
                std::to_string(index) + " of a palette of " +
                std::to_string(layout.palette.size()));
      }
      const auto& colour = layout.palette[index];
      out[0] = colour[0];
      out[1] = colour[1];
      out[2] = colour[2];
      out[3] = 1.0f;
    } else if (bits == 24) {
      const unsigned char* p = row + 3 * static_cast<std::size_t>(x);
      out[0] = static_cast<float>(p[2]) * (1.0f / 255.0f);
      out[1] = static_cast<float>(p[1]) * (1.0f / 255.0f);
      out[2] = static_cast<float>(p[0]) * (1.0f / 255.0f);
      out[3] = 1.0f;
    } else {
      const std::uint32_t pixel = pixelAt(row, x, bits);
      for (int c = 0; c < 3; ++c) out[c] = layout.masks[c](pixel);
      out[3] = alpha ? layout.masks[3](pixel) : 1.0f;
    }
  }
}

}  // namespace

DecodedImage decodeBmp(std::string_view bytes, const DecodeRules& rules) {
  const Fields fields(bytes);
  Layout layout = readLayout(fields);
  rules.checkSize(layout.width, layout.height);
  // Rows are padded to whole 32-bit words.
  const std::uint64_t rowBits = std::uint64_t{static_cast<unsigned>(layout.bitsPerPixel)} *
                                static_cast<unsigned>(layout.width);
  layout.rowBytes = static_cast<std::size_t>((rowBits + 31) / 32 * 4);
  const std::uint64_t pixelBytes = std::uint64_t{layout.rowBytes} * layout.height;
  if (layout.pixelOffset > bytes.size() || bytes.size() - layout.pixelOffset < pixelBytes) {
    invalid("its pixel rows need " + std::to_string(pixelBytes) + " bytes from byte " +
            std::to_string(layout.pixelOffset) + ", but the file has " +
            std::to_string(bytes.size()) + " bytes (truncated?)");
  }
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  bool alpha = layout.masks[3].mask != 0;
  const bool guessed = layout.bitsPerPixel == 32 && fields.u32(14) != 12 && fields.u32(30) == kRgb;
  if (guessed) alpha = fourthByteIsAlpha(data, layout);
  DecodedImage decoded;
  allocateImage(decoded.image, layout.width, layout.height);
  decoded.channels = channelNames(alpha ? 4 : 3);
  for (int y = 0; y < layout.height; ++y) {
    decodeRow(layout, data + rowStart(layout, y), y, alpha,
              decoded.image.texels.data() + std::size_t{4} * layout.width * y);
  }
  return decoded;
}

}  // namespace truelight::scenes::detail
