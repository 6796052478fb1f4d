#include "truelight/reports/layered_image.hpp"

#include <algorithm>
#include <system_error>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

namespace truelight::reports {

LayeredImage::LayeredImage(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  }
}

void LayeredImage::addLayer(const std::string& layer, const std::vector<std::string>& channels) {
  if (layer.empty() || channels.empty()) {
    throw std::invalid_argument("a layer needs a name and at least one channel");
  }
  for (const std::string& c : channels) {
    const std::string name = layer + "." + c;
    if (c.empty() || hasChannel(name)) {
      throw std::invalid_argument("channel '" + name + "' is empty or already present");
    }
    names_.push_back(name);
    planes_.emplace_back(static_cast<std::size_t>(width_) * height_, 0.0f);
  }
}

bool LayeredImage::hasChannel(const std::string& fullName) const {
  return std::find(names_.begin(), names_.end(), fullName) != names_.end();
}

std::vector<float>& LayeredImage::channel(const std::string& fullName) {
  const auto it = std::find(names_.begin(), names_.end(), fullName);
  if (it == names_.end()) throw std::out_of_range("no channel '" + fullName + "'");
  return planes_[static_cast<std::size_t>(it - names_.begin())];
}

const std::vector<float>& LayeredImage::channel(const std::string& fullName) const {
  return const_cast<LayeredImage*>(this)->channel(fullName);
}

namespace {

// Writes `pixels` (interleaved, of spec.format) to a temporary file beside `file`, then renames it.
void writeAtomically(const std::filesystem::path& file, const char* format,
                     const OIIO::ImageSpec& spec, const void* pixels) {
  const std::filesystem::path temporary =
      file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(getpid()));
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw ImageIoError(file.string() + ": no " + format + " writer: " + OIIO::geterror());
  if (!out->open(temporary.string(), spec) || !out->write_image(spec.format, pixels) ||
      !out->close()) {
    const std::string reason = out->geterror();
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ImageIoError(file.string() + ": cannot write: " + reason);
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw ImageIoError(file.string() +
                       ": cannot move the written file into place: " + ec.message());
  }
}

}  // namespace

void writeExr(const std::filesystem::path& file, const LayeredImage& image) {
  const std::size_t channels = image.channelNames().size();
  if (channels == 0) throw ImageIoError(file.string() + ": an image needs at least one channel");
  const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
  std::vector<float> interleaved(pixels * channels);
  for (std::size_t c = 0; c < channels; ++c) {
    const std::vector<float>& plane = image.channel(image.channelNames()[c]);
    for (std::size_t p = 0; p < pixels; ++p) interleaved[p * channels + c] = plane[p];
  }
  OIIO::ImageSpec spec(image.width(), image.height(), static_cast<int>(channels),
                       OIIO::TypeDesc::FLOAT);
  spec.channelnames = image.channelNames();
  spec.attribute("compression", "piz");
  writeAtomically(file, "exr", spec, interleaved.data());
}

void writePngPreview(const std::filesystem::path& file, const LayeredImage& image,
                     const std::string& layer) {
  std::vector<const std::vector<float>*> planes;
  for (const char* c : {"R", "G", "B", "A"}) {
    const std::string name = layer + "." + c;
    if (image.hasChannel(name)) planes.push_back(&image.channel(name));
  }
  if (planes.size() < 3) throw ImageIoError(file.string() + ": no RGB layer '" + layer + "'");
  const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
  std::vector<unsigned char> bytes(pixels * planes.size());
  for (std::size_t p = 0; p < pixels; ++p) {
    for (std::size_t c = 0; c < planes.size(); ++c) {
      const float v = (*planes[c])[p];
      const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;  // NaN -> 0
      bytes[p * planes.size() + c] = static_cast<unsigned char>(clamped * 255.0f + 0.5f);
    }
  }
  OIIO::ImageSpec spec(image.width(), image.height(), static_cast<int>(planes.size()),
                       OIIO::TypeDesc::UINT8);
  writeAtomically(file, "png", spec, bytes.data());
}

LayeredImage readImage(const std::filesystem::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw ImageIoError(file.string() + ": cannot read: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw ImageIoError(file.string() + ": empty image");
  }
  std::vector<float> interleaved(static_cast<std::size_t>(spec.width) * spec.height *
                                 spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, interleaved.data())) {
    throw ImageIoError(file.string() + ": cannot read: " + in->geterror());
  }
  LayeredImage image(spec.width, spec.height);
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * spec.height;
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string& name = spec.channelnames[c];
    const auto dot = name.rfind('.');
    // A channel without a layer (a plain "R", as in a PNG) goes to the layer "image".
    const std::string layer = dot == std::string::npos ? "image" : name.substr(0, dot);
    const std::string channel = dot == std::string::npos ? name : name.substr(dot + 1);
    image.addLayer(layer, {channel});
    std::vector<float>& plane = image.channel(layer + "." + channel);
    for (std::size_t p = 0; p < pixels; ++p) plane[p] = interleaved[p * spec.nchannels + c];
  }
  return image;
}

}  // namespace truelight::reports
