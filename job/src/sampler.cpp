// One path's samples block by block: the exact, fast and paper methods behind one interface.
#include "sampler.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "names.hpp"
#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/job/run.hpp"
#include "usage.hpp"

namespace splinepace::job {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

template <int D>
Vec<D> unit_tangent(const CubicSpline<D>& spline, const Sample<D>& s) {
  const Vec<D> d = spline.derivative(s.segment, s.t, 1);
  const double n = norm(d);
  return n > 0.0 ? d / n : Vec<D>{};
}

/// Speed and acceleration at sample k from the travelled distances by differences: central
/// inside, one-sided (second order for the speed, the neighbour's for the acceleration) at
/// the ends. `dist(k)` is the distance travelled at sample k (0-based).
template <class Dist>
std::pair<double, double> differenced(Dist dist, std::size_t k, std::size_t count, double dt) {
  if (count == 2) return {(dist(1) - dist(0)) / dt, 0.0};
  const std::size_t c = std::clamp<std::size_t>(k, 1, count - 2);
  const double accel = (dist(c + 1) - 2.0 * dist(c) + dist(c - 1)) / (dt * dt);
  double speed;
  if (k == 0) speed = (-3.0 * dist(0) + 4.0 * dist(1) - dist(2)) / (2.0 * dt);
  else if (k + 1 == count) speed = (3.0 * dist(k) - 4.0 * dist(k - 1) + dist(k - 2)) / (2.0 * dt);
  else speed = (dist(k + 1) - dist(k - 1)) / (2.0 * dt);
  return {speed, accel};
}

/// The same where the samples' times are uneven (--spacing: the last interval is shorter):
/// `time(k)` is sample k's time. Second order throughout (three-point formulas).
template <class Dist, class Time>
std::pair<double, double> differenced_uneven(Dist dist, Time time, std::size_t k, std::size_t count) {
  if (count == 2) return {(dist(1) - dist(0)) / (time(1) - time(0)), 0.0};
  const std::size_t c = std::clamp<std::size_t>(k, 1, count - 2);
  const double h1 = time(c) - time(c - 1), h2 = time(c + 1) - time(c);
  const double slope1 = (dist(c) - dist(c - 1)) / h1, slope2 = (dist(c + 1) - dist(c)) / h2;
  const double accel = 2.0 * (slope2 - slope1) / (h1 + h2);
  // The derivative of the parabola through samples c - 1, c, c + 1, at sample k.
  const double at = time(k) - time(c);
  return {(slope1 * h2 + slope2 * h1) / (h1 + h2) + accel * at, accel};
}

}  // namespace

void ChunkColumns::reserve(const ColumnSet& set, std::size_t rows) {
  ptr_ = {};
  for (const Column c : set.all()) {
    LargeVector<double>& v = store_[static_cast<std::size_t>(c)];
    if (v.size() < rows) v.resize(rows);
    ptr_[static_cast<std::size_t>(c)] = v.data();
  }
}

template <int D>
void ChunkColumns::set(std::size_t i, std::size_t k, const Sample<D>& s, const Extras<D>& x, std::size_t path) {
  bool finite = true;
  const auto put = [&](Column c, double v) {
    if (double* p = ptr_[static_cast<std::size_t>(c)]) {
      p[i] = v + 0.0;
      finite = finite && std::isfinite(v);
    }
  };
  put(Column::k, static_cast<double>(k));
  put(Column::segment, static_cast<double>(s.segment + 1));
  put(Column::t, s.t);
  put(Column::tau, s.tau);
  put(Column::x, s.point[0]);
  put(Column::y, s.point[1]);
  if constexpr (D == 3) put(Column::z, s.point[2]);
  put(Column::s, s.s);
  put(Column::L, s.target);
  put(Column::lap, static_cast<double>(x.lap));
  put(Column::time, x.time);
  put(Column::speed, x.speed);
  put(Column::accel, x.accel);
  put(Column::vx, x.velocity[0]);
  put(Column::vy, x.velocity[1]);
  if constexpr (D == 3) put(Column::vz, x.velocity[2]);
  put(Column::a_normal, x.a_normal);
  put(Column::v_limit, x.v_limit);
  if constexpr (D == 3) {
    put(Column::qw, x.q.w);
    put(Column::qx, x.q.x);
    put(Column::qy, x.q.y);
    put(Column::qz, x.q.z);
    for (std::size_t c = 0; c < 3; ++c) {
      put(static_cast<Column>(static_cast<std::size_t>(Column::tx) + c), x.frame_tangent[c]);
      put(static_cast<Column>(static_cast<std::size_t>(Column::ux) + c), x.frame_up[c]);
    }
  } else {
    put(Column::heading, x.heading);
  }
  put(Column::path, static_cast<double>(path));
  if (!finite)
    for (std::size_t c = 0; c < column_count; ++c)
      if (ptr_[c] && !std::isfinite(ptr_[c][i]))
        throw Error(ErrorCode::computation_failed, "sample " + std::to_string(k) + ": " +
                                                       std::string(column_name(static_cast<Column>(c))) +
                                                       " is not finite");
}

