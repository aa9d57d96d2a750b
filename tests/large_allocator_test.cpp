#include "splinepace/large_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <new>
#include <numeric>

using namespace splinepace;

TEST(LargeAllocator, LargeArraysTakeAlignedHugePageBlocks) {
  LargeVector<double> big(detail::large_threshold / sizeof(double) + 1);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % detail::huge_page, 0u);
  std::iota(big.begin(), big.end(), 0.0);
  EXPECT_EQ(big.back(), static_cast<double>(big.size() - 1));
  LargeVector<double> small(16, 1.0);  // below the threshold: operator new
  EXPECT_EQ(small[15], 1.0);
}

TEST(LargeAllocator, GrowthKeepsTheValuesAcrossTheThreshold) {
  LargeVector<std::uint32_t> v;
  const std::size_t n = 3 * detail::huge_page / sizeof(std::uint32_t);  // small, then large blocks
  for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(v[i], i);
  v.shrink_to_fit();
  EXPECT_EQ(v[n - 1], n - 1);
}

TEST(LargeAllocator, RefusesAnImpossibleSize) {
  LargeAllocator<double> a;
  EXPECT_THROW((void)a.allocate(static_cast<std::size_t>(-1) / 4), std::bad_alloc);
}

TEST(LargeAllocator, FreedBlocksAreReusedAndCanBeReleased) {
  const std::size_t n = 3 * detail::huge_page / sizeof(double);
  const void* first = nullptr;
  {
    LargeVector<double> a(n);
    first = a.data();
  }
  LargeVector<double> b(n);  // the same size again: the block just freed
  EXPECT_EQ(b.data(), first);
  LargeVector<double>().swap(b);  // frees b's block into the cache
  EXPECT_GE(release_cached_blocks(), 3 * detail::huge_page);  // at least that block of 6 MiB
  EXPECT_EQ(release_cached_blocks(), 0u);
}
