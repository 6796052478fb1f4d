#include "memory_budget.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "render_request.hpp"
#include "truelight/files/bounded_read.hpp"

namespace truelight::apps {

namespace {

// Measured peak resident memory of the street (release build, llvmpipe), per pixel between
// 1024x1024 and 2048x2048, and the fixed part at 1024x1024 (docs/SECURITY.md): render gl 196
// bytes a pixel (+400 with --msaa), rt 164 (+19 with --spp 4), check 340 when the view passes
// and 621 when it fails and is diagnosed; about 230 MB besides. Each is taken with a margin.
constexpr std::uint64_t kFixedBytes = std::uint64_t{320} << 20;
constexpr std::uint64_t kGlBytesPerPixel = 230;
constexpr std::uint64_t kMsaaBytesPerPixel = 460;
constexpr std::uint64_t kRtBytesPerPixel = 190;
constexpr std::uint64_t kSupersampledBytesPerPixel = 24;
constexpr std::uint64_t kCheckBytesPerPixel = 720;  // a failed view's diagnosis included

std::string gigabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", static_cast<double>(bytes) / 1e9);
  return text;
}

std::uint64_t machineMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit) {
    if (key == "MemTotal:") return kilobytes * 1024;
  }
  return std::uint64_t{8} << 30;  // no /proc/meminfo: a modest machine
}

}  // namespace

std::uint64_t estimateMemoryBytes(MemoryWork work, int width, int height,
                                  const MemoryOptions& options) {
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  std::uint64_t perPixel = 0;
  switch (work) {
    case MemoryWork::kRenderGl:
      perPixel = kGlBytesPerPixel;
      break;
    case MemoryWork::kRenderRt:
      perPixel = kRtBytesPerPixel + (options.supersampled ? kSupersampledBytesPerPixel : 0);
      break;
    case MemoryWork::kCheck:
      perPixel = kCheckBytesPerPixel;
      break;
  }
  if (options.msaa && work != MemoryWork::kRenderRt) perPixel += kMsaaBytesPerPixel;
  return kFixedBytes + perPixel * pixels;
}

std::uint64_t memoryLimitBytes() {
  const char* value = std::getenv("TRUELIGHT_MEMORY_LIMIT");
  if (value == nullptr || *value == '\0') return machineMemoryBytes() / 2;
  try {
    return files::parseByteCount(value);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("TRUELIGHT_MEMORY_LIMIT ") + e.what());
  }
}

void checkMemoryBudget(const std::string& what, MemoryWork work, int width, int height,
                       const MemoryOptions& options) {
  const std::uint64_t estimate = estimateMemoryBytes(work, width, height, options);
  const std::uint64_t limit = memoryLimitBytes();
  if (estimate <= limit) return;
  std::ostringstream message;
  message << what << ": needs about " << gigabytes(estimate) << " (" << estimate
          << " bytes), over the memory limit of " << gigabytes(limit) << " (" << limit
          << " bytes; TRUELIGHT_MEMORY_LIMIT sets it, docs/SECURITY.md): choose a smaller --size";
  throw BadInput(message.str());
}

}  // namespace truelight::apps
