// Planning a run: the rule's inputs checked once, the count and time axis, the motion.
#include "plan.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "names.hpp"
#include "splinepace/curvature_rule.hpp"
#include "splinepace/error.hpp"
#include "splinepace/job/run.hpp"
#include "splinepace/rules.hpp"
#include "usage.hpp"

namespace splinepace::job {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// The positions of a rule file, its errors naming the line.
std::vector<double> file_positions(const NumberColumn& f, bool by_increments) {
  std::vector<double> u;
  try {
    u = by_increments ? increments_positions(f.values) : f.values;
    check_relative_positions(u);
  } catch (const Error& e) {
    if (!e.item()) throw Error(e.code(), f.source + ": " + e.what());
    // Increment i gives position i + 1: a position error is on the line of the increment before.
    const bool on_position = std::string_view(e.what()).find("relative position") != std::string_view::npos;
    const std::size_t at = by_increments && on_position ? *e.item() - 1 : *e.item();
    throw Error(e.code(), f.where(at) + ": " + e.what(), e.item());
  }
  if (u.size() > max_sample_count) usage_error(f.source + ": too many samples (at most 10^9)");
  return u;
}

}  // namespace

const NumberColumn* rule_file(const Rule& rule) {
  if (const auto* r = std::get_if<IncrementsRule>(&rule)) return r->values ? &*r->values : nullptr;
  if (const auto* r = std::get_if<PositionsRule>(&rule)) return &r->values;
  return nullptr;
}

Plan make_plan(const SampleSpec& spec) {
  const auto positive = [](const std::optional<double>& v) { return !v || (*v > 0.0 && std::isfinite(*v)); };
  if (!positive(spec.duration)) usage_error("--duration must be a positive number of seconds");
  if (!positive(spec.fps)) usage_error("--fps must be a positive number of frames per second");
  if (spec.laps < 1) usage_error("--laps must be at least 1");
  if (spec.threads > 256) usage_error("--threads " + std::to_string(spec.threads) + " is outside [0, 256]");
  const MethodSpec& m = spec.method;
  if (!(m.tolerance >= 1e-15 && m.tolerance <= 1.0))
    usage_error("--tolerance " + short_number(m.tolerance) + " is outside [1e-15, 1]");
  if (m.paper.m1 < 1 || m.paper.m1 > 1000000) usage_error("--m1 " + std::to_string(m.paper.m1) + " is outside [1, 1000000]");
  if (!(spec.fit.alpha >= 0.0 && spec.fit.alpha <= 1.0))
    usage_error("--alpha " + short_number(spec.fit.alpha) + " is outside [0, 1]");
  if (spec.count) check_sample_count(*spec.count);

  Plan plan;
  plan.file = rule_file(spec.rule);
  if (plan.file) plan.relative = file_positions(*plan.file, std::holds_alternative<IncrementsRule>(spec.rule));
  if (spec.spacing) {
    if (!(*spec.spacing > 0.0)) usage_error("--spacing " + short_number(*spec.spacing) + " must be a positive length");
    if (!std::holds_alternative<UniformRule>(spec.rule))
      usage_error(std::string("--spacing is the constant-speed rule's spacing: it takes no --rule ") + rule_name(spec.rule));
    if (spec.count) usage_error("give --count or --spacing, not both");
    if (spec.duration && spec.fps)
      usage_error("--spacing with a time axis takes --fps (the speed is spacing x fps) or --duration, not both");
    return plan;  // the count and the time axis come with the path (timing_on)
  }
  if (spec.spacing_fit) usage_error("--spacing-fit adjusts --spacing: give --spacing D");
  if (std::holds_alternative<LimitsRule>(spec.rule)) {
    if (spec.duration)
      usage_error("--duration is what the limits rule finds (the traversal time): give --fps F or --count M");
    if (!spec.fps == !spec.count)
      usage_error("--rule limits takes one of --fps F (a sample every 1/F s, the last at the end) and --count M "
                  "(evenly over the traversal time)");
    if (spec.fps && !(*spec.fps > 0.0)) usage_error("--fps " + short_number(*spec.fps) + " must be > 0");
    if (spec.method.method == Method::paper) usage_error("--rule limits is placed by --method exact or fast");
    return plan;  // the count and the time axis come with the path's profile (the sampler)
  }
  Timing& t = plan.timing;
  t.count = sample_count(spec);
  if (spec.duration) t.duration = *spec.duration;
  else if (spec.fps) t.duration = static_cast<double>(t.count - 1) / *spec.fps;
  if (t.duration) t.fps = static_cast<double>(t.count - 1) / *t.duration;

  if (const auto* r = std::get_if<IncrementsRule>(&spec.rule)) {
    if (r->values.has_value() == !r->expression.empty())
      usage_error("--rule increments needs one of --increments FILE and --increments-expr EXPR");
    if (!r->values) plan.relative = increments_positions(expr::increments_from_expression(r->expression, t.count));
  }
  if (const auto* r = std::get_if<AccelRule>(&spec.rule)) (void)accel_motion(2, r->v0, r->v1);  // checks v0, v1 now
  if (const auto* r = std::get_if<EaseRule>(&spec.rule)) plan.easing = Easing::parse(r->easing);
  if (const auto* r = std::get_if<SpeedRule>(&spec.rule)) {
    if (r->expression.empty() == !r->function) usage_error("--rule speed needs --speed-expr EXPR");
    if (!r->function) plan.speed.emplace(r->expression, r->features);
  }
  if (const auto* r = std::get_if<CurvatureRule>(&spec.rule))
    if (!(r->options.floor >= 0.0 && std::isfinite(r->options.floor)))
      usage_error("--floor " + short_number(r->options.floor) + " must be finite and >= 0");
  return plan;
}

