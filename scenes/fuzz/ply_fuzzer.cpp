// libFuzzer target for the PLY reader (ASCII and binary): any input may be refused with an
// AssetError; any other exception, a crash, a hang, a leak or a sanitizer report is a bug. The
// budget is small so that no input spends its time building a large mesh.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "truelight/scenes/meshes.hpp"
#include "truelight/scenes/scene_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  truelight::scenes::MeshBudget budget(1u << 16, 1u << 16);
  try {
    truelight::scenes::readPlyMesh(std::string_view(reinterpret_cast<const char*>(data), size),
                                   budget);
  } catch (const truelight::scenes::AssetError&) {
  }
  return 0;
}
