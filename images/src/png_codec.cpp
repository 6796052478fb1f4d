// libpng reports errors by longjmp, so every libpng call that can fail runs inside a C-like
// function that holds no C++ object (writeRows below; the reads in png_reading's PngReader); the
// callers own the libpng structures and the buffers (RAII), and throw.
#include "png_codec.hpp"

#include <png.h>

#include <array>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <vector>

#include "truelight/png_reading/png_reader.hpp"

namespace truelight::images::detail {
namespace {

// Where the error callback leaves libpng's message for the C++ side.
struct PngMessage {
  char text[256] = "libpng failed";
};

void onError(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessage*>(png_get_error_ptr(png));
  std::snprintf(m->text, sizeof(m->text), "%s", message);
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

// --- Writing ---

struct PngSink {
  std::string bytes;
  bool outOfMemory = false;
};

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  try {
    sink->bytes.append(reinterpret_cast<const char*>(data), length);
  } catch (const std::bad_alloc&) {
    sink->outOfMemory = true;
  }
  // Outside the handler: the longjmp must not leave an exception in flight.
  if (sink->outOfMemory) png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

class PngWriteStruct {
 public:
  PngWriteStruct(const std::filesystem::path& file, PngMessage& message)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, onError, onWarning)) {
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
    if (info_ == nullptr) {
      png_destroy_write_struct(&png_, nullptr);
      throw ImageIoError(file.string() + ": cannot encode: libpng could not start");
    }
  }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;
  ~PngWriteStruct() { png_destroy_write_struct(&png_, &info_); }

  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_ = nullptr;
};

bool writeRows(png_structp png, png_infop info, PngSink* sink, int width, int height, int channels,
               const unsigned char* pixels) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, sink, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // No row filter and zlib level 3: measured on a 1280x720 preview, 22 ms for 234 kB, where
  // libpng's defaults (every filter tried per row, level 6) take 64 ms for 149 kB.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  const std::size_t rowBytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  for (int y = 0; y < height; ++y)
    png_write_row(png, pixels + rowBytes * static_cast<std::size_t>(y));
  png_write_end(png, nullptr);
  return true;
}

// --- Reading ---

using png_reading::PngLayout;

