// EXR through OpenEXR, after the project's own walk of the header (exr_header.hpp), which checks
// the image's size against the budget before OpenEXR allocates anything; OpenEXR's header limits
// are set to the largest texture too.
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>

#include <OpenEXR/Iex.h>

#include <algorithm>
#include <cstring>
#include <mutex>
#include <optional>
#include <string_view>

#include "exr_header.hpp"
#include "image_decoders.hpp"
#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes::detail {
namespace {

class MemoryStream final : public Imf::IStream {
 public:
  explicit MemoryStream(std::string_view bytes) : Imf::IStream("texture"), bytes_(bytes) {}

  bool read(char c[], int n) override {
    if (n < 0 || static_cast<std::uint64_t>(n) > bytes_.size() - position_) {
      throw Iex::InputExc("the file ends early (truncated?)");
    }
    std::memcpy(c, bytes_.data() + position_, static_cast<std::size_t>(n));
    position_ += static_cast<std::size_t>(n);
    return position_ < bytes_.size();
  }
  std::uint64_t tellg() override { return position_; }
  void seekg(std::uint64_t position) override {
    position_ = static_cast<std::size_t>(std::min<std::uint64_t>(position, bytes_.size()));
  }

 private:
  std::string_view bytes_;
  std::size_t position_ = 0;
};

void limitHeaders() {
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kMaxImageSize, kMaxImageSize);
    Imf::Header::setMaxTileSize(kMaxImageSize, kMaxImageSize);
  });
}

std::string channelList(const Imf::ChannelList& channels) {
  std::string names;
  int count = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it, ++count) {
    if (count == 8) return names + ", ...";
    names += (names.empty() ? "" : ", ") + std::string(it.name());
  }
  return names.empty() ? "none" : names;
}

// The name of the file's one channel besides A, if it has just one.
std::optional<std::string> soleChannel(const Imf::ChannelList& channels) {
  std::optional<std::string> sole;
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    if (std::string_view(it.name()) == "A") continue;
    if (sole) return std::nullopt;
    sole = it.name();
  }
  return sole;
}

// The file channel read into each of R, G, B, A ("" where there is none).
std::array<std::string, 4> chooseChannels(const Imf::ChannelList& channels) {
  const auto has = [&](const char* name) { return channels.findChannel(name) != nullptr; };
  std::array<std::string, 4> chosen;
  if (has("R") && has("G") && has("B")) {
    chosen = {"R", "G", "B", ""};
  } else if (has("Y") && !has("RY") && !has("BY")) {
    chosen = {"Y", "Y", "Y", ""};
  } else if (const auto only = soleChannel(channels)) {
    chosen = {*only, *only, *only, ""};  // one channel, whatever its name, is grey
  } else {
    throw AssetError(
        "an EXR texture needs channels R, G, B (and A), or one channel (and A); "
        "this one has " +
        channelList(channels));
  }
  if (has("A")) chosen[3] = "A";
  for (const std::string& name : chosen) {
    if (name.empty()) continue;
    const Imf::Channel& channel = *channels.findChannel(name);
    if (channel.xSampling != 1 || channel.ySampling != 1) {
      throw AssetError("EXR channel " + name + " is subsampled; textures need full resolution");
    }
  }
  return chosen;
}

// The size was checked (checkExrHeader, rules.checkSize) before this opens the file; OpenEXR
// must see the same one.
DecodedImage readPixels(std::string_view bytes, const ExrLayout& checked) {
  MemoryStream stream(bytes);
  Imf::InputFile file(stream);
  const Imath::Box2i window = file.header().dataWindow();
  const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
  const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
  if (width != checked.width || height != checked.height) {
    throw AssetError("not a valid EXR: OpenEXR reads another data window than its header holds");
  }
  DecodedImage decoded;
  decoded.channels = chooseChannels(file.header().channels());
  allocateImage(decoded.image, static_cast<int>(width), static_cast<int>(height));
  Imf::FrameBuffer frame;
  const std::size_t texel = 4 * sizeof(float);
  float* texels = decoded.image.texels.data();
  const int copies = decoded.channels[0] == decoded.channels[1] ? 1 : 3;
  for (int c = 0; c < copies; ++c) {
    frame.insert(decoded.channels[c], Imf::Slice::Make(Imf::FLOAT, texels + c, window, texel,
                                                       texel * static_cast<std::size_t>(width)));
  }
  // A missing alpha is filled in as 1 by OpenEXR itself.
  frame.insert("A", Imf::Slice::Make(Imf::FLOAT, texels + 3, window, texel,
                                     texel * static_cast<std::size_t>(width), 1, 1, 1.0));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  if (copies == 1) {
    for (std::size_t i = 0; i < decoded.image.texels.size(); i += 4) {
      texels[i + 1] = texels[i + 2] = texels[i];
    }
  }
  return decoded;
}

}  // namespace

DecodedImage decodeExr(std::string_view bytes, const DecodeRules& rules) {
  limitHeaders();
  const ExrLayout layout = checkExrHeader(bytes);
  rules.checkSize(layout.width, layout.height);
  try {
    return readPixels(bytes, layout);
  } catch (const AssetError&) {
    throw;
  } catch (const std::exception& error) {
    throw AssetError(std::string("not a valid EXR: ") + error.what());
  }
}

}  // namespace truelight::scenes::detail