SampleChunk ChunkColumns::chunk(std::size_t first, std::size_t size) const {
  SampleChunk c{first, size, {}};
  for (std::size_t i = 0; i < column_count; ++i) c.data[i] = ptr_[i];
  return c;
}

template <int D>
void Scratch<D>::reserve(std::size_t n) {
  if (targets.size() >= n) return;
  at.resize(n);
  targets.resize(n);
  samples.resize(n);
}

// ---- the exact and fast methods --------------------------------------------------------------

namespace {

/// The limits rule's profile on the path (none for the other rules).
template <int D>
std::optional<TimeOptimalProfile<D>> limits_profile(const SampleSpec& spec, const Fitted<D>& f) {
  const auto* r = std::get_if<LimitsRule>(&spec.rule);
  if (!r) return std::nullopt;
  if (spec.laps > 1 && !f.spline.closed()) usage_error("--laps needs a closed path (--end periodic)");
  return TimeOptimalProfile<D>(f.table, r->limits, spec.laps);
}

/// The limits rule's count and time axis from its profile: --fps F or --count M over T.
template <int D>
Timing limits_timing(const SampleSpec& spec, const Timing& given, const std::optional<TimeOptimalProfile<D>>& profile) {
  if (!profile) return given;
  Timing t;
  const double T = profile->duration();
  t.duration = T;
  if (spec.count) {
    t.count = *spec.count;
    t.fps = static_cast<double>(t.count - 1) / T;
  } else {
    t.count = fps_sample_count(T, *spec.fps);
    t.fps = *spec.fps;
    t.fps_grid = true;
  }
  return t;
}

}  // namespace

template <int D>
WalkSampler<D>::WalkSampler(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<D>& f)
    : spec_(spec),
      profile_(limits_profile(spec, f)),
      timing_(limits_timing(spec, timing, profile_)),
      f_(f),
      laps_(spec.laps),
      length_(f.table.path_length()),
      travelled_(length_ * static_cast<double>(spec.laps)),
      step_(length_ / static_cast<double>(timing.count - 1)),
      stream_(std::holds_alternative<UniformRule>(spec.rule)),
      fast_(spec.method.method == Method::fast),
      verify_(spec.method.verify),
      closed_(f.spline.closed()) {
  if (laps_ > 1 && !closed_) usage_error("--laps needs a closed path (--end periodic)");
  const auto t0 = Clock::now();
  if (profile_) motion_ = limits_motion(*profile_, timing_);
  else if (!stream_) motion_ = build_motion(spec, plan, timing, f);
  for (std::size_t k = 0; k < motion_.size(); ++k)  // off-path targets fail before any output
    (void)locate_target(motion_.fraction[k], k, count(), laps_, length_, closed_);
  rule_ms_ = ms_since(t0);
  if (fast_) {
    const auto tb = Clock::now();
    inverse_.emplace(f.table, spec.method.tolerance * step_);
    fast_build_ms_ = ms_since(tb);
  }
  const FrameSpec& frame = spec.frame;
  if (!frame.mode) return;
  const auto tf = Clock::now();
  if (!f.knot_roll.empty() && !frame.roll_expr.empty())
    usage_error("--roll-expr and the input's roll column are two rolls: give one");
  if constexpr (D == 2) {
    const char* three_d = frame.vectors                      ? "--frame-vectors"
                          : !frame.roll_expr.empty()          ? "--roll-expr"
                          : frame.up && frame.mode == FrameMode::rmf ? "--up"
                          : spec.frame.forward_axis != Vec3{{1.0, 0.0, 0.0}} || spec.frame.up_axis != Vec3{{0.0, 0.0, 1.0}}
                              ? "--axes"
                              : nullptr;
    if (three_d) usage_error(std::string(three_d) + " is for 3D paths; a 2D path's frame is its heading");
    heading_.emplace(f.spline);
  } else {
    frames_.emplace(f.table, FrameOptions{*frame.mode, frame.up, frame.closed_twist});
    if (!frame.roll_expr.empty()) {  // a bad expression fails before any output
      Scratch<D> check;
      Extras<D> x;
      add_frame(check, Sample<D>{0, 0.0, 0.0, f.spline.points()[0], 0.0, 0.0}, 0.0, x);
    }
  }
  frames_ms_ = ms_since(tf);
}

