#include "worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

using splinepace::job::WorkerPool;

TEST(WorkerPool, RunsEveryPartOncePerJob) {
  for (unsigned workers : {1u, 2u, 3u}) {
    WorkerPool pool(workers);
    ASSERT_EQ(pool.size(), workers);
    std::vector<std::atomic<int>> runs(workers);
    for (int job = 0; job < 200; ++job) pool.run([&](unsigned part) { ++runs[part]; });
    for (const auto& r : runs) EXPECT_EQ(r.load(), 200);
  }
  EXPECT_EQ(WorkerPool(0).size(), 1u);  // at least the caller
}

TEST(WorkerPool, RethrowsTheLowestFailingPartAndStaysUsable) {
  WorkerPool pool(3);
  try {
    pool.run([](unsigned part) {
      if (part >= 1) throw std::runtime_error("part " + std::to_string(part));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "part 1");
  }
  std::atomic<int> done{0};
  pool.run([&](unsigned) { ++done; });  // the earlier errors are gone
  EXPECT_EQ(done.load(), 3);
}
