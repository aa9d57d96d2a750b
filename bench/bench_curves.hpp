// Curves and counters shared by the benchmarks.
#pragma once

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/rules.hpp"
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

/// The natural spline (chord parameter) through random_walk(n) and its arc-length table; not
/// copyable, as the table points to the spline.
struct Walk {
  splinepace::CubicSpline<2> spline;
  splinepace::ArcLengthTable<2> table;
  explicit Walk(std::size_t n) : spline(splinepace::fit_cubic_spline<2>(random_walk(n), {})), table(spline) {}
  Walk(const Walk&) = delete;
  Walk& operator=(const Walk&) = delete;
  /// `count` targets at constant speed over the whole path.
  std::vector<double> uniform_targets(std::size_t count) const {
    return splinepace::map_to_targets(splinepace::uniform_positions(count), table.path_length());
  }
};

/// Worst |s(tau_k) - L_k| over the ideal step L/(M-1), s re-measured by the exact table at
/// each sample's parameter (not taken from the placer).
inline double step_error(const splinepace::ArcLengthTable<2>& table, const std::vector<double>& tau,
                         const std::vector<double>& targets) {
  const double step = table.path_length() / static_cast<double>(targets.size() - 1);
  double worst = 0.0;
  for (std::size_t k = 0; k < tau.size(); ++k)
    worst = std::max(worst, std::fabs(table.length_at(tau[k]) - targets[k]) / step);
  return worst;
}

/// The exact method's stated accuracy as a fraction of the step (README: within 4 ulps of L, which
/// at the benchmarks' M = 10^6 is below 1e-9 of a step).
inline constexpr double exact_step_error_limit = 1e-9;

/// Reports step_error (above) and step_error_limit, the accuracy the method states for itself:
/// the benchmark smoke test (scripts/bench-smoke) checks the one against the other.
inline void report_step_error(benchmark::State& state, const splinepace::ArcLengthTable<2>& table,
                              const std::vector<double>& tau, const std::vector<double>& targets, double limit) {
  state.counters["step_error"] = step_error(table, tau, targets);
  state.counters["step_error_limit"] = limit;
}

/// Reports `count` samples per iteration: items per second and ns per sample.
inline void report_per_sample(benchmark::State& state, std::size_t count) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(count));
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(count),
                                                       benchmark::Counter::kIsIterationInvariantRate |
                                                           benchmark::Counter::kInvert);
}

}  // namespace bench