/// The rule's motion on the fitted path.
template <int D>
Motion build_motion(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<D>& f) {
  const std::size_t m = timing.count;
  return std::visit(
      [&](const auto& r) -> Motion {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, LimitsRule>) {
          throw Error(ErrorCode::invalid_argument, "the limits rule's motion comes from its profile (the sampler)");
        } else if constexpr (std::is_same_v<R, UniformRule>) {
          if (timing.spacing <= 0.0) return uniform_motion(m);
          // --spacing: the samples' places as fractions of the path, at constant speed.
          Motion spaced;
          const double length = f.table.path_length() * static_cast<double>(spec.laps);
          for (std::size_t k = 0; k + 1 < m; ++k) spaced.fraction.push_back(static_cast<double>(k) * timing.spacing / length);
          spaced.fraction.push_back(1.0);
          spaced.rate.assign(m, 1.0);
          spaced.rate2.assign(m, 0.0);
          return spaced;
        } else if constexpr (std::is_same_v<R, AccelRule>) {
          return accel_motion(m, r.v0, r.v1);
        } else if constexpr (std::is_same_v<R, EaseRule>) {
          return ease_motion(m, *plan.easing, timing.duration.has_value());
        } else if constexpr (std::is_same_v<R, SpeedRule>) {
          if (r.function)
            return speed_motion<D>(f.table, m, [&r](const PathPoint<D>& p) {
              return r.function(SpeedPoint{p.s_fraction, p.s, p.K, p.kappa, p.point[0], p.point[1],
                                           D == 3 ? p.point[D - 1] : 0.0});
            });
          const expr::SpeedExpression& v = *plan.speed;
          return speed_motion<D>(f.table, m, [&v](const PathPoint<D>& p) { return v(p); });
        } else if constexpr (std::is_same_v<R, CurvatureRule>) {
          // The paper's length axis by default for the paper's method, the exact one otherwise.
          const bool polyline = r.polyline_axis.value_or(spec.method.method == Method::paper);
          return motion_from_positions(polyline
                                           ? curvature_positions_polyline(f.spline, spec.method.paper.m1, m, r.options)
                                           : curvature_positions_exact(f.table, m, r.options));
        } else {
          return motion_from_positions(plan.relative);
        }
      },
      spec.rule);
}

nlohmann::json rule_summary(const SampleSpec& spec, const Plan& plan) {
  nlohmann::json j{{"name", rule_name(spec.rule)}, {"defined_in", defined_in_time(spec.rule) ? "time" : "positions"}};
  if (const auto* r = std::get_if<AccelRule>(&spec.rule)) j["v0"] = r->v0, j["v1"] = r->v1;
  if (plan.easing) j["ease"] = plan.easing->text();
  if (const auto* r = std::get_if<SpeedRule>(&spec.rule)) {
    if (r->function) j["speed_function"] = true;
    else j["speed_expr"] = r->expression;
    if (r->features) j["features"] = r->features->source;
  }
  if (const auto* r = std::get_if<IncrementsRule>(&spec.rule))
    if (!r->expression.empty()) j["increments_expr"] = r->expression;
  if (const auto* r = std::get_if<CurvatureRule>(&spec.rule)) {
    j["measure"] = names::name_of(names::quantities, r->options.quantity);
    j["against"] = names::name_of(names::measures, r->options.measure);
    j["floor"] = r->options.floor;
    j["axis"] = r->polyline_axis.value_or(spec.method.method == Method::paper) ? "polyline" : "exact";
  }
  if (const auto* r = std::get_if<LimitsRule>(&spec.rule)) {
    const MachineLimits& m = r->limits;
    j["v_max"] = m.v_max;
    if (m.a_max) j["a_max"] = *m.a_max;
    if (m.a_normal) j["a_normal"] = *m.a_normal;
    if (m.j_max) j["j_max"] = *m.j_max;
    if (!m.axis_v_max.empty()) j["axis_v_max"] = m.axis_v_max;
    if (!m.axis_a_max.empty()) j["axis_a_max"] = m.axis_a_max;
    j["v_start"] = m.v_start;
    j["v_end"] = m.v_end;
  }
  if (plan.file) j["file"] = plan.file->source;
  return j;
}

