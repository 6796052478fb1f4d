#include "truelight/images/layered_image.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <future>
#include <mutex>
#include <optional>
#include <string_view>
#include <system_error>
#include <thread>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTestFile.h>
#include <OpenEXR/ImfThreading.h>

#include "image_format.hpp"
#include "png_codec.hpp"
#include "truelight/files/atomic_file.hpp"

namespace truelight::images {

LayeredImage::LayeredImage(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  }
}

void LayeredImage::setAttribute(const std::string& name, const std::string& value) {
  for (auto& [existing, text] : attributes_) {
    if (existing == name) {
      text = value;
      return;
    }
  }
  attributes_.emplace_back(name, value);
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

Plane& LayeredImage::channel(const std::string& fullName) {
  const auto it = std::find(names_.begin(), names_.end(), fullName);
  if (it == names_.end()) throw std::out_of_range("no channel '" + fullName + "'");
  return planes_[static_cast<std::size_t>(it - names_.begin())];
}

const Plane& LayeredImage::channel(const std::string& fullName) const {
  return const_cast<LayeredImage*>(this)->channel(fullName);
}

namespace {

// OpenEXR compresses and decompresses line blocks on its global thread pool; without one it
// works on the calling thread alone. Two threads per core: a file keeps two line buffers per
// thread in flight, and RLE's buffers are one scanline each, too short to keep a core busy
// between hand-overs. Measured here (2 cores, reports_compare_bench): the error EXR's RLE write
// 223-238 ms with 2 threads, 145-196 ms with 4, 149 ms with 8; reading a PIZ pair unchanged.
void useAllCoresForExr() {
  static std::once_flag once;
  std::call_once(once, [] {
    const int threads = 2 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (Imf::globalThreadCount() < threads) Imf::setGlobalThreadCount(threads);
  });
}

// OpenEXR's output stream over an AtomicFile: writes gathered into blocks of 1 MiB (OpenEXR
// writes a line block's few header bytes and its data separately), and seeks (back to the line
// offset table, at the end) served by positioned writes.
class AtomicExrStream : public Imf::OStream {
 public:
  explicit AtomicExrStream(files::AtomicFile& file)
      : Imf::OStream(file.temporaryPath().c_str()), file_(file) {}

  void write(const char c[], int n) override {
    if (buffer_.size() + static_cast<std::size_t>(n) > kBlock) flush();
    if (static_cast<std::size_t>(n) >= kBlock) {
      writeAt({c, static_cast<std::size_t>(n)}, position_);
    } else {
      if (buffer_.empty()) bufferStart_ = position_;
      buffer_.append(c, static_cast<std::size_t>(n));
    }
    position_ += static_cast<std::uint64_t>(n);
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override {
    flush();
    position_ = position;
  }
  void flush() {
    if (buffer_.empty()) return;
    writeAt(buffer_, bufferStart_);
    buffer_.clear();
  }
  // Whether a write failed: OpenEXR's destructor, which writes the offset table, reports none.
  bool failed() const { return failed_; }

 private:
  void writeAt(std::string_view bytes, std::uint64_t offset) {
    try {
      file_.writeAt(bytes, offset);
    } catch (...) {
      failed_ = true;
      throw;
    }
  }

  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  files::AtomicFile& file_;
  std::string buffer_;
  std::uint64_t bufferStart_ = 0;
  std::uint64_t position_ = 0;
  bool failed_ = false;
};

// The layer and channel of an EXR channel name: "raster.R" is ("raster", "R"); a channel without
// a layer (a plain "R", as in a PNG) goes to the layer "image".
std::pair<std::string, std::string> splitChannelName(const std::string& name) {
  const auto dot = name.rfind('.');
  if (dot == std::string::npos) return {kDefaultLayer, name};
  return {name.substr(0, dot), name.substr(dot + 1)};
}

// Reads an EXR through OpenEXR straight into the planes: one slice per channel, converted to
// float by the library, no interleaved copy. Deep and multi-part files and subsampled channels
// are refused: truelight never writes them, and no plane of the image's size holds them.
LayeredImage readExr(const std::filesystem::path& file) {
  bool tiled = false, deep = false, multiPart = false;
  if (Imf::isOpenExrFile(file.c_str(), tiled, deep, multiPart) && (deep || multiPart)) {
    throw ImageIoError(detail::unsupportedFormatMessage(
        file, deep ? "a deep OpenEXR file" : "a multi-part OpenEXR file"));
  }
  Imf::InputFile in(file.c_str());
  const Imf::Header& header = in.header();
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    if (it.channel().xSampling != 1 || it.channel().ySampling != 1) {
      throw ImageIoError(detail::unsupportedFormatMessage(
          file, "an OpenEXR file with subsampled channels (" + std::string(it.name()) + ")"));
    }
  }
  // The header's size before a plane is allocated: a stranger's 1 KB file may declare any
  // window (and its width may not even fit an int).
  const Imath::Box2i window = header.dataWindow();
  const long long width = static_cast<long long>(window.max.x) - window.min.x + 1;
  const long long height = static_cast<long long>(window.max.y) - window.min.y + 1;
  long long channels = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) ++channels;
  if (width < 1 || height < 1 || width > kMaxExrSide || height > kMaxExrSide ||
      width * height > kMaxExrPixels || channels > kMaxExrChannels ||
      width * height * channels * 4 > kMaxExrBytes) {
    throw ImageIoError(file.string() + ": declares " + std::to_string(width) + "x" +
                       std::to_string(height) + " pixels and " + std::to_string(channels) +
                       " channels, over the limits (1 to " + std::to_string(kMaxExrSide) +
                       " pixels a side, 2^28 pixels, " + std::to_string(kMaxExrChannels) +
                       " channels, 4 GiB of float planes)");
  }
  LayeredImage image(static_cast<int>(width), static_cast<int>(height));
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
    const auto [layer, channel] = splitChannelName(it.name());
    image.addLayer(layer, {channel});
  }
  if (image.channelNames().empty()) throw ImageIoError(file.string() + ": empty image");
  Imf::FrameBuffer frame;
  auto it = header.channels().begin();
  for (const std::string& name : image.channelNames()) {
    frame.insert(it.name(), Imf::Slice::Make(Imf::FLOAT, image.channel(name).data(), window));
    ++it;
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  for (auto a = header.begin(); a != header.end(); ++a) {
    const auto* text = dynamic_cast<const Imf::StringAttribute*>(&a.attribute());
    if (text == nullptr) continue;
    if (image.attributes().size() == kMaxExrAttributes) break;
    image.setAttribute(a.name(), text->value());
  }
  return image;
}

Imf::Compression toImf(ExrCompression c) {
  switch (c) {
    case ExrCompression::kNone:
      return Imf::NO_COMPRESSION;
    case ExrCompression::kRle:
      return Imf::RLE_COMPRESSION;
    case ExrCompression::kZips:
      return Imf::ZIPS_COMPRESSION;
    case ExrCompression::kZip:
      return Imf::ZIP_COMPRESSION;
    case ExrCompression::kPiz:
      break;
  }
  return Imf::PIZ_COMPRESSION;
}

}  // namespace

