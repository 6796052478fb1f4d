#include "image_writers.hpp"

#include <jpeglib.h>
#include <png.h>

#include <cstdio>
#include <stdexcept>

namespace truelight::scenes::image_writers {
namespace {

struct File {
  explicit File(const std::filesystem::path& path) : handle(std::fopen(path.c_str(), "wb")) {
    if (handle == nullptr) throw std::runtime_error("cannot write " + path.string());
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File() { std::fclose(handle); }
  FILE* handle;
};

}  // namespace

void writePng(const std::filesystem::path& file, const PngRecipe& recipe) {
  File out(file);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng could not write " + file.string());
  }
  png_init_io(png, out.handle);
  png_set_IHDR(png, info, static_cast<png_uint_32>(recipe.width),
               static_cast<png_uint_32>(recipe.height), recipe.bitDepth, recipe.colorType,
               recipe.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_color> palette;
  for (std::size_t i = 0; i + 2 < recipe.palette.size(); i += 3) {
    palette.push_back({recipe.palette[i], recipe.palette[i + 1], recipe.palette[i + 2]});
  }
  if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
  if (!recipe.transparency.empty()) {
    if (recipe.colorType == PNG_COLOR_TYPE_PALETTE) {
      png_set_tRNS(png, info, recipe.transparency.data(),
                   static_cast<int>(recipe.transparency.size()), nullptr);
    } else {
      png_color_16 colour{};
      const auto value = [&](std::size_t i) {
        return static_cast<png_uint_16>((recipe.transparency[2 * i] << 8) |
                                        recipe.transparency[2 * i + 1]);
      };
      if (recipe.colorType == PNG_COLOR_TYPE_GRAY) {
        colour.gray = value(0);
      } else {
        colour.red = value(0), colour.green = value(1), colour.blue = value(2);
      }
      png_set_tRNS(png, info, nullptr, 0, &colour);
    }
  }
  png_write_info(png, info);
  const std::size_t rowBytes = recipe.rows.size() / static_cast<std::size_t>(recipe.height);
  std::vector<png_bytep> rows;
  for (int y = 0; y < recipe.height; ++y) {
    rows.push_back(
        const_cast<png_bytep>(recipe.rows.data() + rowBytes * static_cast<std::size_t>(y)));
  }
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

void writeCmykJpeg(const std::filesystem::path& file, int width, int height) {
  File out(file);
  jpeg_compress_struct info{};
  jpeg_error_mgr errors{};
  info.err = jpeg_std_error(&errors);
  jpeg_create_compress(&info);
  jpeg_stdio_dest(&info, out.handle);
  info.image_width = static_cast<JDIMENSION>(width);
  info.image_height = static_cast<JDIMENSION>(height);
  info.input_components = 4;
  info.in_color_space = JCS_CMYK;
  jpeg_set_defaults(&info);
  jpeg_start_compress(&info, TRUE);
  std::vector<JSAMPLE> row(static_cast<std::size_t>(width) * 4, 100);
  while (info.next_scanline < info.image_height) {
    JSAMPROW pointer = row.data();
    jpeg_write_scanlines(&info, &pointer, 1);
  }
  jpeg_finish_compress(&info);
  jpeg_destroy_compress(&info);
}

std::vector<float> readWithOiio(const std::filesystem::path& file, int& width, int& height) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(file.string(), &config);
  if (!input) throw std::runtime_error(OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  width = spec.width;
  height = spec.height;
  const int channels = spec.nchannels;
  std::vector<float> stored(static_cast<std::size_t>(width) * height * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, stored.data())) {
    throw std::runtime_error(input->geterror());
  }
  std::vector<float> rgba(static_cast<std::size_t>(width) * height * 4);
  for (std::size_t i = 0; i < rgba.size() / 4; ++i) {
    const float* in = &stored[i * channels];
    float* o = &rgba[i * 4];
    if (channels <= 2) {
      o[0] = o[1] = o[2] = in[0];
      o[3] = channels == 2 ? in[1] : 1.0f;
    } else {
      o[0] = in[0], o[1] = in[1], o[2] = in[2];
      o[3] = channels >= 4 ? in[3] : 1.0f;
    }
  }
  return rgba;
}

}  // namespace truelight::scenes::image_writers
