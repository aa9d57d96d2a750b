#include "splinepace/large_allocator.hpp"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace splinepace::detail {

void* large_allocate(std::size_t bytes) {
  if (bytes < large_threshold) return ::operator new(bytes);
  // aligned_alloc needs a size that is a multiple of the alignment.
  const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
  if (rounded < bytes) throw std::bad_alloc();
  void* p = std::aligned_alloc(huge_page, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, rounded, MADV_HUGEPAGE);  // a hint: where refused, 4 KiB pages as usual
#endif
  return p;
}

void large_deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < large_threshold) ::operator delete(p);
  else std::free(p);
}

}  // namespace splinepace::detail
