// Fitting a run's curve: the interpolant of the fit spec through the points, errors located.
#include "splinepace/job/path.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "names.hpp"
#include "splinepace/error.hpp"
#include "splinepace/interpolants.hpp"
#include "usage.hpp"

namespace splinepace::job {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

template <int D>
Vec<D> tangent(const std::vector<double>& v, const char* option) {
  if (v.size() != D) {
    std::string text;
    for (double x : v) text += (text.empty() ? "" : ",") + short_number(x);
    usage_error(std::string(option) + " '" + text + "': expected " + std::to_string(D) + " comma-separated numbers for " +
                std::to_string(D) + "D data");
  }
  Vec<D> out;
  for (std::size_t c = 0; c < D; ++c) out[c] = v[c];
  return out;
}

/// Adds the file and line of the offending point to a library error.
[[noreturn]] void rethrow_located(const Error& e, const PointData& data) {
  if (e.code() == ErrorCode::invalid_argument) throw e;
  throw Error(e.code(), (e.item() ? data.where(*e.item()) : data.source) + ": " + e.what(), e.item());
}

template <int D>
CubicSpline<D> fit_curve(const PointData& data, const FitSpec& f) {
  const std::vector<Vec<D>> pts = data.points<D>();
  const std::string curve = names::name_of(names::curves, f.curve);
  if (f.curve != Curve::natural) {
    // Other interpolants: open, or closed with --end periodic; no tangents. The additional
    // point is a run-out segment (with_run_out).
    if (f.end != EndCondition::natural && f.end != EndCondition::periodic)
      usage_error("--curve " + curve + " takes --end natural (open) or periodic (closed) only");
    if (!f.start_tangent.empty() || !f.end_tangent.empty()) usage_error("end tangents belong to --curve natural");
    if (f.extra != ExtraPoint::none && f.end == EndCondition::periodic)
      usage_error("--extra needs an open path (not --end periodic)");
    if (f.extra == ExtraPoint::last && f.curve == Curve::bezier)
      usage_error("--extra last takes the last point as the additional one; a Bézier path ends on a segment: use --extra reflect");
    if (f.param != Parameterization::chord) usage_error("--param belongs to --curve natural; Catmull-Rom uses --alpha");
  }
  const bool closed = f.end == EndCondition::periodic;
  try {
    switch (f.curve) {
      case Curve::catmull_rom: return with_run_out(fit_catmull_rom<D>(pts, f.alpha, closed), f.extra);
      case Curve::kochanek_bartels: {
        std::vector<Tcb> tcb;
        for (std::size_t i = 0; i < data.tension.size(); ++i) tcb.push_back({data.tension[i], data.continuity[i], data.bias[i]});
        return with_run_out(fit_kochanek_bartels<D>(pts, tcb, f.alpha, closed), f.extra);
      }
      case Curve::bezier:
        if (closed) usage_error("--curve bezier closes by itself when the path ends where it starts; leave out --end");
        return with_run_out(bezier_path<D>(bezier_segments<D>(pts)), f.extra);
      case Curve::natural: break;
    }
    FitOptions<D> opt;
    opt.parameterization = f.param;
    opt.end = f.end;
    opt.extra = f.extra;
    if (!f.start_tangent.empty()) opt.start_tangent = tangent<D>(f.start_tangent, "--start-tangent");
    if (!f.end_tangent.empty()) opt.end_tangent = tangent<D>(f.end_tangent, "--end-tangent");
    if (opt.end == EndCondition::clamped && (!opt.start_tangent || !opt.end_tangent))
      usage_error("--end clamped needs --start-tangent X,Y[,Z] and --end-tangent X,Y[,Z]");
    if (opt.end != EndCondition::clamped && (opt.start_tangent || opt.end_tangent))
      usage_error("--start-tangent and --end-tangent need --end clamped");
    return fit_cubic_spline<D>(pts, opt);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::invalid_argument) throw;
    rethrow_located(e, data);
  }
}

}  // namespace