template <int D>
void WalkSampler<D>::add_frame(Scratch<D>& sc, const Sample<D>& s, double within, Extras<D>& x) const {
  const SegmentParam at{s.segment, s.t};
  if constexpr (D == 2) {
    x.heading = heading_->at(at);
  } else {
    double roll = 0.0;
    if (const std::vector<double>& knot = f_.knot_roll; !knot.empty()) {
      // The roll column, linear in arc length between the knots.
      const auto lengths = f_.table.knot_lengths();
      const std::size_t i = s.segment;
      const double s0 = lengths[i], s1 = lengths[i + 1], w = s1 > s0 ? std::clamp((within - s0) / (s1 - s0), 0.0, 1.0) : 0.0;
      roll = (knot[i] + w * (knot[i + 1] - knot[i])) * (3.14159265358979323846 / 180.0);
    }
    if (!spec_.frame.roll_expr.empty()) {
      if (!sc.roll) sc.roll.emplace(spec_.frame.roll_expr);
      const double degrees = (*sc.roll)(path_point(f_.table, at));
      if (!std::isfinite(degrees))
        throw Error(ErrorCode::bad_rule_input, "--roll-expr is not finite at arc length " + std::to_string(within));
      roll = degrees * (3.14159265358979323846 / 180.0);
    }
    const FrameSpec& frame = spec_.frame;
    x.q = frames_->quaternion_at(at, within, frame.forward_axis, frame.up_axis, roll);
    if (frame.vectors) {
      const Frame f = frames_->at(at, within, roll);
      x.frame_tangent = f.tangent;
      x.frame_up = f.up;
    }
  }
}

template <int D>
double WalkSampler<D>::fraction(std::size_t k) const {  // 0-based
  if (!stream_) return motion_.fraction[k];
  if (k + 1 == count()) return 1.0;
  return timing_.spacing > 0.0 ? static_cast<double>(k) * timing_.spacing / travelled_
                               : static_cast<double>(k) / static_cast<double>(count() - 1);
}

