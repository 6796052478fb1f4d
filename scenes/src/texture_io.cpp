#include "truelight/scenes/texture_io.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>
#include <string>

#include "image_decoders.hpp"
#include "message_text.hpp"
#include "truelight/scenes/input_file.hpp"
#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
  throw AssetError(file.string() + ": " + problem);
}

std::string sizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

std::string sizeText(const Image& image) {
  return sizeText(image.width, image.height);
}

enum class Format { Png, Jpeg, Bmp, Exr };

// The format by the file's first bytes; the extension plays no part.
Format formatOf(std::string_view bytes) {
  if (bytes.starts_with("\x89PNG\r\n\x1a\n")) return Format::Png;
  if (bytes.starts_with("\xff\xd8\xff")) return Format::Jpeg;
  if (bytes.starts_with("BM")) return Format::Bmp;
  if (bytes.starts_with("\x76\x2f\x31\x01")) return Format::Exr;
  std::string what;
  if (bytes.empty()) {
    throw AssetError("the image file is empty");
  } else if (bytes.starts_with("GIF8")) {
    what = "a GIF image";
  } else if (bytes.starts_with("II*") || bytes.starts_with("MM\0*")) {
    what = "a TIFF image";
  } else if (bytes.starts_with("RIFF") && bytes.size() >= 12 && bytes.substr(8, 4) == "WEBP") {
    what = "a WebP image";
  } else if (bytes.starts_with("#?RADIANCE") || bytes.starts_with("#?RGBE")) {
    what = "a Radiance HDR image";
  } else if (bytes.starts_with("8BPS")) {
    what = "a Photoshop image";
  } else if (bytes.starts_with("DDS ") || bytes.starts_with("\xabKTX")) {
    what = "a compressed GPU texture";
  } else {
    what = "no image format truelight knows: it starts with " +
           detail::quotedText(bytes.substr(0, 16));
  }
  throw AssetError("not a PNG, JPEG, BMP or EXR image (" + what + "); convert it to PNG");
}

std::string valueText(float value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

void refuseBadTexels(const detail::DecodedImage& decoded) {
  const Image& image = decoded.image;
  for (std::size_t i = 0; i < image.texels.size(); ++i) {
    const float value = image.texels[i];
    if (std::isfinite(value) && std::abs(value) <= kLargestTexel) continue;
    const std::size_t texel = i / 4;
    const auto x = static_cast<int>(texel % static_cast<std::size_t>(image.width));
    const auto y = static_cast<int>(texel / static_cast<std::size_t>(image.width));
    throw AssetError("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") channel " +
                     decoded.channels[i % 4] + " is " + valueText(value) +
                     "; texel values must be finite and within +-1e6 (their products in the "
                     "lighting would overflow float)");
  }
}

}  // namespace

namespace detail {

void allocateImage(Image& image, int width, int height) {
  image.width = width;
  image.height = height;
  image.texels.assign(
      std::size_t{4} * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0.0f);
}

std::array<std::string, 4> channelNames(int channels) {
  switch (channels) {
    case 1:
      return {"Y", "Y", "Y", ""};
    case 2:
      return {"Y", "Y", "Y", "A"};
    case 3:
      return {"R", "G", "B", ""};
    default:
      return {"R", "G", "B", "A"};
  }
}

}  // namespace detail

std::uint64_t heldBytes(int width, int height, bool mipmaps) {
  std::uint64_t texels = std::uint64_t(width) * std::uint64_t(height);
  if (mipmaps) {
    for (int w = width, h = height; w > 1 || h > 1;) {
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
      texels += std::uint64_t(w) * std::uint64_t(h);
    }
  }
  return texels * 4 * sizeof(float);
}

void TextureBudget::take(int width, int height, bool mipmaps) {
  const std::uint64_t bytes = heldBytes(width, height, mipmaps);
  if (bytes > left_) {
    throw AssetError("the image is " + sizeText(width, height) + ", which takes " +
                     byteCountText(bytes) + " as RGBA float" +
                     (mipmaps ? " with its mip chain" : "") + "; the scene's images may take " +
                     byteCountText(left_) + " more (the limit for all of them is " +
                     byteCountText(limit_) + "; TRUELIGHT_MAX_TEXTURE_BYTES raises it)");
  }
  left_ -= bytes;
}

