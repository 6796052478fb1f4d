// Hostile image files: headers declaring huge images (decompression bombs), truncated
// downloads, wrong extensions, other formats, damaged data, non-finite texels. Each is refused
// with an AssetError naming the file, before its texels are decoded where the header is the
// problem; none may crash or take the machine's memory.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <zlib.h>

#include <cmath>
#include <limits>
#include <random>

#include "image_writers.hpp"
#include "test_files.hpp"
#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

using image_writers::writeWithOiio;
using test_files::put;
using test_files::putBigEndian;
using test_files::TempFolder;

void chunk(std::string& png, const char* type, const std::string& data) {
  putBigEndian(png, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  png += body;
  putBigEndian(png, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()),
                                                     static_cast<uInt>(body.size()))));
}

// A PNG whose header declares width x height (8-bit RGB) and whose data holds `rows` rows of
// zeros, compressed, as a decompression bomb is made.
std::string pngDeclaring(std::uint32_t width, std::uint32_t height, std::uint32_t rows) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  putBigEndian(header, width);
  putBigEndian(header, height);
  header += std::string("\x08\x02\x00\x00\x00", 5);
  chunk(png, "IHDR", header);
  const std::string raw(
      static_cast<std::size_t>(rows) * (1 + 3 * std::size_t{std::min(width, 4096u)}), '\0');
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string compressed(size, '\0');
  compress(reinterpret_cast<Bytef*>(compressed.data()), &size,
           reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()));
  compressed.resize(size);
  chunk(png, "IDAT", compressed);
  chunk(png, "IEND", "");
  return png;
}

std::string smallImage(const TempFolder& folder, const char* name, int channels,
                       OIIO::TypeDesc type = OIIO::TypeDesc::UINT8) {
  const auto file = folder / name;
  std::vector<float> values(static_cast<std::size_t>(8 * 6 * channels));
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<float>(i % 7) / 7.0f;
  writeWithOiio(file, 8, 6, channels, type, values);
  return test_files::readFileBytes(file);
}

struct HostileImage {
  const char* name;
  const char* fileName;
  std::string bytes;
  const char* expected;
};

std::string bmpHeader(std::int32_t width, std::int32_t height, std::uint16_t bits,
                      std::uint32_t compression, std::uint32_t paletteColours = 0,
                      std::uint32_t headerBytes = 40) {
  std::string bmp = "BM";
  put(bmp, std::uint32_t{0});
  put(bmp, std::uint32_t{0});
  put(bmp, static_cast<std::uint32_t>(14 + headerBytes + 4 * paletteColours));
  put(bmp, headerBytes);
  put(bmp, width);
  put(bmp, height);
  put(bmp, std::uint16_t{1});
  put(bmp, bits);
  put(bmp, compression);
  for (int i = 0; i < 3; ++i) put(bmp, std::uint32_t{0});
  put(bmp, paletteColours);
  put(bmp, std::uint32_t{0});
  bmp.resize(14 + headerBytes, '\0');
  for (std::uint32_t i = 0; i < paletteColours; ++i) put(bmp, std::uint32_t{0x00ff8040});
  return bmp;
}