// The extras of sample k (1-based) at `p`; laps and a start before P_1 shift s and L to the
// distance travelled.
template <int D>
void WalkSampler<D>::add_extras(std::size_t k, const Placement& p, Sample<D>& s, Extras<D>& x) const {
  x.lap = p.lap;
  if (p.travelled != p.within) {
    s.s += p.travelled - p.within;
    s.target = p.travelled;
  }
  if (!timing_.duration) return;
  const double duration = *timing_.duration, count_1 = static_cast<double>(count() - 1);
  x.time = !motion_.time.empty()  ? motion_.time[k - 1]
           : timing_.spacing > 0.0 ? duration * fraction(k - 1)
                                   : duration * (static_cast<double>(k - 1) / count_1);
  if (stream_) {
    x.speed = travelled_ / duration;
    x.accel = 0.0;
  } else if (motion_.has_rates()) {
    x.speed = travelled_ * motion_.rate[k - 1] / duration;
    x.accel = travelled_ * motion_.rate2[k - 1] / (duration * duration);
  } else {
    const auto dist = [&](std::size_t j) { return fraction(j) * travelled_; };
    std::tie(x.speed, x.accel) = differenced(dist, k - 1, count(), duration / count_1);
  }
  x.velocity = unit_tangent(f_.spline, s) * x.speed;
  const SegmentParam at{s.segment, s.t};
  x.a_normal = x.speed * x.speed * curvature(f_.spline, at);
  if (const auto* limits = std::get_if<LimitsRule>(&spec_.rule)) x.v_limit = speed_limit(f_.spline, at, limits->limits);
}

namespace {

/// The largest |s - L| of the samples, in four running maxima: one chain of dependent maxima
/// costs a few cycles a sample, and a maximum of doubles does not vectorize (NaN's order).
template <int D>
double largest_deviation(std::span<const Sample<D>> s) {
  std::array<double, 4> w{};
  std::size_t j = 0;
  for (; j + 4 <= s.size(); j += 4)
    for (std::size_t i = 0; i < 4; ++i) w[i] = std::max(w[i], std::fabs(s[j + i].s - s[j + i].target));
  for (; j < s.size(); ++j) w[0] = std::max(w[0], std::fabs(s[j].s - s[j].target));
  return std::max(std::max(w[0], w[1]), std::max(w[2], w[3]));
}

}  // namespace

// One block: locate the targets, place them in one batch when they do not decrease (one at a
// time otherwise), each block with a fresh march, then add the extras.
template <int D>
double WalkSampler<D>::fill(Scratch<D>& sc, std::size_t first, std::size_t n, ChunkColumns* columns,
                            std::size_t offset, std::size_t path) const {
  double worst = 0.0;
  for (std::size_t done = 0; done < n; done += scratch_samples)
    worst = std::max(worst, fill_run(sc, first + done, std::min(scratch_samples, n - done), columns, offset + done, path));
  return worst;
}

template <int D>
double WalkSampler<D>::fill_run(Scratch<D>& sc, std::size_t first, std::size_t n, ChunkColumns* columns,
                                std::size_t offset, std::size_t path) const {
  sc.reserve(n);
  const std::size_t m = count();
  double* targets = sc.targets.data();
  bool sorted = true;
  if (!closed_ && stream_) {
    // Constant speed on an open path: in order and on the path by construction (loops that
    // vectorize; the last sample is the path's end exactly). Indices as 32-bit integers, which
    // every x86-64 converts in vectors (counts are at most 10^9).
    const double last = static_cast<double>(m - 1), spacing = timing_.spacing, length = length_;
    const auto k0 = static_cast<std::int32_t>(first);
    if (spacing > 0.0)
      for (std::int32_t j = 0; j < static_cast<std::int32_t>(n); ++j) targets[j] = static_cast<double>(k0 + j) * spacing;
    else
      for (std::int32_t j = 0; j < static_cast<std::int32_t>(n); ++j)
        targets[j] = static_cast<double>(k0 + j) / last * length;
    if (first + n == m) targets[n - 1] = length;
  } else if (!closed_) {
    // An open path: the fractions were checked before any output; one a few ulps past an end
    // is the end.
    const double* q = motion_.fraction.data() + first;
    for (std::size_t j = 0; j < n; ++j) targets[j] = std::clamp(q[j], 0.0, 1.0) * length_;
    sorted = std::is_sorted(targets, targets + n);
  } else {
    for (std::size_t j = 0; j < n; ++j) {
      sc.at[j] = locate_target(fraction(first + j), first + j, m, laps_, length_, true);
      targets[j] = sc.at[j].within;
    }
    sorted = std::is_sorted(targets, targets + n);
  }
  const std::span<const double> in(targets, n);
  const std::span<Sample<D>> out(sc.samples.data(), n);
  const ArcLengthTable<D>& table = f_.table;
  if (fast_) {
    if (sorted) {
      inverse_->place_sorted(in, out);
    } else {
      FastPlacer<D> placer(*inverse_);
      for (std::size_t j = 0; j < n; ++j) out[j] = placer.place(in[j]);
    }
    // The fast method's s is the target, within its estimated bound; --verify measures it.
    if (verify_)
      for (std::size_t j = 0; j < n; ++j) out[j].s = table.length_at(SegmentParam{out[j].segment, out[j].t});
  } else if (sorted) {
    place_exact_sorted<D>(table, in, out);
  } else {
    ExactPlacer<D> placer(table);
    for (std::size_t j = 0; j < n; ++j) out[j] = placer.place(in[j]);
  }
  // (the fast method's s is the target unless verified)
  const double worst = !fast_ || verify_ ? largest_deviation<D>(out) : 0.0;
  if (columns)
    for (std::size_t j = 0; j < n; ++j) {
      Extras<D> x;
      const Placement p = closed_ ? sc.at[j] : Placement{out[j].target, out[j].target, 1};
      if (spec_.frame.mode) add_frame(sc, out[j], p.within, x);
      add_extras(first + j + 1, p, out[j], x);
      columns->set(offset + j, first + j + 1, out[j], x, path);
    }
  return worst;
}

