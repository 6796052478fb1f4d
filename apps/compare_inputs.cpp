#include "compare_inputs.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <vector>

#include "render_request.hpp"
#include "truelight/files/safe_text.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::apps {

namespace fs = std::filesystem;

namespace {

constexpr const char* kColor = "color";

// The file's first bytes, for what it is (its content, not its name); zeros for anything but a
// regular file (opening a FIFO would wait for a writer), which the decoders then refuse by what
// it is.
std::array<unsigned char, 32> headOf(const fs::path& file) {
  std::array<unsigned char, 32> head{};
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return head;
  std::ifstream in(file, std::ios::binary);
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  return head;
}

bool isExr(const std::array<unsigned char, 32>& h) {
  return h[0] == 0x76 && h[1] == 0x2f && h[2] == 0x31 && h[3] == 0x01;
}

// Bits per channel: a PNG's from its IHDR (byte 24), 8 for JPEG and BMP (what their decoders
// here read).
int integerBits(const std::array<unsigned char, 32>& h) {
  const bool png = h[0] == 0x89 && h[1] == 'P' && h[2] == 'N' && h[3] == 'G';
  return png ? (h[24] == 16 ? 16 : 8) : 8;
}

// IEC 61966-2-1's decoding.
float fromSrgb(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::string layersOf(const images::LayeredImage& image) {
  std::set<std::string> layers;
  for (const std::string& name : image.channelNames()) {
    const std::size_t dot = name.rfind('.');
    layers.insert(dot == std::string::npos ? name : name.substr(0, dot));
  }
  std::string out;
  for (const std::string& l : layers) out += (out.empty() ? "" : ", ") + files::forTerminal(l);
  return out;
}

// The layer's colour as color.RGBA: R, G, B (A where it has one, else 1), or Y as grey.
images::LayeredImage colorOf(const images::LayeredImage& in, const std::string& layer,
                             const fs::path& file) {
  const auto has = [&](const char* c) { return in.hasChannel(layer + "." + c); };
  const bool rgb = has("R") && has("G") && has("B"), grey = has("Y");
  if (!rgb && !grey) {
    throw BadInput(file.string() + ": no layer '" + files::forTerminal(layer) +
                   "' with R, G, B or Y channels (its layers: " + layersOf(in) + ")");
  }
  images::LayeredImage out(in.width(), in.height());
  out.addLayer(kColor, {"R", "G", "B", "A"});
  for (const char* c : {"R", "G", "B"}) {
    out.channel(std::string(kColor) + "." + c) = in.channel(layer + "." + (rgb ? c : "Y"));
  }
  auto& alpha = out.channel(std::string(kColor) + ".A");
  if (has("A")) {
    alpha = in.channel(layer + ".A");
  } else {
    std::fill(alpha.begin(), alpha.end(), 1.0f);
  }
  return out;
}

}  // namespace

CompareInput readCompareInput(const fs::path& file, const std::string& layer,
                              InputEncoding encoding) {
  CompareInput in;
  const auto head = headOf(file);
  if (isExr(head)) {
    images::LayeredImage exr = images::readImage(file);
    std::string chosen = layer;
    if (chosen.empty()) {
      chosen = exr.hasChannel(std::string(kColor) + ".R") ? kColor : images::kDefaultLayer;
    }
    in.image = chosen == kColor && layer.empty() ? std::move(exr) : colorOf(exr, chosen, file);
    in.description = "EXR, layer " + chosen;
    return in;
  }
  if (!layer.empty()) {
    throw BadInput(file.string() + ": --layer names an EXR layer; this file is not an EXR");
  }
  const scenes::Image decoded = scenes::loadImage(file);
  in.image = images::LayeredImage(decoded.width, decoded.height);
  in.image.addLayer(kColor, {"R", "G", "B", "A"});
  float* c[4];
  const char* names[4] = {"R", "G", "B", "A"};
  for (int k = 0; k < 4; ++k) c[k] = in.image.channel(std::string(kColor) + "." + names[k]).data();
  const std::size_t n = static_cast<std::size_t>(decoded.width) * decoded.height;
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      const float v = decoded.texels[4 * i + k];
      c[k][i] = encoding == InputEncoding::kSrgb && k < 3 ? fromSrgb(v) : v;
    }
  }
  const int bits = integerBits(head);
  const double step = 1.0 / (std::exp2(bits) - 1.0);
  // sRGB's decoding is steepest at 1: 2.4 / 1.055 there.
  in.quantization = 0.5 * step * (encoding == InputEncoding::kSrgb ? 2.4 / 1.055 : 1.0);
  in.description = std::to_string(bits) + " bits a channel, " +
                   (encoding == InputEncoding::kSrgb ? "decoded from sRGB" : "taken as stored");
  return in;
}

}  // namespace truelight::apps