ColumnSet run_columns(const SampleSpec& spec, int dimension, bool many) {
  const bool limits = std::holds_alternative<LimitsRule>(spec.rule);
  return {dimension, spec.laps > 1, spec.duration.has_value() || spec.fps.has_value() || limits, many,
          spec.frame.mode.has_value(), spec.frame.vectors, limits};
}

nlohmann::json time_summary(const SampleSpec& spec, const Timing& timing, const char* kinematics) {
  if (!timing.duration) return nullptr;
  return {{"duration", *timing.duration},
          {"fps", *timing.fps},
          {"kinematics", kinematics                     ? kinematics
                         : defined_in_time(spec.rule) ? "from the rule's definition"
                                                      : "central differences of s"}};
}

Placement locate_target(double fraction, std::size_t k, std::size_t count, std::size_t laps, double length,
                        bool closed) {
  double q = fraction * static_cast<double>(laps);
  // Fractions come out of arithmetic: one a few ulps past an end of an open path is the end.
  if (!closed) {
    if (q < 0.0 && q > -4.0 * eps) q = 0.0;
    if (q > 1.0 && q < 1.0 + 4.0 * eps) q = 1.0;
    if (!(q >= 0.0 && q <= 1.0))
      throw Error(ErrorCode::bad_rule_input,
                  "the rule sends sample " + std::to_string(k + 1) + " to " + short_number(q) +
                      " of the path length, off the open path (it must stay in [0, 1]; a closed path, "
                      "--end periodic, wraps around)");
    return {q * length, q * length, 1};
  }
  const double travelled = q * length;
  double lap = std::floor(q);
  double within = (q - lap) * length;
  if (k + 1 == count && lap >= 1.0 && within == 0.0) lap -= 1.0, within = length;  // the end of the last lap
  within = std::clamp(within, 0.0, length);
  return {travelled, within, static_cast<long long>(lap) + 1};
}

Timing timing_on(const SampleSpec& spec, const Plan& plan, double travelled) {
  if (!spec.spacing) return plan.timing;
  Timing timing;
  const double d = *spec.spacing, parts = travelled / d;
  if (!(parts < 999999998.0))
    usage_error("--spacing " + short_number(d) + " gives more than 10^9 samples on this path (length " +
                short_number(travelled) + ")");
  double step = d;
  if (spec.spacing_fit) {
    const double n = std::max(1.0, std::round(parts));
    step = travelled / n;
    timing.count = static_cast<std::size_t>(n) + 1;  // equal parts: the constant-speed rule itself
  } else {
    // A path that divides into whole spacings (to 1e-9 of one) ends on a sample; else the last
    // interval is shorter.
    double n = std::floor(parts);
    if (travelled - (n + 1.0) * d >= -1e-9 * d) n += 1.0;
    const bool divides = travelled - n * d <= 1e-9 * d;
    timing.count = static_cast<std::size_t>(n) + (divides ? 1 : 2);
    timing.spacing = d;
  }
  if (spec.fps) {
    timing.fps = *spec.fps;
    timing.duration = travelled / (step * *spec.fps);
  } else if (spec.duration) {
    timing.duration = *spec.duration;
    timing.fps = travelled / (step * *spec.duration);
  }
  return timing;
}


template <int D>
Motion limits_motion(const TimeOptimalProfile<D>& profile, const Timing& timing) {
  return timing.fps_grid ? splinepace::limits_motion(profile, TimeGrid{timing.fps, std::nullopt})
                         : splinepace::limits_motion(profile, TimeGrid{std::nullopt, timing.count});
}

template Motion limits_motion<2>(const TimeOptimalProfile<2>&, const Timing&);
template Motion limits_motion<3>(const TimeOptimalProfile<3>&, const Timing&);

template Motion build_motion<2>(const SampleSpec&, const Plan&, const Timing&, const Fitted<2>&);
template Motion build_motion<3>(const SampleSpec&, const Plan&, const Timing&, const Fitted<3>&);

}  // namespace splinepace::job
