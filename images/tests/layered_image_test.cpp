#include "truelight/images/layered_image.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "truelight/images/render_layers.hpp"
#include "truelight/test_support/temp_folder.hpp"

namespace truelight::images {
namespace {

class LayeredImageTest : public ::testing::Test {
 protected:
  const test_support::TempFolder folder_{"layered"};
  const std::filesystem::path dir_ = folder_.path();
};

LayeredImage sampleImage() {
  LayeredImage image(7, 3);
  image.addLayer("raster", {"R", "G", "B", "A"});
  image.addLayer("mask", {"Y"});
  for (std::size_t p = 0; p < 21; ++p) {
    image.channel("raster.R")[p] = 1e-7f * static_cast<float>(p);  // tiny: must survive
    image.channel("raster.G")[p] = -3.25f;
    image.channel("raster.B")[p] = 65504.0f * 4.0f;  // beyond half's range
    image.channel("raster.A")[p] = 0.5f;
    image.channel("mask.Y")[p] = static_cast<float>(p % 5);
  }
  return image;
}

TEST_F(LayeredImageTest, RoundTripsEveryChannelExactly) {
  const LayeredImage image = sampleImage();
  const auto file = dir_ / "views.exr";
  writeExr(file, image);
  const LayeredImage back = readImage(file);
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 3);
  for (const std::string& name : image.channelNames()) {
    ASSERT_TRUE(back.hasChannel(name)) << name;
    EXPECT_EQ(back.channel(name), image.channel(name)) << name;
  }
}

TEST_F(LayeredImageTest, WritesFloatPizWithLayerDotChannelNames) {
  const auto file = dir_ / "views.exr";
  writeExr(file, sampleImage());
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(in->spec().get_string_attribute("compression"), "piz");
  const auto& names = in->spec().channelnames;
  EXPECT_NE(std::find(names.begin(), names.end(), "raster.G"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "mask.Y"), names.end());
}

// The default layer is the file's plain R, G, B (what a viewer shows first) and reads back as
// itself, the other layers keeping their prefix.
TEST_F(LayeredImageTest, TheDefaultLayerIsWrittenWithoutAPrefix) {
  LayeredImage image(2, 1);
  image.addLayer(kDefaultLayer, {"R", "G", "B"});
  image.addLayer("raster", {"R"});
  image.channel(std::string(kDefaultLayer) + ".G") = Plane{0.25f, 0.5f};
  const auto file = dir_ / "default.exr";
  writeExr(file, image);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  std::vector<std::string> names = in->spec().channelnames;
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"B", "G", "R", "raster.R"}));
  EXPECT_EQ(in->spec().channelnames[0], "R");  // OIIO lists R, G, B first: the default layer
  const LayeredImage back = readImage(file);
  EXPECT_EQ(back.channel(std::string(kDefaultLayer) + ".G"), (Plane{0.25f, 0.5f}));
  EXPECT_TRUE(back.hasChannel("raster.R"));
}

TEST_F(LayeredImageTest, AttributesAreStringHeaderAttributes) {
  LayeredImage image = sampleImage();
  image.setAttribute("scene.file", "/tmp/a scene.json");
  image.setAttribute("gl.renderer", "first");
  image.setAttribute("gl.renderer", "llvmpipe (LLVM 15.0.6, 256 bits)");  // replaces
  ASSERT_EQ(image.attributes().size(), 2u);
  const auto file = dir_ / "views.exr";
  writeExr(file, image);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().get_string_attribute("scene.file"), "/tmp/a scene.json");
  EXPECT_EQ(in->spec().get_string_attribute("gl.renderer"), "llvmpipe (LLVM 15.0.6, 256 bits)");
  // Linear Rec.709 primaries, D65 white: OpenImageIO lists them as 8 floats.
  const OIIO::ParamValue* chromaticities = in->spec().find_attribute("chromaticities");
  ASSERT_NE(chromaticities, nullptr);
  ASSERT_EQ(chromaticities->nvalues() * chromaticities->type().basevalues(), 8);
  const float* xy = static_cast<const float*>(chromaticities->data());
  const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(xy[i], rec709[i]) << i;
  const LayeredImage back = readImage(file);
  // An EXR header keeps its attributes in name order.
  LayeredImage::Attributes sorted = image.attributes();
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(back.attributes(), sorted);
  // OpenEXR's own attributes are not the image's to write.
  image.setAttribute("compression", "none");
  EXPECT_THROW(writeExr(dir_ / "clash.exr", image), ImageIoError);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "clash.exr"));
}

