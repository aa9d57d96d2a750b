// The limits rule's profile (time_optimal.hpp) on the benchmarks' random walk and on a smooth
// spiral: the time to build it to its gap tolerance (1e-6), with the intervals it took and the
// gap it reached.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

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

// A smooth path: an Archimedean spiral through N points 0.02 rad apart (radius 5 to 5 + 0.01 N),
// v-max 2, a-max 1, a-normal 0.05 (the normal limit holds the speed under v-max on the inner
// turns): what a CNC contour or a camera move is like, with no near-cusps.
static void BM_LimitsProfileSpiral(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<splinepace::Vec<2>> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double th = 0.02 * static_cast<double>(i), r = 5.0 + 0.5 * th;
    points[i] = {r * std::cos(th), r * std::sin(th)};
  }
  const auto spline = splinepace::fit_cubic_spline<2>(points, {});
  const splinepace::ArcLengthTable<2> table(spline);
  splinepace::MachineLimits m;
  m.v_max = 2.0;
  m.a_max = 1.0;
  m.a_normal = 0.05;
  double gap = 0.0, intervals = 0.0;
  for (auto _ : state) {
    const splinepace::TimeOptimalProfile<2> p(table, m);
    gap = (p.duration() - p.lower_bound()) / p.duration();
    intervals = static_cast<double>(p.interval_count());
    benchmark::DoNotOptimize(gap);
  }
  state.counters["segments"] = static_cast<double>(n - 1);
  state.counters["intervals"] = intervals;
  state.counters["gap_rel"] = gap;
  state.counters["gap_rel_limit"] = m.gap_tolerance;  // reached here (the smoke test checks it)
}
BENCHMARK(BM_LimitsProfileSpiral)->Arg(10001)->Unit(benchmark::kMillisecond);
