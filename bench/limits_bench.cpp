// The limits rule's profile (time_optimal.hpp) on the benchmarks' random walk: the time to build
// it to its gap tolerance (1e-6), with the intervals it took and the gap it reached.
#include <benchmark/benchmark.h>

#include "bench_curves.hpp"
#include "splinepace/time_optimal.hpp"

// Speed 2, tangential and normal acceleration 1 (the walk's sharpest bends, curvature up to
// ~10^3, hold the motion to a crawl there and take most of the intervals).
static void BM_LimitsProfile(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  splinepace::MachineLimits m;
  m.v_max = 2.0;
  m.a_max = 1.0;
  double gap = 0.0, intervals = 0.0;
  for (auto _ : state) {
    const splinepace::TimeOptimalProfile<2> p(walk.table, m);
    gap = (p.duration() - p.lower_bound()) / p.duration();
    intervals = static_cast<double>(p.interval_count());
    benchmark::DoNotOptimize(gap);
  }
  state.counters["segments"] = static_cast<double>(state.range(0) - 1);
  state.counters["intervals"] = intervals;
  state.counters["gap_rel"] = gap;
}
BENCHMARK(BM_LimitsProfile)->Arg(100)->Arg(10001)->Unit(benchmark::kMillisecond);
