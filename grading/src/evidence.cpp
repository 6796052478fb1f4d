#include "truelight/grading/evidence.hpp"

#include <algorithm>

namespace truelight::grading {

namespace {

images::LayeredImage crop(const images::LayeredImage& layers, const std::string& layer, int x0,
                          int y0, int size, int zoom) {
  images::LayeredImage out(size * zoom, size * zoom);
  out.addLayer(layer, {"R", "G", "B", "A"});
  for (const char* c : {"R", "G", "B", "A"}) {
    const std::string name = layer + "." + c;
    if (!layers.hasChannel(name)) continue;
    const auto& from = layers.channel(name);
    auto& to = out.channel(name);
    for (int y = 0; y < size * zoom; ++y) {
      for (int x = 0; x < size * zoom; ++x) {
        const std::size_t source = static_cast<std::size_t>(y0 + y / zoom) * layers.width() +
                                   static_cast<std::size_t>(x0 + x / zoom);
        to[static_cast<std::size_t>(y) * out.width() + x] = from[source];
      }
    }
  }
  return out;
}

}  // namespace

CropFiles writeCrops(const std::filesystem::path& dir, const std::string& stem,
                     const images::LayeredImage& layers, int x, int y, int size, int zoom) {
  size = std::min({size, layers.width(), layers.height()});
  if (x < 0 || y < 0) {
    x = layers.width() / 2;
    y = layers.height() / 2;
  }
  const int x0 = std::clamp(x - size / 2, 0, layers.width() - size);
  const int y0 = std::clamp(y - size / 2, 0, layers.height() - size);
  CropFiles files{stem + "-raster-crop.png", stem + "-reference-crop.png"};
  images::writePngPreview(dir / files.raster, crop(layers, "raster", x0, y0, size, zoom), "raster");
  images::writePngPreview(dir / files.reference, crop(layers, "reference", x0, y0, size, zoom),
                          "reference");
  return files;
}

images::LayeredImage rasterAsRender(const images::LayeredImage& layers) {
  images::LayeredImage out(layers.width(), layers.height());
  out.addLayer("color", {"R", "G", "B", "A"});
  for (const char* c : {"R", "G", "B", "A"}) {
    out.channel(std::string("color.") + c) = layers.channel(std::string("raster.") + c);
  }
  return out;
}

}  // namespace truelight::grading
