// A float image made of named layers (`raster.R`, `reference.G`, `mask.Y`...), as tev, Nuke and
// OpenImageIO name the channels of a multi-layer EXR, and its lossless EXR file form.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "truelight/images/plane_allocator.hpp"

namespace truelight::images {

// Reading or writing an image failed; the message names the file and the reason.
class ImageIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The default layer: its channels are written to an EXR without a prefix (plain `R`, `G`, `B`,
// the layer a viewer shows first), and a file's channels without a layer (an EXR's plain `R`, a
// PNG's) are read into it.
inline constexpr const char* kDefaultLayer = "image";

class LayeredImage {
 public:
  LayeredImage(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // Adds the channels `layer.c` for each c in `channels` (e.g. "raster", {"R", "G", "B", "A"}),
  // initialized to zero. Throws std::invalid_argument on a duplicate or empty name.
  void addLayer(const std::string& layer, const std::vector<std::string>& channels);
  bool hasChannel(const std::string& fullName) const;
  // The plane of one channel (row-major, row 0 at the top), by its full name `layer.c`.
  Plane& channel(const std::string& fullName);
  const Plane& channel(const std::string& fullName) const;
  const std::vector<std::string>& channelNames() const { return names_; }

  // Text attributes carried with the image (what made it: docs/REPORTS.md, "Provenance"), in
  // the order first set: an EXR's string header attributes. setAttribute replaces a value.
  using Attributes = std::vector<std::pair<std::string, std::string>>;
  const Attributes& attributes() const { return attributes_; }
  void setAttribute(const std::string& name, const std::string& value);

 private:
  int width_;
  int height_;
  std::vector<std::string> names_;
  std::vector<Plane> planes_;
  Attributes attributes_;
};

// The lossless EXR codecs (the lossy ones, DWAA/DWAB, B44 and PXR24, destroy small errors).
enum class ExrCompression { kPiz, kZip, kZips, kRle, kNone };

// Writes `image` as one 32-bit float EXR through OpenEXR, its line blocks compressed on every
// core, its attributes as string header attributes. The file is written through a files::AtomicFile
// (a private temporary in the same folder, renamed into place): a failure or an interruption never
// leaves a half-written file, and a symbolic link at the name is replaced, never followed.
void writeExr(const std::filesystem::path& file, const LayeredImage& image,
              ExrCompression compression = ExrCompression::kPiz);

// Writes the colour channels `layer.R/G/B[/A]` as an 8-bit PNG preview (libpng): the linear
// values clamped to [0, 1] (NaN as 0) and rounded, without sRGB encoding (textures are used as
// linear too), alpha as is. Encoded in memory and written through a files::AtomicFile, like
// writeExr.
void writePngPreview(const std::filesystem::path& file, const LayeredImage& image,
                     const std::string& layer);

// Reads every channel of an image file as float, its format told by its first bytes: an EXR
// through OpenEXR (its string header attributes as the image's attributes, in name order, at most
// kMaxExrAttributes) (decompressed on every core; deep and multi-part files and subsampled channels
// are refused), a PNG through libpng (8 or 16-bit v read as v * (1 / (2^n - 1)), alpha as stored:
// R, G, B[, A] or Y[, A] in the layer "image"; at most 16384 pixels a side, refused from the
// header). Any other format (JPEG, TIFF...) is an ImageIoError naming the file and the format.
LayeredImage readImage(const std::filesystem::path& file);

// The largest EXR read, refused from its header: at most kMaxExrSide pixels a side,
// kMaxExrPixels in all, kMaxExrChannels channels and kMaxExrBytes of float planes (a 1920x1080
// reference with its readings layers holds about 200 channels, 1.7 GB).
inline constexpr long long kMaxExrSide = 16384;
inline constexpr long long kMaxExrPixels = 1ll << 28;
inline constexpr long long kMaxExrChannels = 1024;
inline constexpr long long kMaxExrBytes = 1ll << 32;
inline constexpr std::size_t kMaxExrAttributes = 256;

// Reads two image files at once (each as readImage does): one file's decompression keeps the
// cores busy while the other's blocks are read and its planes are allocated. Throws the first
// file's error if both fail.
std::pair<LayeredImage, LayeredImage> readImages(const std::filesystem::path& first,
                                                 const std::filesystem::path& second);

}  // namespace truelight::images
