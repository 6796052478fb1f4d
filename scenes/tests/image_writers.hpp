// Image files for the decoder tests, written the ways users' tools write them: OpenImageIO (as
// oiiotool and the project's tools do) and libpng and libjpeg directly for the variants
// OpenImageIO never writes (palettes, transparency chunks, interlacing, low bit depths, CMYK).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace truelight::scenes::image_writers {

// Writes `values` (width x height x channels) with OpenImageIO as a file of `type` (OpenImageIO
// converts); `attributes` are set on the spec first (e.g. "compression"); tileSize > 0 tiles it;
// channelNames replace OpenImageIO's (R, G, B, A; Y for one channel).
template <typename T>
void writeWithOiio(const std::filesystem::path& file, int width, int height, int channels,
                   OIIO::TypeDesc type, const std::vector<T>& values,
                   const std::vector<std::pair<std::string, std::string>>& attributes = {},
                   int tileSize = 0, const std::vector<std::string>& channelNames = {}) {
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) throw std::runtime_error(OIIO::geterror());
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  for (const auto& [name, value] : attributes) spec.attribute(name, value);
  if (!channelNames.empty()) spec.channelnames = channelNames;
  if (tileSize > 0) {
    spec.tile_width = tileSize;
    spec.tile_height = tileSize;
  }
  if (!out->open(file.string(), spec)) throw std::runtime_error(out->geterror());
  if (!out->write_image(OIIO::BaseTypeFromC<T>::value, values.data()))
    throw std::runtime_error(out->geterror());
  out->close();
}

struct PngRecipe {
  int width = 0;
  int height = 0;
  int colorType = 0;  // PNG_COLOR_TYPE_*
  int bitDepth = 8;
  bool interlaced = false;
  std::vector<std::uint8_t> rows;          // packed rows as PNG stores them (big-endian)
  std::vector<std::uint8_t> palette;       // RGB triples
  std::vector<std::uint8_t> transparency;  // the tRNS chunk's bytes
};

void writePng(const std::filesystem::path& file, const PngRecipe& recipe);

// A JPEG of 4 components (Adobe CMYK), which OpenImageIO does not write.
void writeCmykJpeg(const std::filesystem::path& file, int width, int height);

// The image as OpenImageIO reads it with unassociated alpha, expanded to RGBA as the scenes
// module documents (grey to RGB, missing alpha 1): the behaviour the project's own decoders
// keep.
std::vector<float> readWithOiio(const std::filesystem::path& file, int& width, int& height);

}  // namespace truelight::scenes::image_writers
