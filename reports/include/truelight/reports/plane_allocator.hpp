// Storage for an image's planes: blocks of 2 MiB and more are mapped on their own, aligned to
// 2 MiB and marked for transparent huge pages (madvise), so that the first touch of a frame's
// layers takes one page fault per 2 MiB instead of one per 4 KiB. Measured here (a virtual
// machine, THP in madvise mode): 107 MB of fresh planes, zeroed, 300 ms in 4 KiB pages and 12 ms
// in huge pages. Where the kernel gives no huge pages (THP off, none free) the mapping works in
// ordinary pages, as before. Freed large blocks are kept (up to 512 MiB) for the next plane of
// the same size, as glibc keeps freed heap memory. Smaller blocks come from operator new.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace truelight::reports {

namespace detail {
// A block of `bytes` (>= kLargeBlockBytes), 2 MiB aligned, not necessarily zeroed (a kept
// one); throws std::bad_alloc.
void* mapLargeBlock(std::size_t bytes);
void unmapLargeBlock(void* block, std::size_t bytes) noexcept;
inline constexpr std::size_t kLargeBlockBytes = std::size_t{2} << 20;
}  // namespace detail

template <class T>
class PlaneAllocator {
 public:
  using value_type = T;
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "operator new's alignment");

  PlaneAllocator() = default;
  template <class U>
  PlaneAllocator(const PlaneAllocator<U>&) noexcept {}  // NOLINT: converting, as std::allocator

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= detail::kLargeBlockBytes) return static_cast<T*>(detail::mapLargeBlock(bytes));
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= detail::kLargeBlockBytes) {
      detail::unmapLargeBlock(p, bytes);
    } else {
      ::operator delete(p);
    }
  }

  template <class U>
  bool operator==(const PlaneAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const PlaneAllocator<U>&) const noexcept {
    return false;
  }
};

// One channel of a LayeredImage: width x height floats, row-major.
using Plane = std::vector<float, PlaneAllocator<float>>;

}  // namespace truelight::reports
