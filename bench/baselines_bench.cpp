// Baselines a user would otherwise write, on the same curve as place_bench.cpp (N = 10^4
// random-walk points, natural spline, chord parameter), built from Debian's packages:
//   - Boost.Math: a per-segment arc-length table by gauss_kronrod<double, 15> (adaptive),
//     then a march over the increasing targets: newton_raphson_iterate from the previous
//     sample, each s(t) the previous arc length plus one 15-point rule over the short interval;
//   - GSL: gsl_spline (natural cubic, x and y over the same chord-length knots), arc lengths by
//     gsl_integration_qag (Gauss-Kronrod 21), and a march: GSL's Newton solver
//     (gsl_root_fdfsolver_newton) from a warm start, the previous sample plus the remaining arc
//     length over the speed there (what a competent GSL user writes; BM_BaselineGsl), or Brent's
//     method (gsl_root_fsolver_brent) bracketed by the previous sample and the segment end
//     (BM_BaselineGslBrent), each evaluation a qag integral over the short interval.
// Each reports ns per sample and its worst |s - L| over the ideal step L/(M-1), s measured by
// splinepace's exact arc length at the sample's parameter (the curves are the same spline).
#include <benchmark/benchmark.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_spline.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "bench_curves.hpp"
#include "boost_composite.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"

namespace {

constexpr std::size_t kPoints = 10000;

void BM_BaselineBoost(benchmark::State& state) {
  const bench::Walk walk(kPoints);
  const auto count = static_cast<std::size_t>(state.range(0));
  const auto targets = walk.uniform_targets(count);
  std::vector<double> tau(count);
  for (auto _ : state) {
    bench::BoostComposite boost_way(walk.spline);  // its table counts, as in BM_SplinepaceWholeJob
    for (std::size_t k = 0; k < count; ++k) tau[k] = boost_way.tau_at(targets[k]);
    benchmark::DoNotOptimize(tau.data());
  }
  bench::report_per_sample(state, count);
  // gauss_kronrod's relative tolerance 1e-10, accumulated over the path's table (L / step = M - 1).
  bench::report_step_error(state, walk.table, tau, targets, 1e-10 * static_cast<double>(count - 1));
}
BENCHMARK(BM_BaselineBoost)->Arg(1000000)->Unit(benchmark::kMillisecond);

// ---- GSL: gsl_spline + gsl_integration_qag + Newton or Brent ----------------------------------------

struct GslComposite {
  std::vector<double> knots;
  std::unique_ptr<gsl_spline, decltype(&gsl_spline_free)> x{nullptr, gsl_spline_free}, y{nullptr, gsl_spline_free};
  std::unique_ptr<gsl_interp_accel, decltype(&gsl_interp_accel_free)> acc{gsl_interp_accel_alloc(), gsl_interp_accel_free};
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> work{
      gsl_integration_workspace_alloc(64), gsl_integration_workspace_free};
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver{gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                             gsl_root_fsolver_free};
  std::unique_ptr<gsl_root_fdfsolver, decltype(&gsl_root_fdfsolver_free)> newton{
      gsl_root_fdfsolver_alloc(gsl_root_fdfsolver_newton), gsl_root_fdfsolver_free};
  std::vector<double> cumulative;
  std::size_t seg = 0;  // the march: the previous sample
  double t_prev = 0.0, s_prev = 0.0;