namespace {

/// Says so when the arc-length table could not resolve some segment to its accuracy (the
/// refinement stopped at its cap): every error the summary reports rests on the table.
template <int D>
std::optional<std::string> table_warning(const ArcLengthTable<D>& table) {
  const auto unresolved = table.unresolved_segments();
  if (unresolved.empty()) return std::nullopt;
  return "the arc length of " + std::to_string(unresolved.size()) +
         (unresolved.size() == 1 ? " segment" : " segments") + " (the first, segment " +
         std::to_string(unresolved.front() + 1) +
         ") did not settle before the refinement's cap: their lengths, and the samples on them, may be less "
         "accurate than 1e-14 of the segment; see arc_length.unresolved_segments";
}

}  // namespace

template <int D>
SamplerReport WalkSampler<D>::report(double measured) const {
  // Without --verify the fast method's own error is its estimated bound.
  return {fast_ && !verify_ ? inverse_->error_bound() : measured, step_, table_warning(f_.table)};
}

template <int D>
void WalkSampler<D>::summarize(nlohmann::json& j, double measured) const {
  j["method"] = method_name(spec_.method.method);
  if (fast_)
    j["fast"] = {{"tolerance_rel_step", spec_.method.tolerance},
                 {"verified", verify_},
                 {"estimated_error_bound", inverse_->error_bound()},
                 {"estimated_error_bound_rel_step", inverse_->error_bound() / step_},
                 {"pieces", inverse_->piece_count()},
                 {"build_ms", fast_build_ms_}};
  if (profile_) {
    const TimeOptimalProfile<D>& p = *profile_;
    const auto peaks = p.peaks();
    const auto peak = [](const LimitPeak& k) { return nlohmann::json{{"value", k.value}, {"s", k.s}}; };
    nlohmann::json axis_v = nlohmann::json::array(), axis_a = nlohmann::json::array(), switches = nlohmann::json::array();
    for (const LimitPeak& k : peaks.axis_v) axis_v.push_back(peak(k));
    for (const LimitPeak& k : peaks.axis_a) axis_a.push_back(peak(k));
    for (const SwitchPoint& w : p.switch_points()) {
      nlohmann::json e{{"s", w.s}, {"limit", limit_name(w.limit)}};
      if (w.axis >= 0) e["axis"] = w.axis + 1;
      switches.push_back(e);
    }
    const double T = p.duration(), free = p.free_duration();
    nlohmann::json l{{"traversal_time", T},
                     {"optimum_lower_bound", p.lower_bound()},
                     {"optimality_gap_rel", (free - p.lower_bound()) / free},
                     {"intervals", p.interval_count()},
                     {"pieces", p.pieces().size()},
                     {"peaks", {{"speed", peak(peaks.speed)}, {"accel", peak(peaks.accel)}, {"a_normal", peak(peaks.a_normal)}}},
                     {"switch_points", switches}};
    if (std::get<LimitsRule>(spec_.rule).limits.j_max) {
      // The jerk-limited motion: the J-free optimum beside it, and how far from it.
      l["free_traversal_time"] = free;
      l["jerk_excess_rel"] = (T - free) / free;
      l["jerk_window"] = p.jerk_window();
      l["peaks"]["jerk"] = peak(peaks.jerk);
    }
    if (!axis_v.empty()) l["peaks"]["axis_v"] = axis_v;
    if (!axis_a.empty()) l["peaks"]["axis_a"] = axis_a;
    if (timing_.fps_grid && count() >= 2) l["last_interval"] = T - motion_.time[count() - 2];
    j["limits"] = l;
  }
  j["count"] = count();
  j["length"] = length_;
  if (laps_ > 1) j["laps"] = laps_;
  j["time"] = time_summary(spec_, timing_);
  const SamplerReport r = report(measured);
  j["max_abs_s_error"] = r.max_abs_s_error;
  j["max_rel_step_error"] = r.max_abs_s_error / step_;
  if (r.warning) j["warnings"] = {*r.warning};
  if (const FrameSpec& frame = spec_.frame; frame.mode) {
    const auto axis = [](const Vec3& v) {
      std::string name = v[0] + v[1] + v[2] < 0.0 ? "-" : "";
      return name + (v[0] != 0.0 ? "x" : v[1] != 0.0 ? "y" : "z");
    };
    nlohmann::json fj{{"mode", *frame.mode == FrameMode::rmf ? "rmf" : *frame.mode == FrameMode::frenet ? "frenet" : "up"},
                      {"build_ms", frames_ms_}};
    if (frames_) {
      const FrameReport& rep = frames_->report();
      if (frame.up) fj["up"] = {(*frame.up)[0], (*frame.up)[1], (*frame.up)[2]};
      fj["axes"] = axis(frame.forward_axis) + ":forward," + axis(frame.up_axis) + ":up";
      fj["grid_steps"] = rep.grid_steps;
      fj["estimated_error_rad"] = rep.estimated_error;
      if (rep.seam_angle) {
        fj["seam_angle_deg"] = *rep.seam_angle * (180.0 / 3.14159265358979323846);
        fj["closed_twist"] = names::name_of(names::closed_twists, frame.closed_twist);
      }
      if (*frame.mode == FrameMode::up) fj["up_transport_stretches"] = rep.up_transport_stretches;
      if (*frame.mode == FrameMode::frenet) {
        fj["frenet_undefined_stretches"] = rep.frenet_undefined_stretches;
        fj["frenet_flips"] = rep.frenet_flips;
      }
      if (!frame.roll_expr.empty()) fj["roll_expr"] = frame.roll_expr;
    } else {
      fj["columns"] = "heading";
    }
    j["frame"] = fj;
  }
}