Path::Path(const PointData& points, const FitSpec& fit, unsigned threads)
    : source_(points.source), point_count_(points.size()), fit_(fit) {
  if (points.dimension != 2 && points.dimension != 3)
    throw Error(ErrorCode::invalid_argument, points.source + ": points must have 2 or 3 coordinates");
  if (!(fit.alpha >= 0.0 && fit.alpha <= 1.0)) usage_error("--alpha " + short_number(fit.alpha) + " is outside [0, 1]");
  if (points.control_polygon) {
    if (fit.curve != Curve::natural && fit.curve != Curve::bezier)
      usage_error("SVG paths are Bézier curves: leave out --curve or use bezier");
    fit_.curve = Curve::bezier;
  }
  // The roll column at the knots: a closed curve's last knot is its first point again.
  const auto knot_roll = [&](std::size_t knots, bool closed) {
    std::vector<double> roll = points.roll;
    if (roll.empty()) return roll;
    if (points.dimension != 3) usage_error(points.source + ": a roll column is for 3D paths (a 2D path's frame is its heading)");
    if (fit_.curve == Curve::bezier) usage_error(points.source + ": a roll column needs points the curve passes through, not a Bézier control polygon");
    if (closed && roll.size() + 1 == knots) roll.push_back(roll.front());
    if (roll.size() != knots)
      usage_error(points.source + ": the roll column has " + std::to_string(roll.size()) + " values for the curve's " +
                  std::to_string(knots) + " knots (one per data point; an additional point has none)");
    for (std::size_t i = 0; i < roll.size(); ++i)
      if (!std::isfinite(roll[i])) usage_error(points.source + ": roll value " + std::to_string(i + 1) + " is not finite");
    return roll;
  };
  const auto t0 = Clock::now();
  if (points.dimension == 2) {
    (void)knot_roll(0, false);
    CubicSpline<2> s = fit_curve<2>(points, fit_);
    fit_ms_ = ms_since(t0);
    const auto t1 = Clock::now();
    d2_ = std::make_shared<const Fitted<2>>(std::move(s), threads);
    table_ms_ = ms_since(t1);
  } else {
    CubicSpline<3> s = fit_curve<3>(points, fit_);
    fit_ms_ = ms_since(t0);
    const auto t1 = Clock::now();
    std::vector<double> roll = knot_roll(s.path_segment_count() + 1, s.closed());
    d3_ = std::make_shared<const Fitted<3>>(std::move(s), threads, std::move(roll));
    table_ms_ = ms_since(t1);
  }
}

double Path::length() const {
  return visit([](const auto& f) { return f.table.path_length(); });
}

nlohmann::json Path::summary() const {
  return visit([&](const auto& f) {
    const auto& spline = f.spline;
    nlohmann::json j{{"input", source_},
                     {"dimension", dimension()},
                     {"points", point_count_},
                     {"segments", spline.path_segment_count()},
                     {"closed", spline.closed()},
                     {"curve", names::name_of(names::curves, fit_.curve)},
                     {"end", names::name_of(names::ends, fit_.end)},
                     {"tau_end", spline.path_end()}};
    if (fit_.curve == Curve::natural) j["param"] = names::name_of(names::params, fit_.param);
    j["extra"] = names::name_of(names::extras, fit_.extra);
    if (fit_.curve == Curve::catmull_rom || fit_.curve == Curve::kochanek_bartels) j["alpha"] = fit_.alpha;
    // 1-based, as the segments are numbered everywhere else.
    std::vector<std::size_t> unresolved;
    for (const std::size_t i : f.table.unresolved_segments()) unresolved.push_back(i + 1);
    j["arc_length"] = {{"panels", f.table.panel_count()}, {"unresolved_segments", unresolved}};
    return j;
  });
}

}  // namespace splinepace::job