std::vector<HostileImage> hostileImages() {
  const TempFolder folder;
  const std::string png = smallImage(folder, "p.png", 3);
  const std::string jpeg = smallImage(folder, "j.jpg", 3);
  std::string hugeJpeg = jpeg;
  // The SOF0 marker's height and width (at offsets 5 and 7 after FF C0) set to 60000.
  const std::size_t sof = hugeJpeg.find("\xff\xc0");
  hugeJpeg[sof + 5] = hugeJpeg[sof + 7] = '\xea';
  hugeJpeg[sof + 6] = hugeJpeg[sof + 8] = '\x60';
  std::string badCrc = png;
  badCrc[29] = static_cast<char>(badCrc[29] ^ 1);  // the IHDR checksum
  std::string badData = png;
  const std::size_t idat = badData.find("IDAT");
  for (std::size_t i = idat + 6; i < idat + 16; ++i) badData[i] = '\x55';
  std::string palette4 = bmpHeader(2, 1, 4, 0, 2);
  palette4 += std::string("\x0f\0\0\0", 4);  // pixel 1 uses colour 15 of 2
  std::string masks = bmpHeader(1, 1, 32, 3);
  for (const std::uint32_t mask : {0x00ff00ffu, 0x0000ff00u, 0x000000ffu}) put(masks, mask);
  masks += std::string(4, '\0');
  // A text chunk declaring 1.2 GB in a file of a few hundred bytes (found by texture_fuzzer):
  // libpng allocated and zeroed the declared length before reading.
  std::string hugeText = png.substr(0, 33);
  putBigEndian(hugeText, std::uint32_t{1263818781});
  hugeText += "tEXtComment";
  const std::string exr = smallImage(folder, "e.exr", 3, OIIO::TypeDesc::HALF);
  const auto exrWith = [&](std::uint32_t flags) {
    std::string patched = exr;
    patched[5] = static_cast<char>(patched[5] | (flags >> 8));
    return patched;
  };
  // The data window set to 16000 x 16000 (its box2i follows the attribute's name, type and size).
  std::string exrBomb = exr;
  const std::size_t window = exrBomb.find(std::string("dataWindow\0box2i\0", 17)) + 17 + 4;
  std::string box;
  for (const std::int32_t v : {0, 0, 15999, 15999}) put(box, v);
  exrBomb.replace(window, 16, box);
  std::string hugeAttribute = std::string("\x76\x2f\x31\x01\x02\0\0\0comment\0string\0", 23);
  put(hugeAttribute, std::int32_t{2000000000});
  hugeAttribute += "a short comment";
  // A box2i declaring 144 bytes (OpenEXR reads 16 and parses the rest as attributes).
  std::string longBox = std::string("\x76\x2f\x31\x01\x02\0\0\0displayWindow\0box2i\0", 28);
  put(longBox, std::int32_t{144});
  longBox += std::string(144, '\0');
  std::string gif = "GIF89a";
  gif += std::string(20, '\0');
  return {
      {"PngDecompressionBomb", "bomb.png", pngDeclaring(16000, 16000, 64),
       "the image is 16000x16000, which takes 3.8 GiB as RGBA float"},
      {"PngSideTooLong", "wide.png", pngDeclaring(20000, 1, 1),
       "the image is 20000x1; at most 16384 texels a side"},
      {"PngZeroWidth", "zero.png", pngDeclaring(0, 4, 1), "not a valid PNG"},
      {"PngWidthBeyondSpec", "big.png", pngDeclaring(0x80000000u, 1, 1), "not a valid PNG"},
      {"PngTooFewRows", "rows.png", pngDeclaring(64, 64, 2), "not a valid PNG"},
      {"PngBadChecksum", "crc.png", badCrc, "not a valid PNG"},
      {"PngDamagedData", "data.png", badData, "not a valid PNG"},
      {"PngWithoutEnd", "end.png", png.substr(0, png.size() - 12), "not a valid PNG"},
      {"PngHugeTextChunk", "text.png", hugeText,
       "chunk \"tEXt\" at byte 33 declares 1263818781 bytes, but the file ends 3 bytes after"},
      {"JpegHugeHeader", "huge.jpg", hugeJpeg,
       "the image is 60000x60000; at most 16384 texels a side"},
      {"JpegTruncated", "cut.jpg", jpeg.substr(0, jpeg.size() * 2 / 3),
       "not a valid JPEG: Premature end of JPEG file"},
      {"JpegOnlyMarker", "marker.jpg", "\xff\xd8\xff", "not a valid JPEG"},
      {"BmpRle", "rle.bmp", bmpHeader(4, 4, 8, 1, 2) + std::string(16, '\0'),
       "RLE-compressed BMP images are not read"},
      {"BmpEmbeddedPng", "png.bmp", bmpHeader(4, 4, 24, 5) + png, "holding a JPEG or PNG"},
      {"BmpTruncatedRows", "rows.bmp", bmpHeader(100, 100, 24, 0) + std::string(1000, '\0'),
       "its pixel rows need 30000 bytes from byte 54, but the file has 1054 bytes"},
      {"BmpPaletteIndex", "palette.bmp", palette4, "pixel (1, 0) uses colour 15 of a palette of 2"},
      {"BmpSplitMask", "masks.bmp", masks, "the red mask is not contiguous"},
      {"BmpHugeHeader", "huge.bmp", bmpHeader(30000, 30000, 24, 0),
       "the image is 30000x30000; at most 16384"},
      {"BmpBomb", "bomb.bmp", bmpHeader(16000, -16000, 24, 0),
       "the image is 16000x16000, which takes 3.8 GiB"},
      {"BmpNegativeWidth", "neg.bmp", bmpHeader(-5, 5, 24, 0), "its width is -5"},
      {"BmpNoRows", "flat.bmp", bmpHeader(5, 0, 24, 0), "it has no pixels"},
      {"BmpSevenBits", "seven.bmp", bmpHeader(5, 5, 7, 0), "7 bits a pixel"},
      {"BmpOs2V2Header", "os2.bmp", bmpHeader(5, 5, 24, 0, 0, 64), "a header of 64 bytes"},
      {"BmpCutHeader", "cut.bmp", bmpHeader(5, 5, 24, 0).substr(0, 20), "ends inside its header"},
      {"BmpLyingPalette", "lie.bmp", bmpHeader(5, 5, 8, 0, 0).substr(0, 54) + "xx",
       "ends inside its header or palette"},
      {"Gif", "anim.png", gif, "not a PNG, JPEG, BMP or EXR image (a GIF image)"},
      {"Tiff", "t.png", std::string("II*\0", 4) + std::string(16, '\0'), "(a TIFF image)"},
      {"Html", "t.jpg", "<!DOCTYPE html><title>404 Not Found</title>",
       "it starts with \"<!DOCTYPE html><\")"},
      {"Empty", "empty.png", "", "the image file is empty"},
      {"ExrMagicOnly", "m.exr", "\x76\x2f\x31\x01", "not a valid EXR"},
      {"ExrMultiPart", "parts.exr", exrWith(0x1000), "multi-part EXR files are not read"},
      {"ExrDeep", "deep.exr", exrWith(0x800), "deep EXR files are not textures"},
      {"ExrHugeAttribute", "attr.exr", hugeAttribute,
       "attribute \"comment\" at byte 8 declares 2000000000 bytes, but the file has 15 after it"},
      {"ExrWindowBeyondFile", "window.exr", exrBomb,
       "its 16000x16000 data window needs an offset table of"},
      {"ExrBomb", "bomb.exr", exrBomb + std::string(16000 * 8, '\0'),
       "the image is 16000x16000, which takes 3.8 GiB as RGBA float"},
      {"ExrMismatchedAttribute", "box.exr", longBox,
       "attribute \"displayWindow\" (\"box2i\"): declares 144 bytes; its type has 16"},
      {"ExrTruncatedHeader", "cut.exr", exr.substr(0, 40),
       "bytes, but the file has 13 after it (truncated?)"},
  };
}