TEST_F(LayeredImageTest, EveryLosslessCodecRoundTripsExactly) {
  const LayeredImage image = sampleImage();
  const std::pair<ExrCompression, const char*> codecs[] = {{ExrCompression::kPiz, "piz"},
                                                           {ExrCompression::kZip, "zip"},
                                                           {ExrCompression::kZips, "zips"},
                                                           {ExrCompression::kRle, "rle"},
                                                           {ExrCompression::kNone, "none"}};
  for (const auto& [codec, name] : codecs) {
    const auto file = dir_ / (std::string(name) + ".exr");
    writeExr(file, image, codec);
    auto in = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(in) << name;
    EXPECT_EQ(in->spec().format, OIIO::TypeDesc::FLOAT) << name;
    EXPECT_EQ(in->spec().get_string_attribute("compression"), name);
    const LayeredImage back = readImage(file);
    for (const std::string& channel : image.channelNames()) {
      ASSERT_TRUE(back.hasChannel(channel)) << name << " " << channel;
      EXPECT_EQ(back.channel(channel), image.channel(channel)) << name << " " << channel;
    }
  }
}

// EXRs written by other tools: channels without a layer, a data window away from the origin,
// half floats.
TEST_F(LayeredImageTest, ReadsForeignExrs) {
  OIIO::ImageSpec spec(3, 2, 3, OIIO::TypeDesc::HALF);
  spec.x = 5;
  spec.y = 7;
  spec.attribute("compression", "zip");
  const float pixels[18] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17};
  const auto file = dir_ / "foreign.exr";
  auto out = OIIO::ImageOutput::create("exr");
  ASSERT_TRUE(out && out->open(file.string(), spec) &&
              out->write_image(OIIO::TypeDesc::FLOAT, pixels) && out->close());
  const LayeredImage back = readImage(file);
  ASSERT_EQ(back.width(), 3);
  ASSERT_EQ(back.height(), 2);
  EXPECT_EQ(back.channel("image.R"), (Plane{0, 3, 6, 9, 12, 15}));
  EXPECT_EQ(back.channel("image.B"), (Plane{2, 5, 8, 11, 14, 17}));
}

TEST_F(LayeredImageTest, TruncatedExrIsAnErrorNamingTheFile) {
  const auto whole = dir_ / "whole.exr";
  writeExr(whole, sampleImage(), ExrCompression::kNone);
  const auto cut = dir_ / "cut.exr";
  std::filesystem::copy_file(whole, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(whole) / 2);
  try {
    readImage(cut);
    FAIL() << "a truncated EXR should not read";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string() + ": cannot read"), std::string::npos)
        << e.what();
  }
}

// Small files whose headers declare windows 100000 and 2^32 pixels wide, three lines high (the
// dataWindow attribute rewritten in place, as a stranger's file can be; three lines keep the
// line offset table OpenEXR reads first the file's own): refused before any plane exists, the
// first by truelight's limits, the second by OpenEXR's own check of the window.
TEST_F(LayeredImageTest, AnExrDeclaringAHugeWindowIsRefusedFromItsHeader) {
  const auto file = dir_ / "huge.exr";
  const std::int32_t windows[2][4] = {{0, 0, 99999, 2}, {INT32_MIN, 0, INT32_MAX, 2}};
  const char* declared[2] = {": declares 100000x3 pixels", ": cannot read"};
  for (int w = 0; w < 2; ++w) {
    writeExr(file, sampleImage(), ExrCompression::kNone);
    std::string bytes;
    {
      std::ifstream in(file, std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), {});
    }
    const std::string attribute("dataWindow\0box2i\0", 17);
    const std::size_t at = bytes.find(attribute);
    ASSERT_NE(at, std::string::npos);
    // xMin yMin xMax yMax, after the attribute's size
    bytes.replace(at + attribute.size() + 4, sizeof windows[w],
                  std::string(reinterpret_cast<const char*>(windows[w]), sizeof windows[w]));
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    try {
      readImage(file);
      ADD_FAILURE() << "window " << w << " should be refused";
    } catch (const ImageIoError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + declared[w]), std::string::npos)
          << e.what();
    }
  }
}

