// PNG through libpng. libpng reports errors by longjmp, so every libpng call that can fail runs
// inside one of the two C-like functions below (readHeader, readRows), which hold no C++ object;
// the caller keeps the buffers and throws.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "image_decoders.hpp"
#include "message_text.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

struct PngSource {
  const unsigned char* data;
  std::size_t size;
  std::size_t offset;
  char message[256];
};

void readBytes(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (source->size - source->offset < length) png_error(png, "the file ends early (truncated?)");
  std::memcpy(out, source->data + source->offset, length);
  source->offset += length;
}

void onError(png_structp png, png_const_charp message) {
  auto* source = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(source->message, sizeof(source->message), "%s", message);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

struct PngLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bitDepth = 0;
  int passes = 0;
  std::size_t rowBytes = 0;
};

// png_read_info and the transforms to 8 or 16 bits a channel, palette to RGB, tRNS to alpha
// (as OpenImageIO asks libpng for them).
bool readHeader(png_structp png, png_infop info, PngLayout& layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png);
  layout.passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  layout.width = png_get_image_width(png, info);
  layout.height = png_get_image_height(png, info);
  layout.channels = png_get_channels(png, info);
  layout.bitDepth = png_get_bit_depth(png, info);
  layout.rowBytes = png_get_rowbytes(png, info);
  return true;
}

// Rows of a non-interlaced image one at a time into `row`, each handed to `store`; an interlaced
// one whole into `rows` (its passes fill every row several times).
using StoreRow = void (*)(void* target, const unsigned char* row, png_uint_32 y);

bool readRows(png_structp png, const PngLayout& layout, unsigned char* rows, StoreRow store,
              void* target) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (layout.passes == 1) {
    for (png_uint_32 y = 0; y < layout.height; ++y) {
      png_read_row(png, rows, nullptr);
      store(target, rows, y);
    }
  } else {
    for (int pass = 0; pass < layout.passes; ++pass) {
      for (png_uint_32 y = 0; y < layout.height; ++y) {
        png_read_row(png, rows + y * layout.rowBytes, nullptr);
      }
    }
    for (png_uint_32 y = 0; y < layout.height; ++y) store(target, rows + y * layout.rowBytes, y);
  }
  png_read_end(png, nullptr);
  return true;
}

struct RowTarget {
  Image* image;
  int channels;
  int bitDepth;
};

void storeRow(void* target, const unsigned char* row, png_uint_32 y) {
  const auto& t = *static_cast<RowTarget*>(target);
  float* out = t.image->texels.data() + std::size_t{4} * t.image->width * y;
  float in[4];
  for (int x = 0; x < t.image->width; ++x) {
    for (int c = 0; c < t.channels; ++c) {
      const std::size_t at = static_cast<std::size_t>(x) * t.channels + c;
      if (t.bitDepth == 16) {
        const int value = (row[2 * at] << 8) | row[2 * at + 1];  // PNG is big-endian
        in[c] = static_cast<float>(value) * (1.0f / 65535.0f);
      } else {
        in[c] = static_cast<float>(row[at]) * (1.0f / 255.0f);
      }
    }
    storeTexel(out + 4 * x, in, t.channels);
  }
}

std::uint32_t bigEndian32(std::string_view bytes, std::size_t at) {
  const auto byte = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i]));
  };
  return (byte(0) << 24) | (byte(1) << 16) | (byte(2) << 8) | byte(3);
}

// libpng allocates, and zeroes, a chunk's declared length before it reads the chunk's data (and
// checks the length only against 2^31 - 1 for most chunks): a 709-byte file whose tEXt chunk
// declares 1.2 GB made it take 1.2 GB. So the chunk list is walked first, in the bytes already
// in memory: every chunk up to IEND must fit in the file, and an ancillary chunk (which truelight
// never uses but for tRNS) may hold at most kMaxAncillaryBytes.
constexpr std::uint32_t kMaxAncillaryBytes = 8u << 20;

void checkChunks(std::string_view bytes) {
  std::size_t at = 8;
  while (true) {
    if (bytes.size() - at < 12) {
      throw AssetError("not a valid PNG: the file ends at byte " + std::to_string(bytes.size()) +
                       ", inside or before the chunk at byte " + std::to_string(at) +
                       " (truncated?)");
    }
    const std::uint32_t length = bigEndian32(bytes, at);
    const std::string type = detail::quotedText(bytes.substr(at + 4, 4));
    if (length > bytes.size() - at - 12) {
      throw AssetError("not a valid PNG: chunk " + type + " at byte " + std::to_string(at) +
                       " declares " + std::to_string(length) + " bytes, but the file ends " +
                       std::to_string(bytes.size() - at - 12) +
                       " bytes after its header (truncated?)");
    }
    const bool ancillary = (static_cast<unsigned char>(bytes[at + 4]) & 0x20) != 0;
    if (ancillary && length > kMaxAncillaryBytes) {
      throw AssetError("not a valid PNG: ancillary chunk " + type + " at byte " +
                       std::to_string(at) + " holds " + std::to_string(length) +
                       " bytes (at most 8 MiB are read)");
    }
    if (bytes.substr(at + 4, 4) == "IEND") return;
    at += 12 + std::size_t{length};
  }
}

class PngReader {
 public:
  explicit PngReader(PngSource& source)
      : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, &source, onError, onWarning)) {
    if (png_ == nullptr) throw AssetError("libpng could not start");
    info_ = png_create_info_struct(png_);
    if (info_ == nullptr) {
      png_destroy_read_struct(&png_, nullptr, nullptr);
      throw AssetError("libpng could not start");
    }
  }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }

  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_ = nullptr;
};

}  // namespace

DecodedImage decodePng(std::string_view bytes, const DecodeRules& rules) {
  checkChunks(bytes);
  PngSource source{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0, {}};
  PngReader reader(source);
  png_structp png = reader.png();
  png_set_read_fn(png, &source, readBytes);
  // libpng's own bounds: no side beyond the largest allowed texture, no ancillary chunk over
  // 8 MiB, at most 1000 of them.
  png_set_user_limits(png, 1u << 20, 1u << 20);
  png_set_chunk_malloc_max(png, 8u << 20);
  png_set_chunk_cache_max(png, 1000);
  if (!rules.verifyChecksums) png_set_crc_action(png, PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
  // Text, colour profiles and the other ancillary chunks but tRNS are skipped unread (libpng
  // would otherwise inflate the compressed ones).
  static constexpr png_byte kSkipped[] = "tEXt\0zTXt\0iTXt\0iCCP\0sPLT\0eXIf\0tIME\0pHYs\0";
  png_set_keep_unknown_chunks(png, PNG_HANDLE_CHUNK_NEVER, kSkipped, 8);
  const auto failed = [&] { return AssetError(std::string("not a valid PNG: ") + source.message); };
  PngLayout layout;
  if (!readHeader(png, reader.info(), layout)) throw failed();
  rules.checkSize(static_cast<int>(std::min<png_uint_32>(layout.width, 1u << 30)),
                  static_cast<int>(std::min<png_uint_32>(layout.height, 1u << 30)));
  DecodedImage decoded;
  allocateImage(decoded.image, static_cast<int>(layout.width), static_cast<int>(layout.height));
  decoded.channels = channelNames(layout.channels);
  std::vector<unsigned char> rows(layout.rowBytes * (layout.passes == 1 ? 1 : layout.height));
  RowTarget target{&decoded.image, layout.channels, layout.bitDepth};
  if (!readRows(png, layout, rows.data(), storeRow, &target)) throw failed();
  return decoded;
}

}  // namespace truelight::scenes::detail
