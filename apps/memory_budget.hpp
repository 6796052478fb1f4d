// The memory a command will need, estimated from the image size and the options before anything
// is allocated, and checked against a limit (docs/SECURITY.md, "Memory"): over it, the command
// stops with exit 2, the estimate and the limit, instead of exhausting the machine.
//
// The estimate is a fixed part (the process, the scene, the GL driver) and a cost per pixel for
// everything the command holds at once: the render layers of the rasterizer (llvmpipe's
// framebuffer and the read-back) and of the reference (every layer, the supersampled colour), the
// comparison's error layers, the extra references of the diagnosis. Both were measured (peak
// resident memory at 1024x1024 and 2048x2048 of the street, docs/SECURITY.md) and are rounded up.
// The scene's textures have their own limits (docs/SCENE_FORMAT.md, "Limits").
#pragma once

#include <cstdint>
#include <string>

namespace truelight::apps {

enum class MemoryWork {
  kRenderGl,  // truelight render --renderer gl
  kRenderRt,  // truelight render --renderer rt
  kCheck,     // check, gate, a sweep's point: both renderers, the comparison, the diagnosis
};

struct MemoryOptions {
  bool msaa = false;          // gl: 4x multisampled attachments
  bool supersampled = false;  // rt: --spp N > 1 (the colorSupersampled layer)
};

std::uint64_t estimateMemoryBytes(MemoryWork work, int width, int height,
                                  const MemoryOptions& options = {});

// TRUELIGHT_MEMORY_LIMIT (a byte count: 12G, 800M...) where set, else half of the machine's
// memory (MemTotal in /proc/meminfo). Throws BadInput for a malformed value.
std::uint64_t memoryLimitBytes();

// Throws BadInput "WHAT needs about X GB (N bytes), over the memory limit of Y GB (...)" when
// the estimate is over the limit. `what` names the command and the size ("render --renderer gl
// --size 8192x8192").
void checkMemoryBudget(const std::string& what, MemoryWork work, int width, int height,
                       const MemoryOptions& options = {});

}  // namespace truelight::apps
