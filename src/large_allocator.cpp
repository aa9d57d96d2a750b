#include "splinepace/large_allocator.hpp"

#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace splinepace::detail {
namespace {

/// Freed blocks kept for reuse, up to a total of 256 MiB (a spline of 10^6 points holds about
/// 100 MiB): a block handed back to the system comes back as fresh pages that the kernel
/// zeroes on first touch, which for repeated work (a fit per frame, a benchmark loop) costs
/// more than the work itself. Blocks are reused at exactly their size; when the cache is full
/// the oldest go back to the system. Never destroyed (blocks may be freed during static
/// destruction); what it holds at exit stays reachable.
struct BlockCache {
  std::mutex mutex;
  std::vector<std::pair<void*, std::size_t>> blocks;
  std::size_t bytes = 0;
  static constexpr std::size_t limit = std::size_t{256} << 20;
};

BlockCache& cache() {
  static BlockCache* c = new BlockCache;
  return *c;
}

}  // namespace

void* large_allocate(std::size_t bytes) {
  if (bytes < large_threshold) return ::operator new(bytes);
  // aligned_alloc needs a size that is a multiple of the alignment.
  const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
  if (rounded < bytes) throw std::bad_alloc();
  {
    BlockCache& c = cache();
    const std::lock_guard lock(c.mutex);
    for (std::size_t i = c.blocks.size(); i-- > 0;)
      if (c.blocks[i].second == rounded) {
        void* p = c.blocks[i].first;
        c.blocks.erase(c.blocks.begin() + static_cast<std::ptrdiff_t>(i));
        c.bytes -= rounded;
        return p;
      }
  }
  void* p = std::aligned_alloc(huge_page, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(p, rounded, MADV_HUGEPAGE);  // a hint: where refused, 4 KiB pages as usual
#endif
  return p;
}

void large_deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < large_threshold) {
    ::operator delete(p);
    return;
  }
  const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
  if (rounded > BlockCache::limit) {
    std::free(p);
    return;
  }
  // Room is made by handing back the oldest blocks: the sizes in use now are the ones that
  // come back (a cache full of sizes an earlier job used would refuse them all).
  std::vector<void*> released;
  try {
    BlockCache& c = cache();
    const std::lock_guard lock(c.mutex);
    std::size_t oldest = 0;
    while (c.bytes + rounded > BlockCache::limit && oldest < c.blocks.size()) {
      released.push_back(c.blocks[oldest].first);
      c.bytes -= c.blocks[oldest++].second;
    }
    c.blocks.erase(c.blocks.begin(), c.blocks.begin() + static_cast<std::ptrdiff_t>(oldest));
    c.blocks.emplace_back(p, rounded);
    c.bytes += rounded;
  } catch (...) {  // no memory for the lists: give the block back instead
    released.clear();
    std::free(p);
  }
  for (void* q : released) std::free(q);
}

}  // namespace splinepace::detail

namespace splinepace {

std::size_t release_cached_blocks() noexcept {
  detail::BlockCache& c = detail::cache();
  std::vector<std::pair<void*, std::size_t>> blocks;
  {
    const std::lock_guard lock(c.mutex);
    blocks.swap(c.blocks);
    c.bytes = 0;
  }
  std::size_t bytes = 0;
  for (const auto& [p, size] : blocks) {
    std::free(p);
    bytes += size;
  }
  return bytes;
}

}  // namespace splinepace
