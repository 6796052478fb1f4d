#include "truelight/scenes/limits.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string_view>

#include "truelight/scenes/scene_error.hpp"

namespace truelight::scenes {
namespace {

// A positive count with an optional binary multiple (K, M, G), as documented in limits.hpp.
std::uint64_t parseCount(const char* variable, std::string_view text) {
  const auto fail = [&]() -> std::uint64_t {
    throw SceneError("environment variable " + std::string(variable), "",
                     "expected a positive integer, optionally followed by K, M or G (got \"" +
                         std::string(text) + "\")");
  };
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end == text.data() || value == 0) return fail();
  std::string_view suffix(end, static_cast<std::size_t>(text.data() + text.size() - end));
  int shift = 0;
  if (!suffix.empty()) {
    const char unit = static_cast<char>(std::toupper(static_cast<unsigned char>(suffix[0])));
    shift = unit == 'K' ? 10 : unit == 'M' ? 20 : unit == 'G' ? 30 : -1;
    if (shift < 0 || suffix.size() != 1) return fail();
  }
  if (value > (std::numeric_limits<std::uint64_t>::max() >> shift)) return fail();
  return value << shift;
}

void override(std::uint64_t& limit, const char* variable) {
  const char* text = std::getenv(variable);
  if (text != nullptr) limit = parseCount(variable, text);
}

}  // namespace

Limits limitsFromEnvironment() {
  Limits limits;
  override(limits.sceneFileBytes, "TRUELIGHT_MAX_SCENE_BYTES");
  override(limits.assetFileBytes, "TRUELIGHT_MAX_FILE_BYTES");
  override(limits.textureBytes, "TRUELIGHT_MAX_TEXTURE_BYTES");
  override(limits.vertices, "TRUELIGHT_MAX_VERTICES");
  override(limits.triangles, "TRUELIGHT_MAX_TRIANGLES");
  return limits;
}

std::string byteCountText(std::uint64_t bytes) {
  static constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  double value = static_cast<double>(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 5) {
    value /= 1024.0;
    ++unit;
  }
  std::ostringstream out;
  out << std::setprecision(value < 10.0    ? 2
                           : value < 100.0 ? 3
                                           : 4)
      << value << " " << kUnits[unit];
  return out.str();
}

}  // namespace truelight::scenes
