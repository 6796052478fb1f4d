// JPEG through libjpeg(-turbo). libjpeg reports errors through error_exit, which must not
// return: it longjmps back into one of the C-like functions below (start, readHeader, readRows),
// which hold no C++ object; the caller keeps the buffers and throws.
#include <cstdio>

#include <csetjmp>
#include <vector>

// jpeglib.h needs FILE and size_t declared first.
#include <jerror.h>
#include <jpeglib.h>

#include "image_decoders.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes::detail {
namespace {

// A progressive file can hold any number of scans, each a pass over the whole image: more than
// this many is refused (libjpeg-turbo's own tools use the same bound against such files).
constexpr int kMaxScans = 500;

struct JpegErrors {
  jpeg_error_mgr manager;  // first: libjpeg hands back a pointer to it
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void onError(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  (*info->err->format_message)(info, errors->message);
  std::longjmp(errors->jump, 1);
}

// Warnings that mean the data is damaged (a truncated download among them, which libjpeg would
// otherwise fill with grey) are errors; the harmless ones (extra bytes between markers, an
// unknown JFIF revision) are ignored.
void onMessage(j_common_ptr info, int level) {
  if (level >= 0) return;
  switch (info->err->msg_code) {
    case JWRN_JPEG_EOF:
    case JWRN_HIT_MARKER:
    case JWRN_HUFF_BAD_CODE:
    case JWRN_MUST_RESYNC:
    case JWRN_NOT_SEQUENTIAL:
    case JWRN_BOGUS_PROGRESSION:
      onError(info);
    default:
      return;
  }
}

void onProgress(j_common_ptr info) {
  if (!info->is_decompressor) return;
  if (reinterpret_cast<j_decompress_ptr>(info)->input_scan_number <= kMaxScans) return;
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  std::snprintf(errors->message, sizeof(errors->message),
                "more than %d progressive scans (a file made to be slow to decode?)", kMaxScans);
  std::longjmp(errors->jump, 1);
}

bool start(jpeg_decompress_struct& info, JpegErrors& errors, bool& created) {
  if (setjmp(errors.jump)) return false;
  jpeg_create_decompress(&info);
  created = true;
  return true;
}

bool readHeader(jpeg_decompress_struct& info, JpegErrors& errors, const unsigned char* data,
                unsigned long size) {
  if (setjmp(errors.jump)) return false;
  jpeg_mem_src(&info, data, size);
  jpeg_read_header(&info, TRUE);
  return true;
}

struct RowTarget {
  Image* image;
  int channels;
  unsigned char* row;
};

bool readRows(jpeg_decompress_struct& info, JpegErrors& errors, RowTarget& target) {
  if (setjmp(errors.jump)) return false;
  jpeg_start_decompress(&info);
  if (static_cast<int>(info.output_components) != target.channels ||
      static_cast<int>(info.output_width) != target.image->width ||
      static_cast<int>(info.output_height) != target.image->height) {
    std::snprintf(errors.message, sizeof(errors.message), "unexpected output layout");
    return false;
  }
  while (info.output_scanline < info.output_height) {
    const JDIMENSION y = info.output_scanline;
    JSAMPROW row = target.row;
    if (jpeg_read_scanlines(&info, &row, 1) != 1) {
      std::snprintf(errors.message, sizeof(errors.message), "no scanline %u", y);
      return false;
    }
    float* out = target.image->texels.data() + std::size_t{4} * target.image->width * y;
    float in[4];
    for (int x = 0; x < target.image->width; ++x) {
      for (int c = 0; c < target.channels; ++c) {
        in[c] = static_cast<float>(target.row[x * target.channels + c]) * (1.0f / 255.0f);
      }
      storeTexel(out + 4 * x, in, target.channels);
    }
  }
  jpeg_finish_decompress(&info);
  return true;
}

class JpegReader {
 public:
  JpegReader() {
    info_.err = jpeg_std_error(&errors_.manager);
    errors_.manager.error_exit = onError;
    errors_.manager.emit_message = onMessage;
    progress_.progress_monitor = onProgress;
    if (!start(info_, errors_, created_)) throw failed();
    info_.progress = &progress_;
  }
  JpegReader(const JpegReader&) = delete;
  JpegReader& operator=(const JpegReader&) = delete;
  ~JpegReader() {
    if (created_) jpeg_destroy_decompress(&info_);
  }

  jpeg_decompress_struct& info() { return info_; }
  JpegErrors& errors() { return errors_; }
  AssetError failed() const {
    return AssetError(std::string("not a valid JPEG: ") + errors_.message);
  }

 private:
  jpeg_decompress_struct info_{};
  JpegErrors errors_{};
  jpeg_progress_mgr progress_{};
  bool created_ = false;
};

}  // namespace

DecodedImage decodeJpeg(std::string_view bytes, const DecodeRules& rules) {
  JpegReader reader;
  jpeg_decompress_struct& info = reader.info();
  info.mem->max_memory_to_use = static_cast<long>(rules.maxDecoderBytes);
  if (!readHeader(info, reader.errors(), reinterpret_cast<const unsigned char*>(bytes.data()),
                  static_cast<unsigned long>(bytes.size()))) {
    throw reader.failed();
  }
  if (info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK) {
    throw AssetError("CMYK JPEG images are not read (save it as RGB)");
  }
  const int channels = info.num_components == 1 ? 1 : 3;
  info.out_color_space = channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
  rules.checkSize(static_cast<int>(info.image_width), static_cast<int>(info.image_height));
  DecodedImage decoded;
  allocateImage(decoded.image, static_cast<int>(info.image_width),
                static_cast<int>(info.image_height));
  decoded.channels = channelNames(channels);
  std::vector<unsigned char> row(static_cast<std::size_t>(info.image_width) * channels);
  RowTarget target{&decoded.image, channels, row.data()};
  if (!readRows(info, reader.errors(), target)) throw reader.failed();
  return decoded;
}

}  // namespace truelight::scenes::detail
