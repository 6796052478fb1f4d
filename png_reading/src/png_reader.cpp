#include "truelight/png_reading/png_reader.hpp"

#include <csetjmp>
#include <cstdio>

namespace truelight::png_reading {
namespace {

void onWarning(png_structp, png_const_charp) {}

}  // namespace

void PngReader::onError(png_structp png, png_const_charp message) {
  auto* reader = static_cast<PngReader*>(png_get_error_ptr(png));
  std::snprintf(reader->message_, sizeof(reader->message_), "%s", message);
  png_longjmp(png, 1);
}

PngReader::PngReader(void* io, png_rw_ptr read)
    : png_(png_create_read_struct(PNG_LIBPNG_VER_STRING, this, onError, onWarning)) {
  if (png_ == nullptr) return;
  info_ = png_create_info_struct(png_);
  if (info_ == nullptr) {
    png_destroy_read_struct(&png_, nullptr, nullptr);
    return;
  }
  png_set_read_fn(png_, io, read);
  png_set_user_limits(png_, 1u << 20, 1u << 20);
  png_set_chunk_malloc_max(png_, 8u << 20);
  png_set_chunk_cache_max(png_, 1000);
  static constexpr png_byte kSkipped[] = "tEXt\0zTXt\0iTXt\0iCCP\0sPLT\0eXIf\0tIME\0pHYs\0";
  png_set_keep_unknown_chunks(png_, PNG_HANDLE_CHUNK_NEVER, kSkipped, 8);
}

PngReader::~PngReader() {
  png_destroy_read_struct(&png_, &info_, nullptr);
}

bool PngReader::readHeader(PngLayout& layout) {
  if (setjmp(png_jmpbuf(png_))) return false;
  png_read_info(png_, info_);
  const int colorType = png_get_color_type(png_, info_);
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png_);
  if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png_, info_) < 8) {
    png_set_expand_gray_1_2_4_to_8(png_);
  }
  if (png_get_valid(png_, info_, PNG_INFO_tRNS) != 0) png_set_tRNS_to_alpha(png_);
  layout.passes = png_set_interlace_handling(png_);
  png_read_update_info(png_, info_);
  layout.width = png_get_image_width(png_, info_);
  layout.height = png_get_image_height(png_, info_);
  layout.channels = png_get_channels(png_, info_);
  layout.bitDepth = png_get_bit_depth(png_, info_);
  layout.rowBytes = png_get_rowbytes(png_, info_);
  return true;
}

bool PngReader::readImage(png_bytepp rows) {
  if (setjmp(png_jmpbuf(png_))) return false;
  png_read_image(png_, rows);
  png_read_end(png_, nullptr);
  return true;
}

bool PngReader::readRows(const PngLayout& layout, unsigned char* rows, StoreRow store,
                         void* target) {
  if (setjmp(png_jmpbuf(png_))) return false;
  if (layout.passes == 1) {
    for (png_uint_32 y = 0; y < layout.height; ++y) {
      png_read_row(png_, rows, nullptr);
      store(target, rows, y);
    }
  } else {
    for (int pass = 0; pass < layout.passes; ++pass) {
      for (png_uint_32 y = 0; y < layout.height; ++y) {
        png_read_row(png_, rows + y * layout.rowBytes, nullptr);
      }
    }
    for (png_uint_32 y = 0; y < layout.height; ++y) store(target, rows + y * layout.rowBytes, y);
  }
  png_read_end(png_, nullptr);
  return true;
}

}  // namespace truelight::png_reading
