// One PNG read through libpng, for the readers of images and scenes. libpng reports errors by
// longjmp, so every libpng call that can fail runs inside a PngReader member that holds no C++
// object (readHeader, readImage, readRows); they return false, and message() says why.
#pragma once

#include <png.h>

#include <cstddef>
#include <cstdint>

namespace truelight::png_reading {

// The image after readHeader's transforms. passes: 1, or 7 for an Adam7-interlaced one.
struct PngLayout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bitDepth = 0;
  int passes = 0;
  std::size_t rowBytes = 0;
};

// Rows handed one by one to the caller by readRows (y from the top).
using StoreRow = void (*)(void* target, const unsigned char* row, png_uint_32 y);

// A libpng read struct and its info struct, reading through `read` (libpng's read callback,
// given `io`), with the bounds on what libpng itself may allocate: no side over 2^20, no
// ancillary chunk over 8 MiB, at most 1000 of them, and the text, profiles and other ancillary
// chunks (but tRNS) skipped unread (libpng would otherwise inflate the compressed ones, and
// allocate a chunk's declared length).
class PngReader {
 public:
  PngReader(void* io, png_rw_ptr read);
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  ~PngReader();

  // False where libpng could not allocate its structures: nothing else may then be called.
  bool started() const { return info_ != nullptr; }
  png_structp png() const { return png_; }
  // libpng's message for the last read that returned false.
  const char* message() const { return message_; }

  // png_read_info, then the transforms to 8 or 16 bits a channel: palette to RGB, tRNS to
  // alpha, 1, 2 and 4-bit grey to 8 (what OpenImageIO asks libpng for, so the channels are the
  // same), interlacing handled by libpng.
  bool readHeader(PngLayout& layout);
  // Every row (and every interlacing pass) into `rows`, then the chunks up to IEND: a file
  // that ends before IEND is truncated.
  bool readImage(png_bytepp rows);
  // Rows of a non-interlaced image one at a time into `rows` (one row's bytes), each handed to
  // `store`; an interlaced one whole into `rows` (layout.height rows: its passes fill every row
  // several times), then stored; then the chunks up to IEND.
  bool readRows(const PngLayout& layout, unsigned char* rows, StoreRow store, void* target);

 private:
  static void onError(png_structp png, png_const_charp message);

  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  char message_[256] = "libpng failed";
};

// The big-endian 32-bit number at `bytes` (PNG's lengths and sizes).
inline std::uint32_t bigEndian32(const unsigned char* bytes) {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) |
         (std::uint32_t{bytes[2]} << 8) | std::uint32_t{bytes[3]};
}

}  // namespace truelight::png_reading
