// The paper's method (place_paper: implicit gradient, eq. (11) by bisection, the segment walk
// and the end correction) on a smooth curve, an Archimedean spiral through 10^3 points with the
// additional point, over M.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_curves.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/paper_method.hpp"
#include "splinepace/rules.hpp"

static void BM_PlacePaper(benchmark::State& state) {
  splinepace::FitOptions<2> options;
  options.extra = splinepace::ExtraPoint::last;  // the paper's additional data point
  // A smooth curve: the method is first order and made for dense sampling of smooth paths (on
  // the benchmarks' random walk, with its sharp turns, its drift overruns P_n).
  std::vector<splinepace::Vec2> points;
  for (int i = 0; i <= 1000; ++i) {
    const double angle = 0.02 * 3.14159265358979323846 * i;  // ten turns
    points.push_back(splinepace::Vec2{{angle * std::cos(angle), angle * std::sin(angle)}});
  }
  const auto spline = splinepace::fit_cubic_spline<2>(points, options);
  const splinepace::ArcLengthTable<2> table(spline);
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::vector<double> u = splinepace::uniform_positions(count);
  double worst = 0.0;
  for (auto _ : state) {
    const splinepace::PaperResult result = splinepace::place_paper(table, u);
    benchmark::DoNotOptimize(result.samples.data());
  }
  // Its accuracy, measured against the exact realization of the same positions (first order:
  // a fraction of a step, as the paper's figures show).
  worst = splinepace::paper_accuracy(table, u, splinepace::place_paper(table, u)).max_rel_spacing_error;
  bench::report_per_sample(state, count);
  state.counters["max_rel_spacing_error"] = worst;
  state.SetComplexityN(static_cast<int64_t>(count));
}
BENCHMARK(BM_PlacePaper)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
