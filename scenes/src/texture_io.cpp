#include "truelight/scenes/texture_io.hpp"

#include <string>
#include <system_error>

#include <OpenImageIO/imageio.h>

#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem) {
  throw AssetError(file.string() + ": " + problem);
}

std::string sizeText(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

}  // namespace

Image loadImage(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) fail(file, "no such image file");
  // Texel values as stored: OpenImageIO would otherwise multiply colour by alpha on reading
  // PNG (it holds images with associated alpha).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(file.string(), &config);
  if (!input) fail(file, "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    fail(file, "the image is empty (" + std::to_string(spec.width) + "x" +
                   std::to_string(spec.height) + ", " + std::to_string(spec.nchannels) +
                   " channels)");
  }
  if (spec.width > kMaxImageSize || spec.height > kMaxImageSize) {
    fail(file, "the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                   "; at most " + std::to_string(kMaxImageSize) + " texels a side are allowed");
  }
  if (spec.depth > 1 || spec.deep) fail(file, "volume and deep images are not textures");
  const int channels = spec.nchannels;
  const auto texelCount = static_cast<std::size_t>(spec.width) * spec.height;
  std::vector<float> stored(texelCount * channels);
  if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, stored.data())) {
    fail(file, "cannot read the image: " + input->geterror());
  }
  Image image;
  image.width = spec.width;
  image.height = spec.height;
  image.texels.resize(texelCount * 4);
  for (std::size_t i = 0; i < texelCount; ++i) {
    const float* in = &stored[i * channels];
    float* out = &image.texels[i * 4];
    if (channels <= 2) {
      out[0] = out[1] = out[2] = in[0];
      out[3] = channels == 2 ? in[1] : 1.0f;
    } else {
      out[0] = in[0];
      out[1] = in[1];
      out[2] = in[2];
      out[3] = channels >= 4 ? in[3] : 1.0f;
    }
  }
  return image;
}

std::vector<Image> buildMipChain(const Image& level0) {
  std::vector<Image> chain{level0};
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

std::array<Image, 6> loadCubemapFaces(const std::array<std::filesystem::path, 6>& files) {
  static constexpr std::array<const char*, 6> kFaceNames = {"+x", "-x", "+y", "-y", "+z", "-z"};
  std::array<Image, 6> faces;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    faces[i] = loadImage(files[i]);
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

}  // namespace truelight::scenes