TEST_F(LayeredImageTest, ReadsTwoFilesAtOnceEachWhole) {
  const auto a = dir_ / "a.exr", b = dir_ / "b.exr";
  const LayeredImage sample = sampleImage();
  writeExr(a, sample);
  LayeredImage other(5, 4);
  other.addLayer("reference", {"R", "G", "B"});
  for (std::size_t p = 0; p < 20; ++p) other.channel("reference.G")[p] = static_cast<float>(p);
  writeExr(b, other, ExrCompression::kRle);
  const auto [first, second] = readImages(a, b);
  ASSERT_EQ(first.channelNames().size(), sample.channelNames().size());
  for (const std::string& name : sample.channelNames()) {
    ASSERT_TRUE(first.hasChannel(name)) << name;
    EXPECT_EQ(first.channel(name), sample.channel(name)) << name;
  }
  ASSERT_EQ(second.width(), 5);
  EXPECT_EQ(second.channel("reference.G"), other.channel("reference.G"));
}

TEST_F(LayeredImageTest, ReadingTwoFilesNamesTheOneThatFails) {
  const auto good = dir_ / "good.exr", missing = dir_ / "missing.exr";
  const auto missingToo = dir_ / "missing-too.exr";
  writeExr(good, sampleImage());
  const auto failure = [](const std::filesystem::path& x, const std::filesystem::path& y) {
    try {
      readImages(x, y);
    } catch (const ImageIoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(failure(good, missing).find(missing.string()), std::string::npos);
  EXPECT_NE(failure(missing, good).find(missing.string()), std::string::npos);
  // Both unreadable: the first one's error.
  EXPECT_NE(failure(missing, missingToo).find(missing.string() + ":"), std::string::npos);
}

TEST_F(LayeredImageTest, FailureNamesTheFileAndLeavesNothingBehind) {
  const auto file = dir_ / "missing_folder" / "views.exr";
  try {
    writeExr(file, sampleImage());
    FAIL() << "writing into a missing folder should fail";
  } catch (const ImageIoError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

TEST_F(LayeredImageTest, ASymlinkAtAnOutputNameIsReplacedNotFollowed) {
  const auto victim = dir_ / "victim.txt";
  std::ofstream(victim) << "precious";
  std::filesystem::create_symlink(victim, dir_ / "view.exr");
  std::filesystem::create_symlink(victim, dir_ / "view.png");
  // And where a fixed or guessable temporary name would be.
  const std::string pid = std::to_string(getpid());
  for (const char* name : {".view.exr.tmp", ".view.png.tmp", "view.exr.tmp", "view.png.tmp"}) {
    std::filesystem::create_symlink(victim, dir_ / name);
    std::filesystem::create_symlink(victim, dir_ / (name + pid));
  }
  LayeredImage image = sampleImage();
  image.addLayer("color", {"R", "G", "B"});
  writeExr(dir_ / "view.exr", image);
  writePngPreview(dir_ / "view.png", image, "color");
  std::ifstream in(victim);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "precious");
  EXPECT_FALSE(std::filesystem::is_symlink(dir_ / "view.exr"));
  EXPECT_FALSE(std::filesystem::is_symlink(dir_ / "view.png"));
  EXPECT_EQ(readImage(dir_ / "view.exr").channelNames().size(), image.channelNames().size());
  EXPECT_EQ(readImage(dir_ / "view.png").width(), 7);
  // Nothing but the three files and the eight links: no temporary left.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_),
                          std::filesystem::directory_iterator()),
            11);
}

TEST_F(LayeredImageTest, AFailedWriteLeavesTheEarlierFileIntact) {
  const auto file = dir_ / "views.exr";
  writeExr(file, sampleImage());
  const auto size = std::filesystem::file_size(file);
  EXPECT_THROW(writeExr(file, LayeredImage(3, 3)), ImageIoError);  // no channel
  std::filesystem::create_directory(dir_ / "taken.png");
  LayeredImage image(2, 1);
  image.addLayer("color", {"R", "G", "B"});
  EXPECT_THROW(writePngPreview(dir_ / "taken.png", image, "color"), ImageIoError);
  EXPECT_EQ(std::filesystem::file_size(file), size);
  EXPECT_EQ(readImage(file).channelNames().size(), sampleImage().channelNames().size());
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_),
                          std::filesystem::directory_iterator()),
            2);
}

