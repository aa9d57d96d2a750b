// Constant-speed placement with the exact method: N = 10^4 random-walk points and
// M = 10^6 samples (the core issue's case), reported as ns per sample.
#include <benchmark/benchmark.h>

#include <chrono>
#include <random>

#include "bench_curves.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/frames.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"

static void BM_PlaceUniformExact(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  const auto& table = walk.table;
  const auto count = static_cast<std::size_t>(state.range(1));
  const double length = table.path_length();
  for (auto _ : state) {
    splinepace::ExactPlacer<2> placer(table);
    double sink = 0;
    for (std::size_t k = 1; k <= count; ++k) sink += placer.place(splinepace::uniform_target(k, count, length)).t;
    benchmark::DoNotOptimize(sink);
  }
  bench::report_per_sample(state, count);
  state.SetComplexityN(static_cast<int64_t>(count));
}
BENCHMARK(BM_PlaceUniformExact)
    ->Args({10000, 1000000})
    ->Args({10000, 100000})
    ->Args({10000, 10000})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// The exact method in batches (place_exact_sorted: per-panel seeds, independent samples).
static void BM_PlaceUniformExactSorted(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  const auto& table = walk.table;
  const auto count = static_cast<std::size_t>(state.range(1));
  const std::vector<double> targets = walk.uniform_targets(count);
  std::vector<splinepace::Sample<2>> out(count);
  for (auto _ : state) {
    splinepace::place_exact_sorted<2>(table, targets, out);
    benchmark::DoNotOptimize(out.data());
  }
  bench::report_per_sample(state, count);
  std::vector<double> tau(count);
  for (std::size_t k = 0; k < count; ++k) tau[k] = out[k].tau;
  bench::report_step_error(state, table, tau, targets, bench::exact_step_error_limit);
  state.SetComplexityN(static_cast<int64_t>(count));
}
BENCHMARK(BM_PlaceUniformExactSorted)
    ->Args({10000, 1000000})
    ->Args({10000, 100000})
    ->Args({10000, 10000})
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// The fast method at 1e-6 of the ideal step: the build, then the placement.
static void BM_PlaceUniformFast(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  const auto& table = walk.table;
  const auto count = static_cast<std::size_t>(state.range(1));
  const double length = table.path_length();
  const splinepace::FastInverse<2> inverse(table, 1e-6 * length / static_cast<double>(count - 1));
  for (auto _ : state) {
    splinepace::FastPlacer<2> placer(inverse);
    double sink = 0;
    for (std::size_t k = 1; k <= count; ++k) sink += placer.place(splinepace::uniform_target(k, count, length)).point[0];
    benchmark::DoNotOptimize(sink);
  }
  bench::report_per_sample(state, count);
  state.counters["pieces"] = static_cast<double>(inverse.piece_count());
  state.counters["bound_over_step"] = inverse.error_bound() / (length / static_cast<double>(count - 1));
}
BENCHMARK(BM_PlaceUniformFast)->Args({10000, 1000000})->Args({10000, 100000})->Unit(benchmark::kMillisecond);

