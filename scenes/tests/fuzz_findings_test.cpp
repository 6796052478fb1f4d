// Every input a fuzzer found (scenes/fuzz/findings/, named TARGET-WHAT.EXT) goes through its
// target's code again, as the fuzzer ran it, and must be refused with the message of the check
// that now catches it (README.md there lists them).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"
#include "truelight/scenes/texture_io.hpp"

namespace truelight::scenes {
namespace {

const std::filesystem::path kFindings =
    std::filesystem::path(TRUELIGHT_SOURCE_DIR) / "scenes/fuzz/findings";

// What each finding's message must say.
const std::map<std::string, std::string> kExpected = {
    {"texture-libpng-huge-text-chunk.png", "chunk \"tEXt\" at byte 54 declares 1263818781 bytes"},
    {"texture-truelight-short-riff.webp",
     "not a PNG, JPEG, BMP or EXR image (no image format truelight knows: it starts with "
     "\"RIFFv\\x22\")"},
    {"texture-openexr-attribute-size-mismatch.exr",
     "attribute \"lineOrderdisplnWoiydaw\" (\"box2i\"): declares 144 bytes; its type has 16"},
    {"texture-openexr-huge-string-attribute.exr",
     "attribute \"Exif:ImageHistory\" at byte 8 declares 1296131870 bytes"},
};

std::string refusal(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string name = file.filename().string();
  try {
    if (name.starts_with("texture-")) {
      TextureBudget budget(std::uint64_t{4} << 20);  // as texture_fuzzer.cpp
      buildMipChain(decodeImage(bytes, budget, true, false));
    } else if (name.starts_with("ply-")) {
      MeshBudget budget(1u << 16, 1u << 16);  // as ply_fuzzer.cpp
      readPlyMesh(bytes, budget);
    } else {
      ADD_FAILURE() << name << ": no target named";
    }
  } catch (const AssetError& error) {
    return error.what();
  }
  return "";
}

TEST(FuzzFindings, AreRefusedByTheirCheck) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kFindings)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md") continue;
    SCOPED_TRACE(name);
    ++count;
    const auto expected = kExpected.find(name);
    ASSERT_NE(expected, kExpected.end()) << "add the finding's expected message";
    const std::string message = refusal(entry.path());
    EXPECT_NE(message.find(expected->second), std::string::npos) << message;
  }
  EXPECT_EQ(count, static_cast<int>(kExpected.size()));
}

}  // namespace
}  // namespace truelight::scenes
