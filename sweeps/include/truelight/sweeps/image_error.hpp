// The error of one render against the reference, over the colour layer (R, G, B): the RMS over
// every channel of every pixel, and the 99th percentile and the maximum of the per-pixel error
// (the largest |difference| of the three channels). Simpler than reports' judged comparison (no
// mask, no LOD ranges): a sweep wants one number per point that moves smoothly with the
// parameter, not a verdict.
#pragma once

#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::sweeps {

struct ImageError {
  long long pixels = 0;
  double rms = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

// The layer a render's best colour is in: colorSupersampled where present, else color.
std::string bestColorLayer(const images::LayeredImage& image);

// Compares `image`'s layer `layer` with `reference`'s layer `referenceLayer` (same size; throws
// std::invalid_argument otherwise).
ImageError imageError(const images::LayeredImage& image, const std::string& layer,
                      const images::LayeredImage& reference, const std::string& referenceLayer);

}  // namespace truelight::sweeps