void writeExr(const std::filesystem::path& file, const LayeredImage& image,
              ExrCompression compression) {
  const std::vector<std::string>& names = image.channelNames();
  if (names.empty()) throw ImageIoError(file.string() + ": an image needs at least one channel");
  useAllCoresForExr();
  Imf::Header header(image.width(), image.height());
  header.compression() = toImf(compression);
  // Every colour truelight writes is linear with Rec.709 primaries and a D65 white (sRGB's), the
  // default of OpenEXR's Chromaticities: said, so that a viewer need not assume it.
  Imf::addChromaticities(header, Imf::Chromaticities());
  for (const auto& [name, value] : image.attributes()) {
    if (header.find(name) != header.end()) {
      throw ImageIoError(file.string() + ": the attribute '" + name + "' is OpenEXR's own");
    }
    header.insert(name, Imf::StringAttribute(value));
  }
  Imf::FrameBuffer frame;
  const std::string defaultPrefix = std::string(kDefaultLayer) + ".";
  for (const std::string& name : names) {
    const std::string exrName =
        name.rfind(defaultPrefix, 0) == 0 ? name.substr(defaultPrefix.size()) : name;
    header.channels().insert(exrName, Imf::Channel(Imf::FLOAT));
    // OpenEXR only reads from a frame buffer given to an OutputFile.
    char* plane = const_cast<char*>(reinterpret_cast<const char*>(image.channel(name).data()));
    frame.insert(exrName, Imf::Slice(Imf::FLOAT, plane, sizeof(float),
                                     sizeof(float) * static_cast<std::size_t>(image.width())));
  }
  try {
    files::AtomicFile out(file);
    AtomicExrStream stream(out);
    {
      Imf::OutputFile exr(stream, header);
      exr.setFrameBuffer(frame);
      exr.writePixels(image.height());
      // The destructor writes the line offset table (a seek back, then the table).
    }
    stream.flush();
    if (stream.failed())
      throw ImageIoError(file.string() + ": cannot write: the file is incomplete");
    out.commit();
  } catch (const ImageIoError&) {
    throw;
  } catch (const files::FileWriteError& e) {
    throw ImageIoError(e.what());
  } catch (const std::exception& e) {
    throw ImageIoError(file.string() + ": cannot write: " + e.what());
  }
}

void writePngPreview(const std::filesystem::path& file, const LayeredImage& image,
                     const std::string& layer) {
  std::vector<const Plane*> planes;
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
  const std::string png = detail::encodePng(file, image.width(), image.height(),
                                            static_cast<int>(planes.size()), bytes.data());
  try {
    files::writeFileAtomically(file, png);
  } catch (const files::FileWriteError& e) {
    throw ImageIoError(e.what());
  }
}

LayeredImage readImage(const std::filesystem::path& file) {
  const detail::SniffedFormat sniffed = detail::sniffImageFormat(file);
  if (sniffed.format == detail::ImageFormat::kPng) return detail::readPng(file);
  if (sniffed.format != detail::ImageFormat::kOpenExr) {
    throw ImageIoError(detail::unsupportedFormatMessage(file, sniffed.name));
  }
  useAllCoresForExr();
  try {
    return readExr(file);
  } catch (const ImageIoError&) {
    throw;
  } catch (const std::exception& e) {
    throw ImageIoError(file.string() + ": cannot read: " + e.what());
  }
}

std::pair<LayeredImage, LayeredImage> readImages(const std::filesystem::path& first,
                                                 const std::filesystem::path& second) {
  useAllCoresForExr();
  std::future<LayeredImage> other;
  try {
    other = std::async(std::launch::async, [&] { return readImage(second); });
  } catch (const std::system_error&) {  // no thread to be had: one file after the other
    LayeredImage a = readImage(first);
    return {std::move(a), readImage(second)};
  }
  std::optional<LayeredImage> a;
  try {
    a = readImage(first);
  } catch (...) {
    other.wait();  // the second file's reading ends before its path goes out of scope
    throw;
  }
  return {std::move(*a), other.get()};
}

}  // namespace truelight::images