TEST_F(LayeredImageTest, RefusesDuplicateChannelsAndUnknownNames) {
  LayeredImage image(2, 2);
  image.addLayer("diff", {"R"});
  EXPECT_THROW(image.addLayer("diff", {"R"}), std::invalid_argument);
  EXPECT_THROW(image.channel("diff.G"), std::out_of_range);
  EXPECT_THROW(LayeredImage(0, 4), std::invalid_argument);
  EXPECT_THROW(readImage(dir_ / "nope.exr"), ImageIoError);
}

TEST_F(LayeredImageTest, PngPreviewClampsTheColourLayer) {
  LayeredImage image(2, 1);
  image.addLayer("color", {"R", "G", "B"});
  image.channel("color.R") = {-1.0f, 0.5f};
  image.channel("color.G") = {2.0f, 0.25f};
  image.channel("color.B") = {std::nanf(""), 1.0f};
  const auto file = dir_ / "preview.png";
  writePngPreview(file, image, "color");
  const LayeredImage back = readImage(file);
  EXPECT_EQ(back.channel("image.R"), (Plane{0.0f, 128.0f / 255.0f}));
  EXPECT_EQ(back.channel("image.G"), (Plane{1.0f, 64.0f / 255.0f}));
  EXPECT_EQ(back.channel("image.B"), (Plane{0.0f, 1.0f}));
  EXPECT_THROW(writePngPreview(dir_ / "x.png", image, "normal"), ImageIoError);
}

// The lines of /proc/self/smaps that describe the mapping holding `address` (empty if none).
std::vector<std::string> smapsOf(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::vector<std::string> lines;
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      if (inside) break;
      inside = begin <= a && a < end;
    }
    if (inside) lines.push_back(line);
  }
  return lines;
}

std::string smapsField(const std::vector<std::string>& lines, const std::string& field) {
  for (const std::string& line : lines) {
    if (line.rfind(field + ":", 0) == 0) return line.substr(field.size() + 1);
  }
  return "";
}

