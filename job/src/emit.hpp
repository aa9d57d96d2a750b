// A path's samples to a sink, chunk by chunk, the blocks of each chunk on a pool of workers.
// Internal to the job layer.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

#include "sampler.hpp"
#include "splinepace/job/run.hpp"
#include "worker_pool.hpp"

namespace splinepace::job {

/// Workers for a run of `count` samples on one path: `threads` (0: one per core), no more than
/// a chunk has blocks.
inline unsigned workers_for(unsigned threads, std::size_t count) {
  const unsigned wanted = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  const std::size_t blocks = (std::min(count, chunk_samples) + placement_block - 1) / placement_block;
  return static_cast<unsigned>(std::min<std::size_t>(wanted, std::max<std::size_t>(blocks, 1)));
}

/// The output's columns: --columns, or every column the run has.
inline std::vector<Column> output_columns(const SampleSpec& spec, const ColumnSet& set) {
  return spec.columns.empty() ? set.all() : parse_columns(spec.columns, set);
}

/// Hands `count` samples to `sink` chunk by chunk, as rows row0, row0 + 1, ... of the output.
/// `fill(part, first, n, columns, chunk_offset)` makes samples [first, first + n) (0-based, one
/// placement block or less, at a fixed place) and returns their largest |s - L|; the pool's
/// workers (`part`) take a chunk's blocks in turn, each the next one left, so that a worker
/// that starts late (a new thread waits a millisecond or two for a sleeping core) or runs slow
/// (a core the host shares) leaves its share to the others; a block's samples do not depend on
/// who makes them. Then the sink prepares the rows of each worker's part of the chunk there;
/// `after_chunk(samples_done)` follows each chunk. Returns the largest |s - L|.
template <class Fill, class After>
double emit_chunks(std::size_t count, const ColumnSet& set, WorkerPool& pool, SampleSink& sink, ChunkColumns& columns,
                   std::size_t row0, Fill fill, After after_chunk) {
  const bool keep = sink.wants_samples();
  const unsigned parts = pool.size();
  if (keep) columns.reserve(set, std::min(count, chunk_samples));
  std::vector<double> worst(parts, 0.0);
  for (std::size_t first = 0; first < count; first += chunk_samples) {
    const std::size_t n = std::min(chunk_samples, count - first);
    const std::size_t blocks = (n + placement_block - 1) / placement_block;
    const SampleChunk chunk = columns.chunk(row0 + first, n);
    // A failing block stops the blocks after it; the error is the first block's that fails,
    // whoever ran it (every block before it is still made), so the message does not depend on
    // the threads.
    std::atomic<std::size_t> next{0}, failed{blocks};
    std::vector<std::pair<std::size_t, std::exception_ptr>> errors(parts, {blocks, nullptr});
    pool.run([&](unsigned part) {
      for (std::size_t b; (b = next.fetch_add(1, std::memory_order_relaxed)) < failed.load(std::memory_order_relaxed);) {
        const std::size_t offset = b * placement_block, m = std::min(placement_block, n - offset);
        try {
          worst[part] = std::max(worst[part], fill(part, first + offset, m, keep ? &columns : nullptr, offset));
        } catch (...) {
          errors[part] = {b, std::current_exception()};
          for (std::size_t f = failed.load(); b < f && !failed.compare_exchange_weak(f, b);) {
          }
          return;
        }
      }
    });
    if (failed.load() < blocks)
      for (const auto& [b, e] : errors)
        if (b == failed.load()) std::rethrow_exception(e);
    if (keep) {
      pool.run([&](unsigned part) {
        const std::size_t b0 = blocks * part / parts, b1 = blocks * (part + 1) / parts;
        if (b0 == b1) return;
        const std::size_t begin = b0 * placement_block, end = std::min(n, b1 * placement_block);
        sink.prepare(chunk.part(begin, end - begin), part);
      });
      sink.consume(chunk);
    }
    after_chunk(first + n);
  }
  return *std::max_element(worst.begin(), worst.end());
}

/// One path's run: the sink's start, then its chunks.
template <class Fill>
double emit_path(std::size_t count, const ColumnSet& set, const std::vector<Column>& selection, WorkerPool& pool,
                 SampleSink& sink, Fill fill) {
  sink.start({selection, count, pool.size()});
  ChunkColumns columns;
  return emit_chunks(count, set, pool, sink, columns, 0, fill,
                     [&](std::size_t done) { sink.progress(done, count, "samples"); });
}

}  // namespace splinepace::job
