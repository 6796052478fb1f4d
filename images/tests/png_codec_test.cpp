// The PNG previews truelight writes and the images it reads without OpenImageIO: PNG decoded by
// libpng with the channels and values OpenImageIO gave (compared here against OpenImageIO
// itself), hostile PNGs refused, the formats truelight does not read named.
#include <png.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <OpenImageIO/deepdata.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "truelight/images/layered_image.hpp"
#include "truelight/images/plane_allocator.hpp"
#include "truelight/test_support/temp_folder.hpp"

namespace truelight::images {
namespace {

namespace fs = std::filesystem;

class PngCodecTest : public ::testing::Test {
 protected:
  const test_support::TempFolder folder_{"png"};
  const fs::path dir_ = folder_.path();
};

using test_support::readFileBytes;

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

// The message of the ImageIoError that reading `file` throws ("" if it reads).
std::string readError(const fs::path& file) {
  try {
    readImage(file);
  } catch (const ImageIoError& e) {
    return e.what();
  }
  return "";
}

// A PNG written by libpng itself, in the variants OpenImageIO never writes (palettes, tRNS,
// low bit depths, interlacing). `rows` holds the packed rows as libpng takes them.
struct PngVariant {
  int width;
  int height;
  int bitDepth;
  int colorType;
  bool interlaced;
  std::vector<unsigned char> rows;
  std::vector<png_color> palette;
  std::vector<unsigned char> paletteAlpha;
  int transparentGrey = -1;  // a grey image's tRNS colour key
};

bool writeVariantRows(png_structp png, png_infop info, std::FILE* out, const PngVariant& v) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, out);
  png_set_IHDR(png, info, v.width, v.height, v.bitDepth, v.colorType,
               v.interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (!v.palette.empty()) {
    png_set_PLTE(png, info, v.palette.data(), static_cast<int>(v.palette.size()));
  }
  if (!v.paletteAlpha.empty()) {
    png_set_tRNS(png, info, v.paletteAlpha.data(), static_cast<int>(v.paletteAlpha.size()),
                 nullptr);
  }
  if (v.transparentGrey >= 0) {
    png_color_16 key{};
    key.gray = static_cast<png_uint_16>(v.transparentGrey);
    png_set_tRNS(png, info, nullptr, 0, &key);
  }
  png_write_info(png, info);
  const std::size_t rowBytes = v.rows.size() / static_cast<std::size_t>(v.height);
  std::vector<png_bytep> rows;
  for (int y = 0; y < v.height; ++y) {
    rows.push_back(const_cast<png_bytep>(v.rows.data() + rowBytes * static_cast<std::size_t>(y)));
  }
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  return true;
}

void writeVariant(const fs::path& file, const PngVariant& v) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool written = writeVariantRows(png, info, out, v);
  png_destroy_write_struct(&png, &info);
  std::fclose(out);
  ASSERT_TRUE(written) << file;
}

// Every channel as OpenImageIO reads it, alpha left as stored (truelight does not multiply it
// into the colours), and the channel names it gives.
struct OiioImage {
  std::vector<std::string> names;
  std::vector<float> interleaved;
};

OiioImage readWithOiio(const fs::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(file.string(), &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  OiioImage image{spec.channelnames,
                  std::vector<float>(static_cast<std::size_t>(spec.image_pixels()) *
                                     static_cast<std::size_t>(spec.nchannels))};
  EXPECT_TRUE(
      in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.interleaved.data()));
  return image;
}

// truelight's reading of `file` is OpenImageIO's, channel for channel, bit for bit.
void expectSameAsOiio(const fs::path& file, const std::vector<std::string>& expectedNames) {
  const LayeredImage image = readImage(file);
  const OiioImage oiio = readWithOiio(file);
  ASSERT_EQ(oiio.names, expectedNames) << file;
  ASSERT_EQ(image.channelNames().size(), expectedNames.size()) << file;
  const std::size_t pixels = static_cast<std::size_t>(image.width()) * image.height();
  for (std::size_t c = 0; c < expectedNames.size(); ++c) {
    const std::string name = "image." + expectedNames[c];
    ASSERT_EQ(image.channelNames()[c], name) << file;
    const Plane& plane = image.channel(name);
    for (std::size_t p = 0; p < pixels; ++p) {
      ASSERT_EQ(plane[p], oiio.interleaved[p * expectedNames.size() + c])
          << file << " " << name << " pixel " << p;
    }
  }
}

