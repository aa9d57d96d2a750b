// Curves and counters shared by the benchmarks.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "splinepace/vec.hpp"

namespace bench {

/// A planar random walk of n points with step lengths uniform in [0.2, 1.8] (seeded, so
/// every run measures the same curve).
inline std::vector<splinepace::Vec2> random_walk(std::size_t n, unsigned seed = 42) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * 3.14159265358979323846), len(0.2, 1.8);
  std::vector<splinepace::Vec2> pts;
  splinepace::Vec2 p{};
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back(p);
    const double a = angle(rng), l = len(rng);
    p += splinepace::Vec2{{l * std::cos(a), l * std::sin(a)}};
  }
  return pts;
}

/// Reports `count` samples per iteration: items per second and ns per sample.
inline void report_per_sample(benchmark::State& state, std::size_t count) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(count));
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(count),
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
}

}  // namespace bench
