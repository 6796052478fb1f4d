// A probe's evidence from its comparison's layers (reports::ViewComparison::layers: raster.RGBA,
// reference.RGBA, ...): crops of both images around the worst pixel, and the rasterizer's image
// as a render again (to compare it with another reference).
#pragma once

#include <filesystem>
#include <string>

#include "truelight/images/layered_image.hpp"

namespace truelight::grading {

struct CropFiles {
  std::string raster, reference;  // file names written into the folder
};

// Writes STEM-raster-crop.png and STEM-reference-crop.png: `size` x `size` pixels around (x, y)
// (moved inside the image; the centre where x < 0), each pixel drawn `zoom` x `zoom`.
CropFiles writeCrops(const std::filesystem::path& dir, const std::string& stem,
                     const images::LayeredImage& layers, int x, int y, int size = 48, int zoom = 4);

// The comparison's raster.RGBA as a render's color.RGBA (nothing else).
images::LayeredImage rasterAsRender(const images::LayeredImage& layers);

}  // namespace truelight::grading
