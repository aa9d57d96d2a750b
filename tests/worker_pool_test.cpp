#include "worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "emit.hpp"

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

// The blocks of a chunk go to whichever worker is free; every block is made once, and when
// blocks fail the error is the lowest failing block's, whoever ran it and however long the
// others took.
TEST(EmitChunks, MakesEachBlockOnceAndReportsTheLowestFailingBlock) {
  using namespace splinepace::job;
  const std::size_t count = 3 * chunk_samples + 5;  // four chunks, the last of one short block
  const std::size_t blocks = (count + placement_block - 1) / placement_block;
  for (unsigned workers : {1u, 2u, 3u}) {
    WorkerPool pool(workers);
    DiscardingSink sink;
    ChunkColumns columns;
    std::vector<std::atomic<int>> made(blocks);
    std::size_t chunks = 0;
    const double worst = emit_chunks(
        count, ColumnSet{}, pool, sink, columns, 0,
        [&](unsigned, std::size_t first, std::size_t n, ChunkColumns*, std::size_t) {
          EXPECT_EQ(first % placement_block, 0u);
          EXPECT_EQ(n, std::min(placement_block, count - first));
          ++made[first / placement_block];
          return static_cast<double>(first / placement_block);
        },
        [&](std::size_t) { ++chunks; });
    EXPECT_EQ(worst, static_cast<double>(blocks - 1));
    EXPECT_EQ(chunks, 4u);
    for (const auto& m : made) EXPECT_EQ(m.load(), 1);
    for (int trial = 0; trial < 20; ++trial) {
      try {
        emit_chunks(
            count, ColumnSet{}, pool, sink, columns, 0,
            [&](unsigned, std::size_t first, std::size_t, ChunkColumns*, std::size_t) -> double {
              const std::size_t b = first / placement_block, low = 21 + trial % 5;
              if (b == low) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // fails last
              if (b == low || b == 27 || b == 40)
                throw std::runtime_error("block " + std::to_string(b));
              return 0.0;
            },
            [](std::size_t) {});
        FAIL() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), "block " + std::to_string(21 + trial % 5)) << workers;
      }
    }
  }
}
