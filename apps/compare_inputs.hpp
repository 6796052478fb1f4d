// The two images `truelight compare` judges, read as their files say: an EXR (truelight's
// render or reference with all its layers, or any EXR's default RGBA or a named layer), or a
// PNG, JPEG or BMP (a screenshot of a student's own TP2 program), 8 or 16 bits a channel, taken
// as stored (the course's framebuffer is not sRGB-encoded) or decoded from sRGB.
#pragma once

#include <filesystem>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::apps {

enum class InputEncoding { kLinear, kSrgb };

struct CompareInput {
  // color.R, G, B and A (what reports::compareViews judges); a truelight EXR keeps every layer it
  // has, so that a reference's mask and colour range are used.
  images::LayeredImage image{1, 1};
  // The largest error the file's integer channels can hold on their own: half a step, in the
  // linear values compared (0 for float channels).
  double quantization = 0.0;
  std::string description;  // "EXR, layer color", "PNG, 8 bits, linear", ...
};

// Reads `file`: an EXR's layer `layer` where given (its R, G, B and A, or Y as grey), else its
// `color` layer, else its default one; any other format through the scene loader's decoders
// (scenes::loadImage: limits, non-finite values refused). Throws BadInput naming the file and
// what it holds where no such layer is there, images::ImageIoError or scenes::AssetError for a
// file that cannot be read.
CompareInput readCompareInput(const std::filesystem::path& file, const std::string& layer,
                              InputEncoding encoding);

}  // namespace truelight::apps
