// libFuzzer target for the texture reader (PNG, JPEG, BMP, EXR by content, as loadImage reads
// them): decode with the header checked against a budget, refuse bad texels, build the mip chain.
// Any input may be refused with an AssetError; anything else is a bug, inside the image libraries
// included (a crash there is prevented by checking before calling, or by refusing the format).
// PNG checksums are not verified here so that mutated headers reach the decoder; the budget
// (4 MiB, a 512 x 512 texture with its mip chain) keeps every input fast.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/texture_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace truelight::scenes;
  TextureBudget budget(std::uint64_t{4} << 20);
  try {
    const Image image = decodeImage(std::string_view(reinterpret_cast<const char*>(data), size),
                                    budget, true, false);
    buildMipChain(image);
  } catch (const AssetError&) {
  }
  return 0;
}