class HostileImages : public ::testing::TestWithParam<HostileImage> {};

TEST_P(HostileImages, AreRefusedSayingWhy) {
  const TempFolder folder;
  const HostileImage& c = GetParam();
  const auto file = folder.write(c.fileName, c.bytes);
  try {
    const Image image = loadImage(file);
    FAIL() << "accepted as " << image.width << "x" << image.height;
  } catch (const AssetError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(message.starts_with(file.string() + ": ")) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(ImageFiles, HostileImages, ::testing::ValuesIn(hostileImages()),
                         [](const ::testing::TestParamInfo<HostileImage>& entry) {
                           return std::string(entry.param.name);
                         });

// A truncated download of each format, cut at every length: refused, never read past its end.
TEST(ImageFiles, EveryTruncationIsRefused) {
  const TempFolder folder;
  int tried = 0;
  for (const auto& [name, channels, type] :
       std::vector<std::tuple<const char*, int, OIIO::TypeDesc>>{
           {"t.png", 4, OIIO::TypeDesc::UINT8},
           {"t.jpg", 3, OIIO::TypeDesc::UINT8},
           {"t.bmp", 3, OIIO::TypeDesc::UINT8},
           {"t.exr", 4, OIIO::TypeDesc::HALF}}) {
    const std::string whole = smallImage(folder, name, channels, type);
    int refused = 0;
    for (std::size_t length = 0; length < whole.size(); ++length) {
      const auto file = folder.write(std::string("cut-") + name, whole.substr(0, length));
      try {
        loadImage(file);
      } catch (const AssetError&) {
        ++refused;
      }
    }
    // JPEG and BMP files may end in bytes a reader never needs (an end marker, row padding).
    EXPECT_GE(refused, static_cast<int>(whole.size()) - 2) << name;
    tried += static_cast<int>(whole.size());
  }
  RecordProperty("truncations", tried);
}

// Seeded byte flips: each result loads or is refused with an AssetError.
TEST(ImageFiles, ByteFlipsOnlyThrowAssetErrors) {
  const TempFolder folder;
  std::mt19937 random(20240612u);
  for (const char* name : {"f.png", "f.jpg", "f.bmp", "f.exr"}) {
    const std::string whole = smallImage(folder, name, 3);
    for (int round = 0; round < 150; ++round) {
      std::string mutated = whole;
      for (int flip = 0; flip < 1 + static_cast<int>(random() % 4); ++flip) {
        mutated[random() % mutated.size()] = static_cast<char>(random() % 256);
      }
      const auto file = folder.write(std::string("flip-") + name, mutated);
      try {
        loadImage(file);
      } catch (const AssetError&) {
      } catch (const std::exception& error) {
        ADD_FAILURE() << name << " round " << round << ": " << error.what();
      }
    }
  }
}

// A file is read by its content: a PNG named .jpg and a JPEG named .png load as what they are.
TEST(ImageFiles, ExtensionsPlayNoPart) {
  const TempFolder folder;
  const auto png = folder.write("photo.jpg", smallImage(folder, "a.png", 3));
  const auto jpeg = folder.write("icon.png", smallImage(folder, "b.jpg", 3));
  const auto noExtension = folder.write("texture", smallImage(folder, "c.bmp", 3));
  EXPECT_EQ(loadImage(png).width, 8);
  EXPECT_EQ(loadImage(jpeg).width, 8);
  EXPECT_EQ(loadImage(noExtension).height, 6);
}

TEST(ImageFiles, CmykJpegIsRefused) {
  const TempFolder folder;
  const auto file = folder / "print.jpg";
  image_writers::writeCmykJpeg(file, 4, 4);
  try {
    loadImage(file);
    FAIL() << "accepted";
  } catch (const AssetError& error) {
    EXPECT_NE(std::string(error.what()).find("CMYK JPEG images are not read"), std::string::npos)
        << error.what();
  }
}

std::string imageError(const std::filesystem::path& file) {
  try {
    loadImage(file);
  } catch (const AssetError& error) {
    return error.what();
  }
  return "";
}

// Non-finite and overflowing texels name the first bad texel and its channel.
TEST(ImageFiles, BadTexelsAreNamed) {
  const TempFolder folder;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  struct Case {
    int x, y, channel;
    float value;
    const char* expected;
  };
  for (const Case& c : {Case{3, 1, 1, nan, "texel (3, 1) channel G is nan"},
                        Case{0, 0, 3, inf, "texel (0, 0) channel A is inf"},
                        Case{4, 2, 0, -inf, "texel (4, 2) channel R is -inf"},
                        Case{1, 2, 2, 1e30f, "texel (1, 2) channel B is 1.00000002e+30"}}) {
    std::vector<float> values(5 * 3 * 4, 0.5f);
    values[static_cast<std::size_t>(4 * (c.y * 5 + c.x) + c.channel)] = c.value;
    values[4 * 14 + 1] = nan;  // a later bad texel is not the one named
    const auto file = folder / "bad.exr";
    writeWithOiio(file, 5, 3, 4, OIIO::TypeDesc::FLOAT, values);
    const std::string message = imageError(file);
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_NE(message.find("must be finite and within +-1e6"), std::string::npos) << message;
  }
  // A grey EXR names its own channel.
  const auto grey = folder / "grey.exr";
  writeWithOiio(grey, 2, 1, 1, OIIO::TypeDesc::HALF, std::vector<float>{0.0f, inf});
  EXPECT_NE(imageError(grey).find("texel (1, 0) channel Y is inf"), std::string::npos)
      << imageError(grey);
}

TEST(ImageFiles, ExrWithoutColourChannelsIsRefused) {
  const TempFolder folder;
  const auto file = folder / "depth.exr";
  auto out = OIIO::ImageOutput::create(file.string());
  OIIO::ImageSpec spec(2, 2, 2, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z", "diffuse.R"};
  ASSERT_TRUE(out->open(file.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, std::vector<float>(8, 1.0f).data()));
  out->close();
  EXPECT_NE(imageError(file).find("needs channels R, G, B (and A), or one channel (and A); this "
                                  "one has Z, diffuse.R"),
            std::string::npos)
      << imageError(file);
  // Two channels as OpenImageIO names them by default (R, G): not a colour, not grey and alpha.
  writeWithOiio(file, 2, 2, 2, OIIO::TypeDesc::HALF, std::vector<float>(8, 1.0f));
  EXPECT_NE(imageError(file).find("this one has G, R"), std::string::npos) << imageError(file);
}

// What is not a regular file is refused by what it is, before anything is read (a named pipe
// without a writer would otherwise block the read forever).
TEST(ImageFiles, NonRegularFilesAreRefused) {
  const TempFolder folder;
  std::filesystem::create_directory(folder / "tex.png");
  ASSERT_EQ(::mkfifo((folder / "pipe.png").c_str(), 0600), 0);
  EXPECT_EQ(imageError(folder / "tex.png"),
            (folder / "tex.png").string() +
                ": is a folder, not an image file (only regular files are read)");
  EXPECT_NE(imageError(folder / "pipe.png").find("is a named pipe (FIFO)"), std::string::npos);
  EXPECT_NE(imageError("/dev/zero").find("/dev/zero: is a character device"), std::string::npos);
  EXPECT_EQ(imageError(folder / "missing.png"),
            (folder / "missing.png").string() + ": no such image file");
}

}  // namespace
}  // namespace truelight::scenes