LayeredImage colorImage(int width, int height, bool alpha) {
  LayeredImage image(width, height);
  image.addLayer("color", alpha ? std::vector<std::string>{"R", "G", "B", "A"}
                                : std::vector<std::string>{"R", "G", "B"});
  int v = 0;
  for (const std::string& name : image.channelNames()) {
    for (float& x : image.channel(name)) x = static_cast<float>(v++ % 256) * (1.0f / 255.0f);
  }
  return image;
}

TEST_F(PngCodecTest, PreviewsRoundTripInRgbAndRgba) {
  for (const bool alpha : {false, true}) {
    const LayeredImage image = colorImage(37, 11, alpha);
    const fs::path file = dir_ / (alpha ? "rgba.png" : "rgb.png");
    writePngPreview(file, image, "color");
    const LayeredImage back = readImage(file);
    ASSERT_EQ(back.width(), 37);
    ASSERT_EQ(back.height(), 11);
    const std::vector<std::string> names = alpha ? std::vector<std::string>{"R", "G", "B", "A"}
                                                 : std::vector<std::string>{"R", "G", "B"};
    ASSERT_EQ(back.channelNames().size(), names.size());
    for (const std::string& c : names) {
      // Alpha is kept as stored: a colour under alpha 0 comes back whole.
      EXPECT_EQ(back.channel("image." + c), image.channel("color." + c)) << file << " " << c;
    }
    expectSameAsOiio(file, names);
  }
}

// The preview's layout: 8-bit RGB(A), and every row unfiltered (filter byte 0), the cheap
// encoding the writer chose (png_codec.cpp has the measurement).
TEST_F(PngCodecTest, PreviewsAreEightBitAndUnfiltered) {
  const fs::path file = dir_ / "preview.png";
  writePngPreview(file, colorImage(64, 9, true), "color");
  const std::string bytes = readFileBytes(file);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(static_cast<int>(bytes[24]), 8);  // bit depth
  EXPECT_EQ(static_cast<int>(bytes[25]), 6);  // RGBA
  std::string compressed;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const auto byte = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i]));
    };
    const std::uint32_t length = (byte(0) << 24) | (byte(1) << 16) | (byte(2) << 8) | byte(3);
    if (bytes.substr(at + 4, 4) == "IDAT") compressed += bytes.substr(at + 8, length);
    at += 12 + length;
  }
  std::vector<unsigned char> raw(9 * (1 + 64 * 4));
  uLongf rawSize = raw.size();
  ASSERT_EQ(uncompress(raw.data(), &rawSize, reinterpret_cast<const Bytef*>(compressed.data()),
                       compressed.size()),
            Z_OK);
  ASSERT_EQ(rawSize, raw.size());
  for (int y = 0; y < 9; ++y) EXPECT_EQ(raw[static_cast<std::size_t>(y) * (1 + 64 * 4)], 0) << y;
}