TEST(PlaneAllocator, MapsLargePlanesAlignedZeroedAndMarkedForHugePages) {
  if (!detail::kMapsLargeBlocks) GTEST_SKIP() << "AddressSanitizer: planes from operator new";
  LayeredImage image(1280, 720);
  image.addLayer("color", {"R", "G"});
  image.addLayer("tiny", {"Y"});
  Plane& red = image.channel("color.R");
  for (const Plane* plane : {&red, &image.channel("color.G")}) {
    ASSERT_EQ(plane->size(), 1280u * 720u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(plane->data()) % detail::kLargeBlockBytes, 0u);
    for (float v : *plane) ASSERT_EQ(v, 0.0f);
  }
  for (std::size_t i = 0; i < red.size(); ++i) red[i] = static_cast<float>(i);
  EXPECT_EQ(red.back(), static_cast<float>(red.size() - 1));
  // A small image's planes (under 2 MiB: operator new's) are zeroed as well.
  LayeredImage small(7, 3);
  small.addLayer("mask", {"Y"});
  EXPECT_EQ(small.channel("mask.Y"), Plane(21, 0.0f));
  // madvise(MADV_HUGEPAGE) marks the mapping "hg" whatever THP's mode; whether the kernel then
  // had free huge pages (AnonHugePages) depends on the machine, so it is only reported.
  if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage")) {
    GTEST_SKIP() << "this kernel has no transparent huge pages";
  }
  const std::vector<std::string> mapping = smapsOf(red.data());
  ASSERT_FALSE(mapping.empty()) << "no mapping in /proc/self/smaps holds the plane";
  std::istringstream flags(smapsField(mapping, "VmFlags"));
  const std::vector<std::string> words{std::istream_iterator<std::string>(flags),
                                       std::istream_iterator<std::string>()};
  EXPECT_NE(std::find(words.begin(), words.end(), "hg"), words.end())
      << "VmFlags:" << smapsField(mapping, "VmFlags");
  std::cout << "huge pages in the plane's mapping:" << smapsField(mapping, "AnonHugePages") << "\n";
}

TEST(PlaneAllocator, KeepsAFreedLargeBlockForTheNextOfItsSize) {
  if (!detail::kMapsLargeBlocks) GTEST_SKIP() << "AddressSanitizer: planes from operator new";
  PlaneAllocator<float> allocator;
  const std::size_t n = 1280 * 720;
  float* first = allocator.allocate(n);
  std::fill(first, first + n, 7.0f);
  allocator.deallocate(first, n);
  // The kept block comes back as it was left (a new mapping would be zero pages).
  float* again = allocator.allocate(n);
  EXPECT_EQ(again, first);
  EXPECT_EQ(again[0], 7.0f);
  EXPECT_EQ(again[n - 1], 7.0f);
  allocator.deallocate(again, n);
  // A plane of that size built on it is zeroed all the same.
  LayeredImage image(1280, 720);
  image.addLayer("color", {"R"});
  for (float v : image.channel("color.R")) ASSERT_EQ(v, 0.0f);
}

TEST(PlaneAllocator, GivesBackTheOldestKeptBlocksBeyond512MiB) {
  if (!detail::kMapsLargeBlocks) GTEST_SKIP() << "AddressSanitizer: planes from operator new";
  // 130 blocks of 4 MiB freed (520 MiB): the first freed is no longer kept, the last is.
  PlaneAllocator<float> allocator;
  const std::size_t n = std::size_t{1} << 20;  // 4 MiB of floats
  std::vector<float*> blocks;
  for (int i = 0; i < 130; ++i) {
    blocks.push_back(allocator.allocate(n));
    blocks.back()[0] = static_cast<float>(i + 1);
  }
  for (float* block : blocks) allocator.deallocate(block, n);
  // A kept block comes back with its mark, newest first; the oldest were unmapped (the kernel
  // may map the same address again, but as zero pages).
  float* last = allocator.allocate(n);
  EXPECT_EQ(last, blocks.back());
  EXPECT_EQ(last[0], 130.0f);
  std::vector<float*> again{last};
  for (int i = 1; i < 128; ++i) again.push_back(allocator.allocate(n));
  EXPECT_EQ(again.back()[0], 3.0f);  // 128 blocks (512 MiB) kept: the 3rd to the 130th
  float* fresh = allocator.allocate(n);
  EXPECT_EQ(fresh[0], 0.0f);
  again.push_back(fresh);
  for (float* block : again) allocator.deallocate(block, n);
}

TEST(RenderLayers, HoldTheLayersBothRenderersWrite) {
  const LayeredImage image = layers::makeRenderImage(3, 2);
  for (const char* name :
       {"color.A", "position.Z", "normal.X", "uv.V", "object.id", "lighting.B"}) {
    EXPECT_TRUE(image.hasChannel(name)) << name;
  }
  EXPECT_EQ(image.channel("object.id"), (Plane(6, -1.0f)));
}

}  // namespace
}  // namespace truelight::images
