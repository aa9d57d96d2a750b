// Fitting cost over n: expected O(n) (a tridiagonal solve and one pass of coefficients).
#include <benchmark/benchmark.h>

#include "bench_curves.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"

static void BM_Fit(benchmark::State& state) {
  const auto pts = bench::random_walk(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto s = splinepace::fit_cubic_spline<2>(pts, {});
    benchmark::DoNotOptimize(s);
  }
  state.SetComplexityN(state.range(0));
  state.counters["ns_per_point"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}
BENCHMARK(BM_Fit)->RangeMultiplier(8)->Range(8, 1 << 20)->Complexity(benchmark::oN);

static void BM_ArcLengthTable(benchmark::State& state) {
  const auto pts = bench::random_walk(static_cast<std::size_t>(state.range(0)));
  const auto s = splinepace::fit_cubic_spline<2>(pts, {});
  for (auto _ : state) {
    splinepace::ArcLengthTable<2> table(s);
    benchmark::DoNotOptimize(table);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ArcLengthTable)->RangeMultiplier(8)->Range(8, 1 << 20)->Complexity(benchmark::oN);
