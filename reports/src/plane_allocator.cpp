#include "truelight/reports/plane_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace truelight::reports::detail {

namespace {

std::size_t roundUp(std::size_t bytes) {
  return (bytes + kLargeBlockBytes - 1) & ~(kLargeBlockBytes - 1);
}

}  // namespace

void* mapLargeBlock(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(-1) - 2 * kLargeBlockBytes) throw std::bad_alloc();
  const std::size_t size = roundUp(bytes);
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

void unmapLargeBlock(void* block, std::size_t bytes) noexcept {
  munmap(block, roundUp(bytes));
}

}  // namespace truelight::reports::detail