TEST_F(PngCodecTest, ReadsSixteenBitAndGreyAsOpenImageIoDid) {
  std::vector<unsigned char> rgb16, grey16, grey, greyAlpha;
  for (int i = 0; i < 5 * 3 * 3; ++i) {
    const int v = (i * 4099 + 17) % 65536;
    rgb16.push_back(static_cast<unsigned char>(v >> 8));
    rgb16.push_back(static_cast<unsigned char>(v & 0xFF));
  }
  for (int i = 0; i < 256; ++i) {
    const int v = i * 257 - (i % 3);
    grey16.push_back(static_cast<unsigned char>(std::max(v, 0) >> 8));
    grey16.push_back(static_cast<unsigned char>(std::max(v, 0) & 0xFF));
    grey.push_back(static_cast<unsigned char>(i));
    greyAlpha.push_back(static_cast<unsigned char>(i));
    greyAlpha.push_back(static_cast<unsigned char>(255 - i));
  }
  writeVariant(dir_ / "rgb16.png", {5, 3, 16, PNG_COLOR_TYPE_RGB, false, rgb16, {}, {}});
  writeVariant(dir_ / "grey16.png", {16, 16, 16, PNG_COLOR_TYPE_GRAY, false, grey16, {}, {}});
  writeVariant(dir_ / "grey.png", {256, 1, 8, PNG_COLOR_TYPE_GRAY, false, grey, {}, {}});
  writeVariant(dir_ / "grey_alpha.png",
               {16, 16, 8, PNG_COLOR_TYPE_GRAY_ALPHA, true, greyAlpha, {}, {}});
  expectSameAsOiio(dir_ / "rgb16.png", {"R", "G", "B"});
  expectSameAsOiio(dir_ / "grey16.png", {"Y"});
  expectSameAsOiio(dir_ / "grey.png", {"Y"});
  expectSameAsOiio(dir_ / "grey_alpha.png", {"Y", "A"});
  // v / (2^n - 1): 16 bits are not cut to 8.
  const LayeredImage image = readImage(dir_ / "rgb16.png");
  EXPECT_EQ(image.channel("image.R")[0], 17.0f * (1.0f / 65535.0f));
  EXPECT_EQ(image.channel("image.G")[0], static_cast<float>(4099 + 17) * (1.0f / 65535.0f));
  EXPECT_EQ(readImage(dir_ / "grey.png").channel("image.Y")[255], 1.0f);
}

TEST_F(PngCodecTest, ExpandsPalettesTransparencyAndLowBitDepths) {
  const std::vector<png_color> palette{{10, 20, 30}, {40, 50, 60}, {255, 0, 128}};
  // 2 bits a pixel, 4 pixels a byte: indices 0 1 2 0 | 2 2 1 0.
  const std::vector<unsigned char> indices{0b00011000, 0b10100100};
  writeVariant(dir_ / "palette.png",
               {4, 2, 2, PNG_COLOR_TYPE_PALETTE, false, indices, palette, {}});
  writeVariant(dir_ / "palette_alpha.png",
               {4, 2, 2, PNG_COLOR_TYPE_PALETTE, false, indices, palette, {0, 128}});
  writeVariant(dir_ / "bits.png",
               {8, 2, 1, PNG_COLOR_TYPE_GRAY, true, {0b10110001, 0b01001110}, {}, {}});
  expectSameAsOiio(dir_ / "palette.png", {"R", "G", "B"});
  expectSameAsOiio(dir_ / "palette_alpha.png", {"R", "G", "B", "A"});
  expectSameAsOiio(dir_ / "bits.png", {"Y"});
  // A grey colour key: the pixels of that grey become transparent.
  writeVariant(dir_ / "keyed.png",
               {4, 1, 8, PNG_COLOR_TYPE_GRAY, false, {0, 7, 200, 7}, {}, {}, 7});
  expectSameAsOiio(dir_ / "keyed.png", {"Y", "A"});
  EXPECT_EQ(readImage(dir_ / "keyed.png").channel("image.A"), (Plane{1, 0, 1, 0}));
  const LayeredImage image = readImage(dir_ / "palette_alpha.png");
  Plane red;
  for (const int v : {10, 40, 255, 10, 255, 255, 40, 10})
    red.push_back(static_cast<float>(v) * (1.0f / 255.0f));
  EXPECT_EQ(image.channel("image.R"), red);
  EXPECT_EQ(image.channel("image.A")[0], 0.0f);
  EXPECT_EQ(image.channel("image.A")[1], 128.0f * (1.0f / 255.0f));
  EXPECT_EQ(image.channel("image.A")[2], 1.0f);  // beyond tRNS: opaque
  EXPECT_EQ(image.channel("image.R")[2], 1.0f);
  EXPECT_EQ(image.channel("image.B")[2], 128.0f * (1.0f / 255.0f));
  const Plane bits = readImage(dir_ / "bits.png").channel("image.Y");
  EXPECT_EQ(bits, (Plane{1, 0, 1, 1, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 1, 0}));
}

