// Storage for an image's planes: blocks of 2 MiB and more are mapped on their own, aligned to
// 2 MiB and marked for transparent huge pages (madvise), so that the first touch of a frame's
// layers takes one page fault per 2 MiB instead of one per 4 KiB. Measured here (a virtual
// machine, THP in madvise mode): 107 MB of fresh planes, zeroed, 300 ms in 4 KiB pages and 12 ms
// in huge pages. Where the kernel gives no huge pages (THP off, none free) the mapping works in
// ordinary pages, as before. Freed large blocks are kept (up to 512 MiB, the oldest given back
// first) for the next plane of the same size, as glibc keeps freed heap memory. Smaller blocks,
// and every block under AddressSanitizer, come from operator new. The cost: a plane's pages
// round up to whole 2 MiB (a 1280x720 plane, 3.7 MB, holds 4 MiB: +14%); mapping only its
// aligned part in huge pages would leave 400 small faults a plane.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace truelight::images {

namespace detail {
// A block of `bytes` (>= kLargeBlockBytes), 2 MiB aligned, not necessarily zeroed (a kept
// one); throws std::bad_alloc.
void* mapLargeBlock(std::size_t bytes);
void unmapLargeBlock(void* block, std::size_t bytes) noexcept;
inline constexpr std::size_t kLargeBlockBytes = std::size_t{2} << 20;
// Under AddressSanitizer every block comes from operator new, so that ASan sees the planes (a
// use after free, a write past the end; a kept block would hide both).
#if defined(__SANITIZE_ADDRESS__)  // GCC
#define TRUELIGHT_PLANES_UNDER_ASAN 1
#elif defined(__has_feature)  // Clang
#if __has_feature(address_sanitizer)
#define TRUELIGHT_PLANES_UNDER_ASAN 1
#endif
#endif
#ifdef TRUELIGHT_PLANES_UNDER_ASAN
inline constexpr bool kMapsLargeBlocks = false;
#else
inline constexpr bool kMapsLargeBlocks = true;
#endif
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
    if (detail::kMapsLargeBlocks && bytes >= detail::kLargeBlockBytes) {
      return static_cast<T*>(detail::mapLargeBlock(bytes));
    }
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (detail::kMapsLargeBlocks && bytes >= detail::kLargeBlockBytes) {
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

}  // namespace truelight::images