Image decodeImage(std::string_view bytes, TextureBudget& budget, bool mipmaps,
                  bool verifyChecksums) {
  detail::DecodeRules rules;
  rules.checkSize = [&](int width, int height) {
    if (width <= 0 || height <= 0)
      throw AssetError("the image is empty (" + sizeText(width, height) + ")");
    if (width > kMaxImageSize || height > kMaxImageSize) {
      throw AssetError("the image is " + sizeText(width, height) + "; at most " +
                       std::to_string(kMaxImageSize) + " texels a side are allowed");
    }
    budget.take(width, height, mipmaps);
  };
  // libjpeg's buffers for a progressive image take less than the image itself as RGBA float.
  rules.maxDecoderBytes = std::max<std::uint64_t>(budget.limit(), 64 * kMiB);
  rules.verifyChecksums = verifyChecksums;
  detail::DecodedImage decoded;
  switch (formatOf(bytes)) {
    case Format::Png:
      decoded = detail::decodePng(bytes, rules);
      break;
    case Format::Jpeg:
      decoded = detail::decodeJpeg(bytes, rules);
      break;
    case Format::Bmp:
      decoded = detail::decodeBmp(bytes, rules);
      break;
    case Format::Exr:
      decoded = detail::decodeExr(bytes, rules);
      break;
  }
  refuseBadTexels(decoded);
  return std::move(decoded.image);
}

Image loadImage(const std::filesystem::path& file, TextureBudget& budget, bool mipmaps,
                std::uint64_t maxFileBytes) {
  const std::string bytes =
      readInputFile(file, {"image", maxFileBytes, "TRUELIGHT_MAX_FILE_BYTES"});
  try {
    return decodeImage(bytes, budget, mipmaps);
  } catch (const AssetError& error) {
    fail(file, error.what());
  }
}

Image loadImage(const std::filesystem::path& file) {
  const Limits limits;
  TextureBudget budget(limits.textureBytes);
  return loadImage(file, budget, false, limits.assetFileBytes);
}

std::vector<Image> buildMipChain(const Image& level0) {
  return buildMipChain(Image(level0));
}

std::vector<Image> buildMipChain(Image&& level0) {
  std::vector<Image> chain;
  chain.reserve(static_cast<std::size_t>(
      std::bit_width(static_cast<unsigned>(std::max({level0.width, level0.height, 1})))));
  chain.push_back(std::move(level0));
  while (chain.back().width > 1 || chain.back().height > 1) {
    const Image& above = chain.back();
    Image level;
    level.width = std::max(1, above.width / 2);
    level.height = std::max(1, above.height / 2);
    level.texels.resize(static_cast<std::size_t>(level.width) * level.height * 4);
    const int spanX = above.width >= 2 ? 2 : 1;
    const int spanY = above.height >= 2 ? 2 : 1;
    const float weight = 1.0f / static_cast<float>(spanX * spanY);
    for (int y = 0; y < level.height; ++y) {
      for (int x = 0; x < level.width; ++x) {
        glm::vec4 sum(0.0f);
        for (int j = 0; j < spanY; ++j) {
          for (int i = 0; i < spanX; ++i) sum += above.texel(2 * x + i, 2 * y + j);
        }
        const glm::vec4 mean = sum * weight;
        float* out = &level.texels[4 * (static_cast<std::size_t>(y) * level.width + x)];
        out[0] = mean.r;
        out[1] = mean.g;
        out[2] = mean.b;
        out[3] = mean.a;
      }
    }
    chain.push_back(std::move(level));
  }
  return chain;
}

std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files,
                                      TextureBudget& budget, std::uint64_t maxFileBytes) {
  static constexpr std::array<const char*, 6> kFaceNames = {"+x", "-x", "+y", "-y", "+z", "-z"};
  std::array<Image, 6> faces;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    faces[i] = loadImage(files[i], budget, false, maxFileBytes);
    const std::string face = std::string("cubemap face ") + kFaceNames[i] + " ";
    if (faces[i].width != faces[i].height) {
      fail(files[i], face + "is " + sizeText(faces[i]) + "; cubemap faces must be square");
    }
    if (faces[i].width != faces[0].width) {
      fail(files[i], face + "is " + sizeText(faces[i]) + " but face +x (" + files[0].string() +
                         ") is " + sizeText(faces[0]) + "; all six faces must be one size");
    }
  }
  return faces;
}

std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files) {
  const Limits limits;
  TextureBudget budget(limits.textureBytes);
  return loadCubemapFaces(files, budget, limits.assetFileBytes);
}

}  // namespace truelight::scenes