TEST_F(PngCodecTest, TruncatedOrCorruptPngsAreRefusedNamingTheFile) {
  const fs::path whole = dir_ / "whole.png";
  writePngPreview(whole, colorImage(40, 30, false), "color");
  const std::string bytes = readFileBytes(whole);
  // Cut inside the header, inside the pixel data, and just before IEND.
  for (const std::size_t size : {std::size_t{20}, bytes.size() / 2, bytes.size() - 12}) {
    const fs::path cut = dir_ / ("cut" + std::to_string(size) + ".png");
    writeBytes(cut, bytes.substr(0, size));
    const std::string message = readError(cut);
    EXPECT_EQ(message.rfind(cut.string() + ": not a valid PNG: ", 0), 0u)
        << size << ": " << message;
  }
  // A flipped byte in the pixel data: the chunk's CRC no longer matches.
  std::string corrupt = bytes;
  corrupt[corrupt.size() / 2] = static_cast<char>(corrupt[corrupt.size() / 2] ^ 0x5A);
  writeBytes(dir_ / "corrupt.png", corrupt);
  EXPECT_EQ(readError(dir_ / "corrupt.png")
                .rfind((dir_ / "corrupt.png").string() + ": not a valid PNG", 0),
            0u)
      << readError(dir_ / "corrupt.png");
}

void appendChunk(std::string& png, const std::string& type, const std::string& data,
                 std::uint32_t declaredLength) {
  for (int shift = 24; shift >= 0; shift -= 8)
    png += static_cast<char>((declaredLength >> shift) & 0xFF);
  const std::string body = type + data;
  png += body;
  const auto crc = static_cast<std::uint32_t>(
      crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size())));
  for (int shift = 24; shift >= 0; shift -= 8) png += static_cast<char>((crc >> shift) & 0xFF);
}

// A PNG's signature and IHDR for a `width` x `height` 8-bit RGBA image, nothing more.
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
  std::string ihdr;
  for (const std::uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) ihdr += static_cast<char>((v >> shift) & 0xFF);
  }
  ihdr += std::string{8, 6, 0, 0, 0};
  std::string png = "\x89PNG\r\n\x1a\n";
  appendChunk(png, "IHDR", ihdr, 13);
  return png;
}