  explicit GslComposite(const std::vector<splinepace::Vec2>& pts) {
    std::vector<double> xs, ys;
    double tau = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (i) tau += splinepace::norm(pts[i] - pts[i - 1]);
      knots.push_back(tau);
      xs.push_back(pts[i][0]);
      ys.push_back(pts[i][1]);
    }
    x.reset(gsl_spline_alloc(gsl_interp_cspline, pts.size()));
    y.reset(gsl_spline_alloc(gsl_interp_cspline, pts.size()));
    gsl_spline_init(x.get(), knots.data(), xs.data(), pts.size());
    gsl_spline_init(y.get(), knots.data(), ys.data(), pts.size());
    cumulative.push_back(0.0);
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) cumulative.push_back(cumulative.back() + length(knots[i], knots[i + 1]));
  }
  double speed(double t) {
    const double dx = gsl_spline_eval_deriv(x.get(), t, acc.get()), dy = gsl_spline_eval_deriv(y.get(), t, acc.get());
    return std::hypot(dx, dy);
  }
  double length(double a, double b) {
    gsl_function f{[](double t, void* self) { return static_cast<GslComposite*>(self)->speed(t); }, this};
    double result = 0.0, error = 0.0;
    gsl_integration_qag(&f, a, b, 1e-13, 1e-11, 64, GSL_INTEG_GAUSS21, work.get(), &result, &error);
    return result;
  }
  /// Moves the march to the segment holding `target` when it has left the current one.
  void enter_segment_of(double target) {
    if (target >= cumulative[seg + 1] || target < cumulative[seg]) {
      const auto it = std::upper_bound(cumulative.begin(), cumulative.end() - 1, target);
      seg = static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, it - cumulative.begin() - 1));
      t_prev = knots[seg];
      s_prev = cumulative[seg];
    }
  }
  /// Targets in increasing order: GSL's Newton solver from t_prev + (target - s_prev) / speed,
  /// f the previous arc length plus a qag integral over the short interval, f' the speed; stops
  /// when a step moves t by less than 1e-12 (Brent's interval test below, as a step).
  double tau_at_newton(double target) {
    enter_segment_of(target);
    if (target <= s_prev) return t_prev;
    struct Ctx {
      GslComposite* self;
      double a, r;
    } ctx{this, t_prev, target - s_prev};
    gsl_function_fdf f{[](double t, void* p) {
                         auto* c = static_cast<Ctx*>(p);
                         return c->self->length(c->a, t) - c->r;
                       },
                       [](double t, void* p) { return static_cast<Ctx*>(p)->self->speed(t); },
                       [](double t, void* p, double* value, double* slope) {
                         auto* c = static_cast<Ctx*>(p);
                         *value = c->self->length(c->a, t) - c->r;
                         *slope = c->self->speed(t);
                       },
                       &ctx};
    double t = std::min(t_prev + ctx.r / speed(t_prev), knots[seg + 1]);
    gsl_root_fdfsolver_set(newton.get(), &f, t);
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double before = t;
      gsl_root_fdfsolver_iterate(newton.get());
      t = gsl_root_fdfsolver_root(newton.get());
      if (gsl_root_test_delta(t, before, 1e-12, 0) == GSL_SUCCESS) break;
    }
    s_prev += length(t_prev, t);
    t_prev = t;
    return t;
  }
  /// Targets in increasing order: Brent on [previous sample, segment end], each evaluation
  /// the previous arc length plus a qag integral over the short interval.
  double tau_at_brent(double target) {
    enter_segment_of(target);
    const double b = knots[seg + 1];
    if (target <= s_prev) return t_prev;
    struct Ctx {
      GslComposite* self;
      double a, r;
    } ctx{this, t_prev, target - s_prev};
    gsl_function f{[](double t, void* p) {
                     auto* c = static_cast<Ctx*>(p);
                     return c->self->length(c->a, t) - c->r;
                   },
                   &ctx};
    gsl_root_fsolver_set(solver.get(), &f, t_prev, b);
    double t = t_prev;
    for (int iteration = 0; iteration < 100; ++iteration) {
      gsl_root_fsolver_iterate(solver.get());
      t = gsl_root_fsolver_root(solver.get());
      if (gsl_root_test_interval(gsl_root_fsolver_x_lower(solver.get()), gsl_root_fsolver_x_upper(solver.get()), 1e-12, 0) ==
          GSL_SUCCESS)
        break;
    }
    s_prev += length(t_prev, t);
    t_prev = t;
    return t;
  }
};

template <double (GslComposite::*tau_at)(double)>
void gsl_baseline(benchmark::State& state) {
  gsl_set_error_handler_off();
  const auto pts = bench::random_walk(kPoints);
  const bench::Walk walk(kPoints);  // the same points
  const auto count = static_cast<std::size_t>(state.range(0));
  const auto targets = walk.uniform_targets(count);
  std::vector<double> tau(count);
  for (auto _ : state) {
    GslComposite gsl_way(pts);
    for (std::size_t k = 0; k < count; ++k) tau[k] = (gsl_way.*tau_at)(targets[k]);
    benchmark::DoNotOptimize(tau.data());
  }
  bench::report_per_sample(state, count);
  // qag's relative tolerance 1e-11, accumulated over the path (L / step = M - 1), and the root's 1e-12.
  bench::report_step_error(state, walk.table, tau, targets, 1e-11 * static_cast<double>(count - 1) + 1e-10);
}
void BM_BaselineGsl(benchmark::State& state) { gsl_baseline<&GslComposite::tau_at_newton>(state); }
void BM_BaselineGslBrent(benchmark::State& state) { gsl_baseline<&GslComposite::tau_at_brent>(state); }
BENCHMARK(BM_BaselineGsl)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BaselineGslBrent)->Arg(1000000)->Unit(benchmark::kMillisecond);

// ---- splinepace on the same terms: fit, table and placement inside the loop ---------------

void BM_SplinepaceWholeJob(benchmark::State& state) {
  const auto pts = bench::random_walk(kPoints);
  const auto count = static_cast<std::size_t>(state.range(0));
  std::vector<splinepace::Sample<2>> out(count);
  std::vector<double> tau(count), targets;
  for (auto _ : state) {
    const auto spline = splinepace::fit_cubic_spline<2>(pts, {});
    const splinepace::ArcLengthTable<2> table(spline);
    targets = splinepace::map_to_targets(splinepace::uniform_positions(count), table.path_length());
    splinepace::place_exact_sorted<2>(table, targets, out);
    benchmark::DoNotOptimize(out.data());
  }
  const bench::Walk walk(kPoints);
  for (std::size_t k = 0; k < count; ++k) tau[k] = out[k].tau;
  bench::report_per_sample(state, count);
  bench::report_step_error(state, walk.table, tau, targets, bench::exact_step_error_limit);
}
BENCHMARK(BM_SplinepaceWholeJob)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