// ---- the paper's method ----------------------------------------------------------------------

PaperSampler::PaperSampler(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<2>& f)
    : spec_(spec), timing_(timing), f_(f) {
  if (spec.laps > 1) usage_error("--laps needs --method exact (the paper's method runs once from P_1 to P_n)");
  const auto t0 = Clock::now();
  motion_ = build_motion(spec, plan, timing, f);
  if (!motion_.forward_over_path())
    throw Error(ErrorCode::bad_rule_input, std::string("the paper's method needs positions that never decrease and run "
                                                       "from P_1 to P_n; this ") +
                                               rule_name(spec.rule) +
                                               " rule goes backwards or does not start at 0 and end at 1 (use --method exact)");
  result_ = place_paper(f.table, motion_.fraction, spec.method.paper);
  place_ms_ = ms_since(t0);
  // The accuracy is measured against the exact realization of the same positions u (for the
  // curvature rule, those of the chosen axis: the placement error, not the rule's).
  accuracy_ = paper_accuracy(f.table, motion_.fraction, result_);
}

double PaperSampler::fill(Scratch<2>&, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset,
                          std::size_t path) const {
  if (!columns) return 0.0;
  const std::size_t m = count();
  const std::vector<double>& u = motion_.fraction;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = first + i;  // 0-based
    const Sample<2>& s = result_.samples[k];
    Extras<2> x;
    if (timing_.duration) {
      const double duration = *timing_.duration;
      const auto s_of = [&](std::size_t q) { return result_.samples[q].s; };
      if (timing_.spacing > 0.0) {
        const auto time_of = [&](std::size_t q) { return duration * u[q]; };
        x.time = time_of(k);
        std::tie(x.speed, x.accel) = differenced_uneven(s_of, time_of, k, m);
      } else {
        x.time = duration * (static_cast<double>(k) / static_cast<double>(m - 1));
        std::tie(x.speed, x.accel) = differenced(s_of, k, m, duration / static_cast<double>(m - 1));
      }
      x.velocity = unit_tangent(f_.spline, s) * x.speed;
      x.a_normal = x.speed * x.speed * curvature(f_.spline, SegmentParam{s.segment, s.t});
    }
    columns->set(offset + i, k + 1, s, x, path);
  }
  return 0.0;
}