// Runs `read` in a child process whose address space is capped 2 GiB above the parent's: a
// reader that allocated from a hostile header's claims would fail there, not exhaust the machine.
// The child's exit status: 0 when `read` returned true and the child's resident memory grew by
// less than 64 MiB (what a hostile declaration made a reader allocate and touch).
int inCappedChild(const std::function<bool()>& read) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::ifstream status("/proc/self/statm");
    std::size_t pages = 0;
    status >> pages;
    const rlim_t cap = pages * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t{2} << 30);
    const rlimit limit{cap, cap};
    setrlimit(RLIMIT_AS, &limit);
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    const bool refused = read();
    getrusage(RUSAGE_SELF, &after);
    _exit(!refused ? 1 : after.ru_maxrss - before.ru_maxrss >= 64 * 1024 ? 2 : 0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST_F(PngCodecTest, OversizedHeadersAreRefusedBeforeAllocating) {
  const fs::path wide = dir_ / "wide.png", huge = dir_ / "huge.png";
  writeBytes(wide, pngHeader(16385, 1));
  std::string hugePng = pngHeader(100000, 100000);
  appendChunk(hugePng, "IDAT", "", 0);
  writeBytes(huge, hugePng);
  const std::string limit =
      "is larger than truelight reads (16384 pixels a side, 2^28 pixels in all)";
  EXPECT_EQ(readError(wide), wide.string() + ": a PNG of 16385x1 pixels " + limit);
  // AddressSanitizer's shadow memory takes no address space cap: the reads run in the test
  // itself, for the sanitizer's checks of the refusals' paths.
  const auto guarded = [](const std::function<bool()>& read) {
    return detail::kMapsLargeBlocks ? inCappedChild(read) : (read() ? 0 : 1);
  };
  // 10^10 pixels: 160 GB of planes, were they allocated.
  EXPECT_EQ(guarded([&] {
              return readError(huge) == huge.string() + ": a PNG of 100000x100000 pixels " + limit;
            }),
            0);
  // A 600-byte file whose text chunk declares 1.2 GB (which libpng, unbounded, allocates).
  std::string text = pngHeader(1, 1);
  appendChunk(text, "tEXt", std::string(600, 'x'), 1200000000u);
  writeBytes(dir_ / "text.png", text);
  EXPECT_EQ(guarded([&] {
              return readError(dir_ / "text.png")
                         .rfind((dir_ / "text.png").string() + ": not a valid PNG", 0) == 0;
            }),
            0);
}

TEST_F(PngCodecTest, OtherFormatsAreRefusedWithTheirName) {
  const fs::path jpeg = dir_ / "photo.png";  // the name's extension does not matter
  {
    auto out = OIIO::ImageOutput::create("jpg");
    ASSERT_TRUE(out);
    const std::vector<unsigned char> pixels(4 * 4 * 3, 100);
    ASSERT_TRUE(out->open(jpeg.string(), OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close());
  }
  ASSERT_EQ(readFileBytes(jpeg).substr(0, 3), "\xFF\xD8\xFF");
  EXPECT_EQ(
      readError(jpeg),
      jpeg.string() + ": unsupported image format: a JPEG file (truelight reads OpenEXR and PNG)");
  writeBytes(dir_ / "notes.txt", "just some text\n");
  EXPECT_EQ(readError(dir_ / "notes.txt"),
            (dir_ / "notes.txt").string() +
                ": unsupported image format (truelight reads OpenEXR and PNG)");
  writeBytes(dir_ / "empty.png", "");
  EXPECT_EQ(readError(dir_ / "empty.png"),
            (dir_ / "empty.png").string() + ": cannot read: the file is empty");
  EXPECT_EQ(readError(dir_), dir_.string() + ": cannot read: Is a directory");
}

TEST_F(PngCodecTest, DeepAndMultiPartExrsAreRefused) {
  const fs::path deep = dir_ / "deep.exr", parts = dir_ / "parts.exr";
  {
    OIIO::ImageSpec spec(2, 2, 1, OIIO::TypeDesc::FLOAT);
    spec.deep = true;
    spec.channelnames = {"Z"};
    auto out = OIIO::ImageOutput::create("exr");
    ASSERT_TRUE(out && out->open(deep.string(), spec));
    OIIO::DeepData data(spec);
    ASSERT_TRUE(out->write_deep_image(data) && out->close()) << out->geterror();
  }
  {
    const OIIO::ImageSpec specs[2] = {OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT),
                                      OIIO::ImageSpec(2, 2, 3, OIIO::TypeDesc::FLOAT)};
    const std::vector<float> pixels(12, 0.5f);
    auto out = OIIO::ImageOutput::create("exr");
    ASSERT_TRUE(out && out->open(parts.string(), 2, specs));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    ASSERT_TRUE(out->open(parts.string(), specs[1], OIIO::ImageOutput::AppendSubimage));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close());
  }
  EXPECT_EQ(readError(deep), deep.string() +
                                 ": unsupported image format: a deep OpenEXR file (truelight "
                                 "reads OpenEXR and PNG)");
  EXPECT_EQ(readError(parts), parts.string() +
                                  ": unsupported image format: a multi-part OpenEXR file "
                                  "(truelight reads OpenEXR and PNG)");
}

}  // namespace
}  // namespace truelight::images
