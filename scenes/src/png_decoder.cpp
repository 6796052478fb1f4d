// PNG through libpng, read by png_reading's PngReader (whose reads hold no C++ object, as
// libpng's longjmp requires); the bytes are checked here first, and the caller keeps the buffers
// and throws.
#include <algorithm>
#include <cstring>
#include <vector>

#include "image_decoders.hpp"
#include "message_text.hpp"
#include "truelight/png_reading/png_reader.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

using png_reading::PngLayout;

struct PngSource {
  const unsigned char* data;
  std::size_t size;
  std::size_t offset;
};

void readBytes(png_structp png, png_bytep out, png_size_t length) {
  auto* source = static_cast<PngSource*>(png_get_io_ptr(png));
  if (source->size - source->offset < length) png_error(png, "the file ends early (truncated?)");
  std::memcpy(out, source->data + source->offset, length);
  source->offset += length;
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
    const std::uint32_t length =
        png_reading::bigEndian32(reinterpret_cast<const unsigned char*>(bytes.data() + at));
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

}  // namespace

DecodedImage decodePng(std::string_view bytes, const DecodeRules& rules) {
  checkChunks(bytes);
  PngSource source{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0};
  png_reading::PngReader reader(&source, readBytes);
  if (!reader.started()) throw AssetError("libpng could not start");
  if (!rules.verifyChecksums) {
    png_set_crc_action(reader.png(), PNG_CRC_QUIET_USE, PNG_CRC_QUIET_USE);
  }
  const auto failed = [&] {
    return AssetError(std::string("not a valid PNG: ") + reader.message());
  };
  PngLayout layout;
  if (!reader.readHeader(layout)) throw failed();
  rules.checkSize(static_cast<int>(std::min<png_uint_32>(layout.width, 1u << 30)),
                  static_cast<int>(std::min<png_uint_32>(layout.height, 1u << 30)));
  DecodedImage decoded;
  allocateImage(decoded.image, static_cast<int>(layout.width), static_cast<int>(layout.height));
  decoded.channels = channelNames(layout.channels);
  std::vector<unsigned char> rows(layout.rowBytes * (layout.passes == 1 ? 1 : layout.height));
  RowTarget target{&decoded.image, layout.channels, layout.bitDepth};
  if (!reader.readRows(layout, rows.data(), storeRow, &target)) throw failed();
  return decoded;
}

}  // namespace truelight::scenes::detail