static void BM_FastBuild(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  const auto& table = walk.table;
  const double tol = 1e-6 * table.path_length() / 1e6;
  for (auto _ : state) {
    splinepace::FastInverse<2> inverse(table, tol);
    benchmark::DoNotOptimize(inverse.error_bound());
  }
  state.counters["ns_per_segment"] = benchmark::Counter(static_cast<double>(state.range(0) - 1),
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_FastBuild)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

// The fast method's batch form: targets placed piece by piece into a reused buffer.
static void BM_PlaceUniformFastBatch(benchmark::State& state) {
  const bench::Walk walk(static_cast<std::size_t>(state.range(0)));
  const auto& table = walk.table;
  const auto count = static_cast<std::size_t>(state.range(1));
  const double length = table.path_length();
  const splinepace::FastInverse<2> inverse(table, 1e-6 * length / static_cast<double>(count - 1));
  const std::vector<double> targets = walk.uniform_targets(count);
  std::vector<splinepace::Sample<2>> out(count);
  for (auto _ : state) {
    inverse.place_sorted(targets, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  bench::report_per_sample(state, count);
  std::vector<double> tau(count);
  for (std::size_t k = 0; k < count; ++k) tau[k] = out[k].tau;
  const double bound_over_step = inverse.error_bound() / (length / static_cast<double>(count - 1));
  bench::report_step_error(state, table, tau, targets, bound_over_step);  // measured, against the bound
  state.counters["bound_over_step"] = bound_over_step;
  state.counters["pieces"] = static_cast<double>(inverse.piece_count());
}
BENCHMARK(BM_PlaceUniformFastBatch)->Args({10000, 1000000})->Unit(benchmark::kMillisecond);

// Streaming, as the command does: targets placed chunk by chunk into one reused buffer that
// stays in cache, so the figure is the placement's own cost, not the memory bandwidth of
// storing 56-byte samples (BM_PlaceUniformFastBatch and BM_PlaceUniformExactSorted store all).
template <class Place>
void place_streaming(benchmark::State& state, const std::vector<double>& targets, Place place) {
  constexpr std::size_t chunk = 4096;
  std::vector<splinepace::Sample<2>> buffer(chunk);
  for (auto _ : state) {
    for (std::size_t first = 0; first < targets.size(); first += chunk) {
      const std::size_t n = std::min(chunk, targets.size() - first);
      place(std::span<const double>(targets).subspan(first, n), std::span<splinepace::Sample<2>>(buffer).first(n));
      benchmark::DoNotOptimize(buffer.data());
      benchmark::ClobberMemory();
    }
  }
  bench::report_per_sample(state, targets.size());
}

static void BM_PlaceUniformFastStream(benchmark::State& state) {
  const bench::Walk walk(10000);
  const std::size_t count = 1000000;
  const splinepace::FastInverse<2> inverse(walk.table, 1e-6 * walk.table.path_length() / static_cast<double>(count - 1));
  place_streaming(state, walk.uniform_targets(count), [&](auto targets, auto out) { inverse.place_sorted(targets, out); });
}
BENCHMARK(BM_PlaceUniformFastStream)->Unit(benchmark::kMillisecond);

static void BM_PlaceUniformExactStream(benchmark::State& state) {
  const bench::Walk walk(10000);
  place_streaming(state, walk.uniform_targets(1000000),
                  [&](auto targets, auto out) { splinepace::place_exact_sorted<2>(walk.table, targets, out); });
}
BENCHMARK(BM_PlaceUniformExactStream)->Unit(benchmark::kMillisecond);

// The exact method on all cores: contiguous ranges, one march each.
static void BM_PlaceUniformExactParallel(benchmark::State& state) {
  const bench::Walk walk(10000);
  const auto& table = walk.table;
  const std::size_t count = 1000000;
  const std::vector<double> targets = walk.uniform_targets(count);
  std::vector<splinepace::Sample<2>> out(count);
  for (auto _ : state) {
    splinepace::place_exact_parallel<2>(table, targets, out, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(out.data());
  }
  bench::report_per_sample(state, count);
}
BENCHMARK(BM_PlaceUniformExactParallel)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// Frames along a 3D path (issue: orientation): the rotation-minimizing frame's quaternion at each
// sample of an exact placement, against the placement alone (position only), on a 3D random walk
// of 10^3 points; the frames' grid is built once outside the loop (its build time is a counter).
static splinepace::CubicSpline<3> walk3(std::size_t n) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> len(0.2, 1.8);
  std::vector<splinepace::Vec3> pts;
  splinepace::Vec3 p{};
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back(p);
    const splinepace::Vec3 d{{g(rng), g(rng), g(rng)}};
    p += d * (len(rng) / splinepace::norm(d));
  }
  return splinepace::fit_cubic_spline<3>(pts, {});
}

static void BM_Frames3D(benchmark::State& state) {
  const auto spline = walk3(1000);
  const splinepace::ArcLengthTable<3> table(spline);
  const std::size_t count = 100000;
  const auto targets = splinepace::map_to_targets(splinepace::uniform_positions(count), table.path_length());
  std::vector<splinepace::Sample<3>> out(count);
  const auto t0 = std::chrono::steady_clock::now();
  const splinepace::FrameField frames(table, {});
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const bool with_frames = state.range(0) == 1;
  const splinepace::Vec3 x{{1, 0, 0}}, z{{0, 0, 1}};
  for (auto _ : state) {
    splinepace::place_exact_sorted<3>(table, targets, out);
    if (with_frames) {
      double sink = 0.0;
      for (const auto& s : out) sink += frames.quaternion_at({s.segment, s.t}, s.s, x, z).w;
      benchmark::DoNotOptimize(sink);
    }
    benchmark::DoNotOptimize(out.data());
  }
  bench::report_per_sample(state, count);
  state.counters["frames_build_ms"] = build_ms;
  state.counters["grid_steps"] = static_cast<double>(frames.report().grid_steps);
}
BENCHMARK(BM_Frames3D)->Arg(0)->Arg(1)->ArgName("frames")->Unit(benchmark::kMillisecond);
