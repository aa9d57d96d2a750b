// Where a run's samples go: a sink receives them chunk by chunk as columns (one array per
// column), so that any number of samples streams in bounded memory. The command's sink writes
// CSV or JSON (io::SampleFileSink), the Python module's fills NumPy arrays.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include <vector>

#include "splinepace/job/columns.hpp"
#include "splinepace/placement.hpp"

namespace splinepace::job {

/// Consecutive rows [first, first + size) of the output (0-based) as columns. For one path row i
/// is sample i + 1; over many paths the k and path columns say whose sample a row is.
struct SampleChunk {
  std::size_t first = 0;
  std::size_t size = 0;
  std::array<const double*, column_count> data{};  ///< every column the run has; nullptr otherwise

  const double* operator[](Column c) const { return data[static_cast<std::size_t>(c)]; }
  /// The part [offset, offset + n) of this chunk.
  SampleChunk part(std::size_t offset, std::size_t n) const;
};

/// What the sink is about to receive.
struct SampleLayout {
  std::span<const Column> columns;  ///< the output's columns, in order (the chunks hold every column the run has)
  std::size_t count = 0;            ///< samples in all; 0 when not known before the end (many paths)
  unsigned parts = 1;               ///< workers that call prepare() at once
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  /// Once, before the first chunk.
  virtual void start(const SampleLayout& layout) { (void)layout; }
  /// False when the sink keeps nothing (a summary-only run): the columns are then not made.
  virtual bool wants_samples() const { return true; }
  /// On the worker threads, for disjoint parts of one chunk at once (`part` < layout.parts):
  /// work that can be done in parallel, such as formatting rows of text. Nothing by default.
  virtual void prepare(const SampleChunk& part_of_chunk, unsigned part) {
    (void)part_of_chunk;
    (void)part;
  }
  /// Each chunk once, in order, on the thread that called run_sample, after its prepare()s.
  virtual void consume(const SampleChunk& chunk) = 0;
  /// On the same thread, after each chunk (also when the sink keeps nothing): `done` of `total`
  /// samples (one path) or paths (run_many, `unit` "paths"). Nothing by default.
  virtual void progress(std::size_t done, std::size_t total, const char* unit) {
    (void)done;
    (void)total;
    (void)unit;
  }
};

/// A sink that keeps nothing: the run still places every sample (for its summary).
class DiscardingSink final : public SampleSink {
 public:
  bool wants_samples() const override { return false; }
  void consume(const SampleChunk&) override {}
};

/// A sink that keeps every sample in memory as Sample<D> (for plots, figures and C++ callers
/// that want the samples themselves): segment, t, tau, point, s and the target.
template <int D>
class SampleCollector final : public SampleSink {
 public:
  void start(const SampleLayout& layout) override { samples_.reserve(layout.count); }
  void consume(const SampleChunk& c) override {
    for (std::size_t i = 0; i < c.size; ++i) {
      Sample<D> s{static_cast<std::size_t>(c[Column::segment][i]) - 1, c[Column::t][i], c[Column::tau][i], {},
                  c[Column::s][i], c[Column::L][i]};
      s.point[0] = c[Column::x][i];
      s.point[1] = c[Column::y][i];
      if constexpr (D == 3) s.point[2] = c[Column::z][i];
      samples_.push_back(s);
    }
  }
  const std::vector<Sample<D>>& samples() const { return samples_; }
  std::vector<Sample<D>> take() { return std::move(samples_); }

 private:
  std::vector<Sample<D>> samples_;
};

}  // namespace splinepace::job
