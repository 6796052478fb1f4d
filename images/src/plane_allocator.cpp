#include "truelight/images/plane_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <iterator>
#include <mutex>
#include <utility>
#include <vector>

namespace truelight::images::detail {

namespace {

std::size_t roundUp(std::size_t bytes) {
  return (bytes + kLargeBlockBytes - 1) & ~(kLargeBlockBytes - 1);
}

// Freed blocks kept for the next allocation of the same (rounded) size, up to kKeptBytes in all,
// as glibc keeps freed heap memory: a process that renders or compares frame after frame reuses
// its pages instead of faulting them in (and having the kernel zero them) again. When full, the
// oldest kept block makes room (a sweep over image sizes keeps the sizes it asks for last).
constexpr std::size_t kKeptBytes = std::size_t{512} << 20;

struct KeptBlocks {
  std::mutex mutex;
  std::vector<std::pair<std::size_t, void*>> blocks;  // rounded size, block; oldest first
  std::size_t bytes = 0;
};

KeptBlocks& kept() {
  static KeptBlocks* blocks = new KeptBlocks;  // never destroyed: planes may outlive statics
  return *blocks;
}

// Unmaps every kept block (where a new mapping failed).
void releaseKept() {
  KeptBlocks& k = kept();
  const std::lock_guard<std::mutex> lock(k.mutex);
  for (const auto& [size, block] : k.blocks) munmap(block, size);
  k.blocks.clear();
  k.bytes = 0;
}

void* mapNew(std::size_t size) {
  // Mapped with room to align the block, then trimmed to it: munmap takes any 4 KiB range.
  const std::size_t mapped = size + kLargeBlockBytes;
  void* region = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED) return nullptr;
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (start + kLargeBlockBytes - 1) & ~(kLargeBlockBytes - 1);
  if (aligned > start) munmap(region, aligned - start);
  const std::uintptr_t tail = aligned + size, end = start + mapped;
  if (end > tail) munmap(reinterpret_cast<void*>(tail), end - tail);
  void* block = reinterpret_cast<void*>(aligned);
  // A hint: with THP "never" it has no effect, and where the kernel has no THP at all it fails;
  // either way the block works in ordinary pages.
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
  void* block = mapNew(size);
  if (block == nullptr) {
    releaseKept();  // blocks of other sizes may hold what this one needs
    block = mapNew(size);
  }
  if (block == nullptr) throw std::bad_alloc();
  return block;
}

void unmapLargeBlock(void* block, std::size_t bytes) noexcept {
  const std::size_t size = roundUp(bytes);
  if (size <= kKeptBytes) {
    KeptBlocks& k = kept();
    const std::lock_guard<std::mutex> lock(k.mutex);
    while (k.bytes + size > kKeptBytes) {
      munmap(k.blocks.front().second, k.blocks.front().first);
      k.bytes -= k.blocks.front().first;
      k.blocks.erase(k.blocks.begin());
    }
    try {
      k.blocks.emplace_back(size, block);
      k.bytes += size;
      return;
    } catch (const std::bad_alloc&) {
      // No room to keep it: unmapped below.
    }
  }
  munmap(block, size);
}

}  // namespace truelight::images::detail
