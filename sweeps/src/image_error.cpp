#include "truelight/sweeps/image_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "truelight/images/render_layers.hpp"

namespace truelight::sweeps {

std::string bestColorLayer(const images::LayeredImage& image) {
  const std::string supersampled = images::layers::kColorSupersampled;
  return image.hasChannel(supersampled + ".R") ? supersampled : images::layers::kColor;
}

ImageError imageError(const images::LayeredImage& image, const std::string& layer,
                      const images::LayeredImage& reference, const std::string& referenceLayer) {
  if (image.width() != reference.width() || image.height() != reference.height()) {
    throw std::invalid_argument("imageError: images of different sizes");
  }
  static const char* const kChannels[] = {".R", ".G", ".B"};
  for (const char* c : kChannels) {
    if (!image.hasChannel(layer + c) || !reference.hasChannel(referenceLayer + c)) {
      throw std::invalid_argument("imageError: no channel " + layer + c + " or " + referenceLayer +
                                  c);
    }
  }
  const std::size_t n = static_cast<std::size_t>(image.width()) * image.height();
  std::vector<float> perPixel(n, 0.0f);
  double sumSquares = 0.0;
  for (const char* c : kChannels) {
    const images::Plane& a = image.channel(layer + c);
    const images::Plane& b = reference.channel(referenceLayer + c);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = static_cast<double>(a[i]) - b[i];
      sumSquares += d * d;
      perPixel[i] = std::max(perPixel[i], static_cast<float>(std::fabs(d)));
    }
  }
  ImageError error;
  error.pixels = static_cast<long long>(n);
  if (n == 0) return error;
  error.rms = std::sqrt(sumSquares / (3.0 * static_cast<double>(n)));
  error.max = *std::max_element(perPixel.begin(), perPixel.end());
  // Nearest rank: the smallest value with at least 99 % of the pixels at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n))) - 1;
  std::nth_element(perPixel.begin(), perPixel.begin() + static_cast<std::ptrdiff_t>(rank),
                   perPixel.end());
  error.p99 = perPixel[rank];
  return error;
}

}  // namespace truelight::sweeps
