// Memory for large arrays. Allocations of 256 KiB or more take whole 2 MiB blocks, aligned,
// and on Linux are marked for transparent huge pages (madvise MADV_HUGEPAGE), which the
// kernel then backs with 2 MiB pages where it can (so an array of 256 KiB may hold 2 MiB).
// Why: the first touch of a fresh 4 KiB page costs the kernel several microseconds on a
// virtual machine (about 9 us measured on the benchmark machine: 40 ns per 16-byte value
// written), more than computing the value; one 2 MiB page costs about as much as 20 small
// ones, so a fresh array is filled at about 1 ns per 16 bytes. Freed blocks are kept for
// reuse (up to 256 MiB in all; release_cached_blocks() hands them back), so repeated work
// touches no fresh memory at all. Smaller allocations, and systems without madvise, use
// plain operator new.
//
// The library keeps its own large arrays (spline segments, arc-length panels, fast-method
// pieces) in LargeVector; a caller who keeps millions of samples in memory can do the same
// (std::span arguments accept it).
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace splinepace {

namespace detail {
/// At least `bytes` bytes aligned for any scalar; huge-page backed from large_threshold up.
/// @throws std::bad_alloc
void* large_allocate(std::size_t bytes);
/// Frees what large_allocate(bytes) returned (the same `bytes`).
void large_deallocate(void* p, std::size_t bytes) noexcept;
inline constexpr std::size_t large_threshold = std::size_t{256} << 10;
inline constexpr std::size_t huge_page = std::size_t{2} << 20;
}  // namespace detail

/// Returns the freed large blocks kept for reuse to the system (as malloc_trim does for the
/// heap); the bytes released.
std::size_t release_cached_blocks() noexcept;

template <class T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(detail::large_allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { detail::large_deallocate(p, n * sizeof(T)); }
  /// Default-initializes (resize(n) leaves plain numbers unset rather than writing zeros
  /// that the caller then overwrites: for arrays of millions, a pass over memory saved);
  /// give the value (resize(n, 0.0), assign) where zeros are meant.
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace splinepace