void readBytes(png_structp png, png_bytep out, png_size_t length) {
  auto* file = static_cast<std::FILE*>(png_get_io_ptr(png));
  if (std::fread(out, 1, length, file) == length) return;
  png_error(png,
            std::ferror(file) != 0 ? std::strerror(errno) : "the file ends early (truncated?)");
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

void checkSize(const std::filesystem::path& file, std::uint32_t width, std::uint32_t height) {
  const unsigned long long pixels = static_cast<unsigned long long>(width) * height;
  if (width > kMaxPngSide || height > kMaxPngSide || pixels > kMaxPngPixels) {
    throw ImageIoError(file.string() + ": a PNG of " + std::to_string(width) + "x" +
                       std::to_string(height) + " pixels is larger than truelight reads (" +
                       std::to_string(kMaxPngSide) + " pixels a side, 2^28 pixels in all)");
  }
}

// The size IHDR declares, checked before libpng reads on (it reads up to the first pixel data
// before it returns the header), then the file rewound.
void checkDeclaredSize(const std::filesystem::path& file, std::FILE* in) {
  unsigned char head[24];
  const bool read = std::fread(head, 1, sizeof(head), in) == sizeof(head);
  std::rewind(in);
  if (!read || std::memcmp(head + 12, "IHDR", 4) != 0) return;  // libpng says what is wrong
  checkSize(file, png_reading::bigEndian32(head + 16), png_reading::bigEndian32(head + 20));
}

// The layout after libpng's transforms: 8 or 16 bits, 1 to 4 channels, rows without padding.
void checkLayout(const std::filesystem::path& file, const PngLayout& layout) {
  checkSize(file, layout.width, layout.height);
  const std::size_t bytesPerPixel =
      static_cast<std::size_t>(layout.channels) * static_cast<std::size_t>(layout.bitDepth / 8);
  if ((layout.bitDepth != 8 && layout.bitDepth != 16) || layout.channels < 1 ||
      layout.channels > 4 || layout.rowBytes != bytesPerPixel * layout.width) {
    throw ImageIoError(file.string() + ": cannot read: a PNG layout libpng did not expand (" +
                       std::to_string(layout.channels) + " channels of " +
                       std::to_string(layout.bitDepth) + " bits)");
  }
}

std::vector<std::string> channelNames(int channels) {
  switch (channels) {
    case 1:
      return {"Y"};
    case 2:
      return {"Y", "A"};
    case 3:
      return {"R", "G", "B"};
    default:
      return {"R", "G", "B", "A"};
  }
}

// The decoded rows as planes: v * (1 / (2^n - 1)), OpenImageIO's conversion to float.
LayeredImage toLayers(const PngLayout& layout, const unsigned char* bytes) {
  LayeredImage image(static_cast<int>(layout.width), static_cast<int>(layout.height));
  const std::vector<std::string> names = channelNames(layout.channels);
  image.addLayer("image", names);
  std::array<float*, 4> planes{};
  for (std::size_t c = 0; c < names.size(); ++c)
    planes[c] = image.channel("image." + names[c]).data();
  const std::size_t pixels = static_cast<std::size_t>(layout.width) * layout.height;
  const auto channels = static_cast<std::size_t>(layout.channels);
  if (layout.bitDepth == 8) {
    std::array<float, 256> value{};
    for (int v = 0; v < 256; ++v) value[v] = static_cast<float>(v) * (1.0f / 255.0f);
    for (std::size_t p = 0; p < pixels; ++p) {
      for (std::size_t c = 0; c < channels; ++c) planes[c][p] = value[bytes[p * channels + c]];
    }
  } else {
    for (std::size_t p = 0; p < pixels; ++p) {
      for (std::size_t c = 0; c < channels; ++c) {
        const unsigned char* v = bytes + 2 * (p * channels + c);  // PNG is big-endian
        planes[c][p] = static_cast<float>((v[0] << 8) | v[1]) * (1.0f / 65535.0f);
      }
    }
  }
  return image;
}

LayeredImage decodeOpenFile(const std::filesystem::path& file, std::FILE* in) {
  png_reading::PngReader reader(in, readBytes);
  if (!reader.started())
    throw ImageIoError(file.string() + ": cannot read: libpng could not start");
  const auto failed = [&] {
    return ImageIoError(file.string() + ": not a valid PNG: " + std::string(reader.message()));
  };
  checkDeclaredSize(file, in);
  PngLayout layout;
  if (!reader.readHeader(layout)) throw failed();
  checkLayout(file, layout);
  // Uninitialized, so that the pages a truncated file never fills are never touched.
  const auto bytes =
      std::make_unique_for_overwrite<unsigned char[]>(layout.rowBytes * layout.height);
  std::vector<png_bytep> rows(layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = bytes.get() + layout.rowBytes * y;
  if (!reader.readImage(rows.data())) throw failed();
  return toLayers(layout, bytes.get());
}

}  // namespace

std::string encodePng(const std::filesystem::path& file, int width, int height, int channels,
                      const unsigned char* pixels) {
  PngMessage message;
  PngWriteStruct writer(file, message);
  PngSink sink;
  if (!writeRows(writer.png(), writer.info(), &sink, width, height, channels, pixels)) {
    throw ImageIoError(file.string() + ": cannot encode: " + std::string(message.text));
  }
  return std::move(sink.bytes);
}

LayeredImage readPng(const std::filesystem::path& file) {
  const std::unique_ptr<std::FILE, FileCloser> in(std::fopen(file.c_str(), "rb"));
  if (!in) throw ImageIoError(file.string() + ": cannot read: " + std::strerror(errno));
  try {
    return decodeOpenFile(file, in.get());
  } catch (const std::bad_alloc&) {
    throw ImageIoError(file.string() + ": cannot read: not enough memory for the image");
  }
}

}  // namespace truelight::images::detail