SamplerReport PaperSampler::report(double) const {
  // The walk may run past P_n (the paper extrapolates the last cubic); past more than a
  // segment's length the end correction moves the samples far: say so.
  const CubicSpline<2>& spline = f_.spline;
  const ArcLengthTable<2>& table = f_.table;
  const std::size_t n = spline.path_segment_count();
  const double segment = table.segment_length(n < spline.segments().size() ? n : n - 1);
  const double overrun = result_.raw_end_overshoot * table.path_length();
  SamplerReport r{0.0, table.path_length() / static_cast<double>(count() - 1), table_warning(table)};
  if (overrun > segment) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the paper's method ran past P_n by %.3g %% of the path length (%.3g times the last segment) "
                  "before its end correction took the samples back; see paper.max_rel_spacing_error",
                  100.0 * result_.raw_end_overshoot, overrun / segment);
    r.warning = r.warning ? *r.warning + "; and " + text : std::string(text);
  }
  return r;
}

void PaperSampler::summarize(nlohmann::json& j, double measured) const {
  const PaperOptions& opt = spec_.method.paper;
  const PaperResult& res = result_;
  j["method"] = "paper";
  j["count"] = count();
  j["length"] = f_.table.path_length();
  j["time"] = time_summary(spec_, timing_, "central differences of the paper method's s");
  j["paper"] = {{"m1", opt.m1},
                {"length_axis", names::name_of(names::lengths, opt.length)},
                {"carry", names::name_of(names::carries, opt.carry)},
                {"correction", names::name_of(names::corrections, opt.correction)},
                {"grad", names::name_of(names::gradients, opt.gradient)},
                {"total_length_used", res.total_length},
                {"raw_end_tau", res.raw_end_tau},
                {"raw_end_overshoot", res.raw_end_overshoot},
                {"max_rel_spacing_error", accuracy_.max_rel_spacing_error},
                {"rms_rel_spacing_error", accuracy_.rms_rel_spacing_error},
                {"max_distance_to_exact", accuracy_.max_distance_to_exact},
                {"stats",
                 {{"steps", res.stats.steps},
                  {"carries", res.stats.carries},
                  {"x_steps", res.stats.x_steps},
                  {"y_steps", res.stats.y_steps},
                  {"fallbacks", res.stats.fallbacks},
                  {"extrapolated", res.stats.extrapolated},
                  {"on_data_point", res.stats.on_data_point}}}};
  if (const SamplerReport r = report(measured); r.warning) j["warnings"] = {*r.warning};
}

template void ChunkColumns::set<2>(std::size_t, std::size_t, const Sample<2>&, const Extras<2>&, std::size_t);
template void ChunkColumns::set<3>(std::size_t, std::size_t, const Sample<3>&, const Extras<3>&, std::size_t);
template struct Scratch<2>;
template struct Scratch<3>;
template class WalkSampler<2>;
template class WalkSampler<3>;

}  // namespace splinepace::job
