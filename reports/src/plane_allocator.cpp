#include "truelight/reports/plane_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <iterator>
#include <mutex>
#include <utility>
#include <vector>

namespace truelight::reports::detail {

namespace {

std::size_t roundUp(std::size_t bytes) {
  return (bytes + kLargeBlockBytes - 1) & ~(kLargeBlockBytes - 1);
}

// Freed blocks kept for the next allocation of the same (rounded) size, up to kKeptBytes in all,
// as glibc keeps freed heap memory: a process that renders or compares frame after frame reuses
// its pages instead of faulting them in (and having the kernel zero them) again.
constexpr std::size_t kKeptBytes = std::size_t{512} << 20;

struct KeptBlocks {
  std::mutex mutex;
  std::vector<std::pair<std::size_t, void*>> blocks;  // rounded size, block
  std::size_t bytes = 0;
};

KeptBlocks& kept() {
  static KeptBlocks* blocks = new KeptBlocks;  // never destroyed: planes may outlive statics
  return *blocks;
}

void* mapNew(std::size_t size) {
  // Mapped with room to align the block, then trimmed to it: munmap takes any 4 KiB range.
  const std::size_t mapped = size + kLargeBlockBytes;
  void* region = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (start + kLargeBlockBytes - 1) & ~(kLargeBlockBytes - 1);
  if (aligned > start) munmap(region, aligned - start);
  const std::uintptr_t tail = aligned + size, end = start + mapped;
  if (end > tail) munmap(reinterpret_cast<void*>(tail), end - tail);
  void* block = reinterpret_cast<void*>(aligned);
  // A hint: without transparent huge pages (THP "never", an old kernel) it fails, and the block
  // is used in ordinary pages.
  madvise(block, size, MADV_HUGEPAGE);
  return block;
}

}  // namespace

void* mapLargeBlock(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(-1) - 2 * kLargeBlockBytes) throw std::bad_alloc();
  const std::size_t size = roundUp(bytes);
  {
    KeptBlocks& k = kept();
    const std::lock_guard<std::mutex> lock(k.mutex);
    // The last one freed first: its pages are the likeliest still in the caches.
    for (auto it = k.blocks.rbegin(); it != k.blocks.rend(); ++it) {
      if (it->first != size) continue;
      void* block = it->second;
      k.blocks.erase(std::next(it).base());
      k.bytes -= size;
      return block;
    }
  }
  return mapNew(size);
}

void unmapLargeBlock(void* block, std::size_t bytes) noexcept {
  const std::size_t size = roundUp(bytes);
  {
    KeptBlocks& k = kept();
    const std::lock_guard<std::mutex> lock(k.mutex);
    if (k.bytes + size <= kKeptBytes) {
      try {
        k.blocks.emplace_back(size, block);
        k.bytes += size;
        return;
      } catch (const std::bad_alloc&) {
        // No room to keep it: unmapped below.
      }
    }
  }
  munmap(block, size);
}

}  // namespace truelight::reports::detail
