#include "sample.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <span>
#include <iostream>
#include <limits>
#include <optional>
#include <string_view>
#include <thread>

#include "plots.hpp"
#include "worker_pool.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/io/numbers.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::cli {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

bool defined_in_time(const std::string& rule) {
  return rule == "uniform" || rule == "accel" || rule == "ease" || rule == "speed";
}

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

/// What is known about the rule before the spline is fitted: the sample count, the time
/// axis, and the rule's own inputs read and checked (files, easing, expressions).
struct RulePlan {
  std::size_t count = 0;
  std::optional<double> duration;  // seconds, when there is a time axis
  std::optional<double> fps;
  std::size_t laps = 1;
  std::optional<io::NumberColumn> file;
  std::vector<double> relative;  // positions of the increments and positions rules
  std::optional<Easing> easing;
  std::optional<expr::SpeedExpression> speed;
  CurvatureOptions curvature;
};

[[noreturn]] void rethrow_located(const Error& e, const io::NumberColumn& file, std::size_t value_index) {
  throw Error(e.code(), file.where(value_index) + ": " + e.what(), e.item());
}

/// Options that belong to one rule only are refused with the others.
void check_rule_options(const SampleArgs& a) {
  const std::string& r = a.rule;
  const auto only = [&](bool given, const char* option, const char* rule) {
    if (given && r != rule) usage_error(std::string(option) + " needs --rule " + rule);
  };
  only(!a.positions.empty(), "--positions", "positions");
  only(!a.increments.empty(), "--increments", "increments");
  only(!a.increments_expr.empty(), "--increments-expr", "increments");
  only(a.v0.has_value(), "--v0", "accel");
  only(a.v1.has_value(), "--v1", "accel");
  only(!a.ease.empty(), "--ease", "ease");
  only(!a.speed_expr.empty(), "--speed-expr", "speed");
  only(!a.features.empty(), "--features", "speed");
  only(!a.curv_measure.empty(), "--curv-measure", "curvature");
  only(!a.measure.empty(), "--measure", "curvature");
  only(a.floor.has_value(), "--floor", "curvature");
  only(!a.axis.empty(), "--axis", "curvature");
  if (r == "positions" && a.positions.empty()) usage_error("--rule positions needs --positions FILE");
  if (r == "increments" && a.increments.empty() == a.increments_expr.empty())
    usage_error("--rule increments needs one of --increments FILE and --increments-expr EXPR");
  if (r == "ease" && a.ease.empty()) usage_error("--rule ease needs --ease NAME (a CSS easing function)");
  if (r == "speed" && a.speed_expr.empty()) usage_error("--rule speed needs --speed-expr EXPR");
  if (a.laps && *a.laps < 1) usage_error("--laps must be at least 1");
  if (a.duration && !(*a.duration > 0.0 && std::isfinite(*a.duration)))
    usage_error("--duration must be a positive number of seconds");
  if (a.fps && !(*a.fps > 0.0 && std::isfinite(*a.fps))) usage_error("--fps must be a positive number of frames per second");
}

/// The file rules' positions, their errors naming the line.
void read_rule_file(const SampleArgs& a, RulePlan& plan) {
  const bool by_increments = a.rule == "increments";
  plan.file = io::read_number_column(by_increments ? a.increments : a.positions);
  const io::NumberColumn& f = *plan.file;
  try {
    if (by_increments) {
      plan.relative = increments_positions(f.values);
    } else {
      plan.relative = f.values;
    }
    check_relative_positions(plan.relative);
  } catch (const Error& e) {
    if (!e.item()) throw Error(e.code(), f.source + ": " + e.what());
    // Increment i gives position i + 1: a position error is on the line of the increment before.
    const bool on_position = std::string_view(e.what()).find("relative position") != std::string_view::npos;
    rethrow_located(e, f, by_increments && on_position ? *e.item() - 1 : *e.item());
  }
  if (plan.relative.size() > max_sample_count) usage_error(f.source + ": too many samples (at most 10^9)");
}

/// The sample count from --count, the rule's file and --duration x --fps, which must agree;
/// then the duration of the time axis.
void resolve_count_and_time(const SampleArgs& a, RulePlan& plan) {
  std::optional<std::size_t> count;
  std::string source;
  const auto agree = [&](std::size_t m, const std::string& from) {
    if (count && *count != m)
      usage_error(source + " gives " + std::to_string(*count) + " samples but " + from + " gives " + std::to_string(m));
    count = m;
    source = from;
  };
  if (!a.count.empty()) agree(parse_count(a.count), "--count " + a.count);
  if (plan.file) agree(plan.relative.size(), plan.file->source);
  if (a.duration && a.fps) {
    const double frames = std::round(*a.duration * *a.fps);
    if (!(frames >= 1.0)) usage_error("--duration x --fps gives fewer than 2 samples");
    if (frames >= static_cast<double>(max_sample_count)) usage_error("--duration x --fps gives too many samples (at most 10^9)");
    agree(static_cast<std::size_t>(frames) + 1, "--duration x --fps (M = round(D F) + 1)");
  }
  if (!count) usage_error("--count is required (or --duration and --fps, or a rule file)");
  plan.count = *count;
  if (a.duration) plan.duration = *a.duration;
  else if (a.fps) plan.duration = static_cast<double>(plan.count - 1) / *a.fps;
  if (plan.duration) plan.fps = static_cast<double>(plan.count - 1) / *plan.duration;
}

RulePlan plan_rule(const SampleArgs& a) {
  check_rule_options(a);
  RulePlan plan;
  if (a.rule == "increments" && !a.increments.empty()) read_rule_file(a, plan);
  if (a.rule == "positions") read_rule_file(a, plan);
  resolve_count_and_time(a, plan);
  plan.laps = a.laps.value_or(1);
  if (a.rule == "increments" && !a.increments_expr.empty())
    plan.relative = increments_positions(expr::increments_from_expression(a.increments_expr, plan.count));
  if (a.rule == "accel") (void)accel_motion(2, a.v0.value_or(0.0), a.v1.value_or(1.0));  // checks v0, v1 now
  if (a.rule == "ease") plan.easing = Easing::parse(a.ease);
  if (a.rule == "speed")
    plan.speed.emplace(a.speed_expr, a.features.empty() ? std::nullopt : std::optional(expr::read_features(a.features)));
  if (a.rule == "curvature") {
    plan.curvature.measure = a.curv_measure == "dt" ? CurvatureMeasure::parameter : CurvatureMeasure::length;
    plan.curvature.quantity = a.measure == "kappa" ? CurvatureQuantity::kappa : CurvatureQuantity::K;
    plan.curvature.floor = a.floor.value_or(0.0);
  }
  return plan;
}

/// The rule's motion on the fitted path. Uniform on the exact method is not built here: it
/// is generated sample by sample (any count in constant memory).
template <int D>
Motion build_motion(const SampleArgs& a, const RulePlan& plan, const ArcLengthTable<D>& table) {
  const std::size_t m = plan.count;
  if (a.rule == "uniform") return uniform_motion(m);
  if (a.rule == "accel") return accel_motion(m, a.v0.value_or(0.0), a.v1.value_or(1.0));
  if (a.rule == "ease") return ease_motion(m, *plan.easing, plan.duration.has_value());
  if (a.rule == "speed") {
    const expr::SpeedExpression& v = *plan.speed;
    return speed_motion<D>(table, m, [&v](const PathPoint<D>& p) { return v(p); });
  }
  if (a.rule == "curvature") {
    // The paper's length axis by default for the paper's method, the exact one otherwise.
    const bool polyline = a.axis.empty() ? a.method == "paper" : a.axis == "polyline";
    return motion_from_positions(polyline ? curvature_positions_polyline(table.spline(), a.m1, m, plan.curvature)
                                          : curvature_positions_exact(table, m, plan.curvature));
  }
  return motion_from_positions(plan.relative);
}

nlohmann::json rule_summary(const SampleArgs& a, const RulePlan& plan) {
  nlohmann::json j{{"name", a.rule}, {"defined_in", defined_in_time(a.rule) ? "time" : "positions"}};
  if (a.rule == "accel") j["v0"] = a.v0.value_or(0.0), j["v1"] = a.v1.value_or(1.0);
  if (a.rule == "ease") j["ease"] = plan.easing->text();
  if (a.rule == "speed") j["speed_expr"] = a.speed_expr;
  if (!a.features.empty()) j["features"] = io::display_name(a.features);
  if (!a.increments_expr.empty()) j["increments_expr"] = a.increments_expr;
  if (a.rule == "curvature") {
    j["measure"] = a.measure.empty() ? "K" : a.measure;
    j["against"] = a.curv_measure.empty() ? "length" : a.curv_measure;
    j["floor"] = plan.curvature.floor;
    j["axis"] = a.axis.empty() ? (a.method == "paper" ? "polyline" : "exact") : a.axis;
  }
  if (plan.file) j["file"] = plan.file->source;
  return j;
}

/// Where sample k (0-based) goes: the distance travelled from P_1, and with it the lap and the
/// arc length within the loop.
struct Placement {
  double travelled;  // cumulative target
  double within;     // target within the path, in [0, L]
  long long lap;     // from 1; 0 or less before the start (a back easing on a closed path)
};

Placement locate_target(double fraction, std::size_t k, std::size_t count, std::size_t laps, double length,
                        bool closed) {
  double q = fraction * static_cast<double>(laps);
  // Fractions come out of arithmetic: one a few ulps past an end of an open path is the end.
  if (!closed) {
    if (q < 0.0 && q > -4.0 * eps) q = 0.0;
    if (q > 1.0 && q < 1.0 + 4.0 * eps) q = 1.0;
    if (!(q >= 0.0 && q <= 1.0))
      throw Error(ErrorCode::bad_rule_input,
                  "the rule sends sample " + std::to_string(k + 1) + " to " + number_text(q) +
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

/// Most samples a plot (--svg, --animate) takes: beyond this an SVG is too big to be useful.
constexpr std::size_t max_plot_samples = 100000;

void check_plot_options(const SampleArgs& a, std::size_t count, int dimension) {
  if (a.svg.empty() && a.animate.empty()) return;
  if (dimension != 2) usage_error("--svg and --animate plot planar curves only; this input is 3D");
  if (count > max_plot_samples)
    usage_error("--svg and --animate plot at most " + std::to_string(max_plot_samples) + " samples; this run has " +
                std::to_string(count));
  for (const std::string& f : {a.svg, a.animate})
    if (!f.empty() && (f == a.out || io::same_file(f, a.out))) usage_error(f + " is also the --out file");
}

/// Writes --svg and --animate for a planar run.
void write_plots(const SampleArgs& a, const RulePlan& plan, const CubicSpline<2>& spline,
                 const std::vector<Sample<2>>& samples) {
  const std::string title = std::to_string(samples.size()) + " samples, rule " + a.rule + ", method " + a.method;
  if (!a.svg.empty()) {
    io::OutputFile out(a.svg);
    out.write(run_plot_svg(spline, samples, title));
    out.commit();
  }
  if (!a.animate.empty()) {
    io::OutputFile out(a.animate);
    out.write(animation_svg({{curve_panel(spline, samples, title, 0, 0, 600, 340), samples}}, 600, 340,
                            plan.fps.value_or(24.0)));
    out.commit();
  }
}

/// Samples per chunk: the workers place and format a chunk, then it is written in order, so
/// memory stays bounded (a few hundred bytes per sample of one chunk) for any count.
constexpr std::size_t chunk_samples = std::size_t{1} << 16;

/// Makes the samples chunk by chunk on `pool` and writes them in order, or with
/// --summary-only does the same work and prints only the summary. `fill(part, first, n,
/// samples, extras)` makes samples [first, first + n) (0-based) on worker `part` and returns
/// their largest |s - L|; it runs on disjoint ranges from several threads at once. `summary(max_error)` is the JSON
/// summary. A worker's error stops the run before anything more is written (the output
/// file is only renamed into place at the end).
template <int D, class Fill, class Summary>
int emit_samples(const SampleArgs& a, std::size_t count, io::SampleColumns columns, WorkerPool& pool, Fill fill,
                 Summary summary, std::vector<Sample<D>>* keep) {
  std::optional<io::OutputFile> out;
  std::optional<io::SampleWriter<D>> writer;
  if (!a.summary_only) {
    out.emplace(a.out);
    writer.emplace(*out, output_format(a.out, a.format), columns);
  }
  const unsigned parts = pool.size();
  LargeVector<Sample<D>> samples(std::min(count, chunk_samples));
  LargeVector<io::SampleExtras<D>> extras(samples.size());
  struct alignas(64) Rows {  // one cache line each: every append writes the string's size
    io::TextBuffer text;
  };
  // Two sets of rows: with more than one worker, chunk c - 1 is written (a copy into the
  // kernel, as costly as formatting) on its own thread while the workers make chunk c.
  std::array<std::vector<Rows>, 2> rows{std::vector<Rows>(parts), std::vector<Rows>(parts)};
  std::future<void> writing;
  const auto write_rows = [&writer](const std::vector<Rows>& r) {
    for (const Rows& part : r) writer->write_formatted(part.text);
  };
  std::vector<double> worst(parts, 0.0);
  for (std::size_t first = 0, c = 0; first < count; first += chunk_samples, ++c) {
    const std::size_t n = std::min(chunk_samples, count - first);
    std::vector<Rows>& made = rows[c % 2];
    pool.run([&](unsigned part) {
      const std::size_t begin = n * part / parts, end = n * (part + 1) / parts;
      io::TextBuffer& text = made[part].text;
      text.clear();
      if (begin == end) return;
      worst[part] = std::max(worst[part], fill(part, first + begin, end - begin, &samples[begin], &extras[begin]));
      if (writer)
        for (std::size_t i = begin; i < end; ++i) writer->format(text, first + i + 1, samples[i], extras[i]);
    });
    if (writer) {
      if (writing.valid()) writing.get();  // in order; rethrows a write error
      if (parts > 1) writing = std::async(std::launch::async, write_rows, std::cref(made));
      else write_rows(made);
    }
    if (keep) keep->insert(keep->end(), samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(n));
  }
  if (writing.valid()) writing.get();
  const double max_error = *std::max_element(worst.begin(), worst.end());
  if (!writer) {
    std::cout << summary(max_error).dump(2) << "\n";
    return 0;
  }
  writer->finish(summary(max_error));
  out->commit();
  return 0;
}

nlohmann::json time_summary(const RulePlan& plan, const std::string& rule) {
  if (!plan.duration) return nullptr;
  return {{"duration", *plan.duration},
          {"fps", *plan.fps},
          {"kinematics", defined_in_time(rule) ? "from the rule's definition" : "central differences of s"}};
}

template <int D>
int run_exact(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, const RulePlan& plan,
              double t_read) {
  const std::size_t count = plan.count;
  auto t0 = Clock::now();
  const CubicSpline<D> spline = fit_from<D>(data, sa);
  const double t_fit = ms_since(t0);
  t0 = Clock::now();
  const ArcLengthTable<D> table(spline, a.threads);
  const double t_table = ms_since(t0);
  const double length = table.path_length();
  if (plan.laps > 1 && !spline.closed()) usage_error("--laps needs a closed path (--end periodic)");

  t0 = Clock::now();
  // Uniform (without a time axis) is generated as it is placed; the other rules first.
  const bool stream = a.rule == "uniform";
  const Motion motion = stream ? Motion{} : build_motion(a, plan, table);
  for (std::size_t k = 0; k < motion.size(); ++k)  // off-path targets fail before any output
    (void)locate_target(motion.fraction[k], k, count, plan.laps, length, spline.closed());
  const double t_rule = ms_since(t0);
  const auto fraction = [&](std::size_t k) {  // 0-based
    return stream ? (k + 1 == count ? 1.0 : static_cast<double>(k) / static_cast<double>(count - 1))
                  : motion.fraction[k];
  };
  const double laps = static_cast<double>(plan.laps);
  const double dt = plan.duration ? *plan.duration / static_cast<double>(count - 1) : 1.0;

  t0 = Clock::now();
  // --method fast: the certified polynomial inverse; its samples' s is then measured exactly.
  const bool fast = a.method == "fast";
  const double step = length / static_cast<double>(count - 1);
  std::optional<FastInverse<D>> inverse;
  double t_fast_build = 0.0;
  if (fast) {
    const auto tb = Clock::now();
    inverse.emplace(table, a.tolerance * step);
    t_fast_build = ms_since(tb);
  }
  // The extras of sample k (1-based) at `p`; laps and a start before P_1 shift s and L to
  // the distance travelled.
  const auto add_extras = [&](std::size_t k, const Placement& p, Sample<D>& s, io::SampleExtras<D>& x) {
    x.lap = p.lap;
    if (p.travelled != p.within) {
      s.s += p.travelled - p.within;
      s.target = p.travelled;
    }
    if (!plan.duration) return;
    x.time = *plan.duration * (static_cast<double>(k - 1) / static_cast<double>(count - 1));
    if (stream) {
      x.speed = laps * length / *plan.duration;
      x.accel = 0.0;
    } else if (motion.has_rates()) {
      x.speed = laps * length * motion.rate[k - 1] / *plan.duration;
      x.accel = laps * length * motion.rate2[k - 1] / (*plan.duration * *plan.duration);
    } else {
      const auto dist = [&](std::size_t j) { return fraction(j) * laps * length; };
      std::tie(x.speed, x.accel) = differenced(dist, k - 1, count, dt);
    }
    x.velocity = unit_tangent(spline, s) * x.speed;
  };
  // Each worker places a range of a chunk on its own: locates the targets, places them in
  // one batch when they do not decrease (one at a time otherwise), then adds the extras.
  WorkerPool pool(a.threads == 0 ? std::thread::hardware_concurrency() : a.threads);
  struct Scratch {  // per worker, reused from chunk to chunk (fresh pages cost more than the work)
    LargeVector<Placement> at;
    LargeVector<double> targets;
  };
  std::vector<Scratch> scratch(pool.size());
  const auto fill = [&](unsigned part, std::size_t first, std::size_t n, Sample<D>* s, io::SampleExtras<D>* x) {
    LargeVector<Placement>& at = scratch[part].at;
    LargeVector<double>& targets = scratch[part].targets;
    at.resize(n);
    targets.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      at[j] = locate_target(fraction(first + j), first + j, count, plan.laps, length, spline.closed());
      targets[j] = at[j].within;
    }
    const std::span<Sample<D>> out(s, n);
    const bool sorted = std::is_sorted(targets.begin(), targets.end());
    if (fast) {
      if (sorted) {
        inverse->place_sorted(targets, out);
      } else {
        FastPlacer<D> placer(*inverse);
        for (std::size_t j = 0; j < n; ++j) s[j] = placer.place(targets[j]);
      }
      // The fast method's s is the target; the summary reports the error measured exactly.
      for (std::size_t j = 0; j < n; ++j) s[j].s = table.length_at(SegmentParam{s[j].segment, s[j].t});
    } else if (sorted) {
      place_exact_sorted<D>(table, targets, out);
    } else {
      ExactPlacer<D> placer(table);
      for (std::size_t j = 0; j < n; ++j) s[j] = placer.place(targets[j]);
    }
    double worst = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      worst = std::max(worst, std::fabs(s[j].s - s[j].target));
      add_extras(first + j + 1, at[j], s[j], x[j]);
    }
    return worst;
  };
  auto summary = [&](double max_abs_error) {
    nlohmann::json j = spline_summary(data, sa, spline);
    j["rule"] = rule_summary(a, plan);
    j["method"] = a.method;
    if (fast)
      j["fast"] = {{"tolerance_rel_step", a.tolerance},
                   {"error_bound", inverse->error_bound()},
                   {"error_bound_rel_step", inverse->error_bound() / step},
                   {"pieces", inverse->piece_count()},
                   {"build_ms", t_fast_build}};
    j["count"] = count;
    j["length"] = length;
    j["threads"] = pool.size();
    if (plan.laps > 1) j["laps"] = plan.laps;
    j["time"] = time_summary(plan, a.rule);
    j["max_abs_s_error"] = max_abs_error;
    j["max_rel_step_error"] = max_abs_error / (length / static_cast<double>(count - 1));
    j["timings_ms"] = {{"read", t_read},
                       {"fit", t_fit},
                       {"arc_length_table", t_table},
                       {"rule", t_rule},
                       {"place", ms_since(t0)}};
    return j;
  };
  const bool plots = !a.svg.empty() || !a.animate.empty();
  std::vector<Sample<D>> kept;
  const int status = emit_samples<D>(a, count, {plan.laps > 1, plan.duration.has_value()}, pool, fill, summary,
                                     plots ? &kept : nullptr);
  if constexpr (D == 2)
    if (plots) write_plots(a, plan, spline, kept);
  return status;
}

/// --method paper: the whole walk runs first (it is sequential and needs the end
/// correction), then the samples are written.
int run_paper(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, const RulePlan& plan,
              double t_read) {
  const std::size_t count = plan.count;
  if (plan.laps > 1) usage_error("--laps needs --method exact (the paper's method runs once from P_1 to P_n)");
  auto t0 = Clock::now();
  const CubicSpline<2> spline = fit_from<2>(data, sa);
  const ArcLengthTable<2> table(spline);
  const double t_fit = ms_since(t0);
  PaperOptions opt;
  opt.m1 = a.m1;
  opt.length = a.length == "exact" ? LengthAxis::exact : LengthAxis::polyline;
  opt.carry = a.carry == "linear" ? Carry::linear : Carry::euclid;
  opt.correction = a.correction == "index" ? Correction::index
                   : a.correction == "none" ? Correction::none
                                            : Correction::param;
  opt.gradient = a.grad == "implicit-local" ? Gradient::implicit_local
                 : a.grad == "parametric"   ? Gradient::parametric
                                            : Gradient::implicit;
  t0 = Clock::now();
  const Motion motion = build_motion(a, plan, table);
  if (!motion.forward_over_path())
    throw Error(ErrorCode::bad_rule_input,
                "the paper's method needs positions that never decrease and run from P_1 to P_n; this " + a.rule +
                    " rule goes backwards or does not start at 0 and end at 1 (use --method exact)");
  const std::vector<double>& u = motion.fraction;
  const PaperResult res = place_paper(table, u, opt);
  const double t_place = ms_since(t0);
  // The accuracy is measured against the exact realization of the same positions u (for
  // the curvature rule, those of the chosen axis: the placement error, not the rule's).
  const PaperAccuracy acc = paper_accuracy(table, u, res);
  nlohmann::json j = spline_summary(data, sa, spline);
  j["rule"] = rule_summary(a, plan);
  j["method"] = "paper";
  j["count"] = count;
  j["length"] = table.path_length();
  j["time"] = plan.duration ? nlohmann::json{{"duration", *plan.duration},
                                             {"fps", *plan.fps},
                                             {"kinematics", "central differences of the paper method's s"}}
                            : nlohmann::json(nullptr);
  j["paper"] = {{"m1", a.m1},
                {"length_axis", a.length},
                {"carry", a.carry},
                {"correction", a.correction},
                {"grad", a.grad},
                {"total_length_used", res.total_length},
                {"raw_end_tau", res.raw_end_tau},
                {"raw_end_overshoot", res.raw_end_overshoot},
                {"max_rel_spacing_error", acc.max_rel_spacing_error},
                {"rms_rel_spacing_error", acc.rms_rel_spacing_error},
                {"max_distance_to_exact", acc.max_distance_to_exact},
                {"stats",
                 {{"steps", res.stats.steps},
                  {"carries", res.stats.carries},
                  {"x_steps", res.stats.x_steps},
                  {"y_steps", res.stats.y_steps},
                  {"fallbacks", res.stats.fallbacks},
                  {"extrapolated", res.stats.extrapolated},
                  {"on_data_point", res.stats.on_data_point}}}};
  j["timings_ms"] = {{"read", t_read}, {"fit", t_fit}, {"place", t_place}};
  const double dt = plan.duration ? *plan.duration / static_cast<double>(count - 1) : 1.0;
  const auto fill = [&](unsigned, std::size_t first, std::size_t n, Sample<2>* s, io::SampleExtras<2>* x) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = first + i;  // 0-based
      s[i] = res.samples[k];
      if (!plan.duration) continue;
      x[i].time = *plan.duration * (static_cast<double>(k) / static_cast<double>(count - 1));
      std::tie(x[i].speed, x[i].accel) = differenced([&](std::size_t q) { return res.samples[q].s; }, k, count, dt);
      x[i].velocity = unit_tangent(spline, s[i]) * x[i].speed;
    }
    return 0.0;
  };
  WorkerPool pool(a.threads == 0 ? std::thread::hardware_concurrency() : a.threads);  // formats the rows
  const int status = emit_samples<2>(a, count, {false, plan.duration.has_value()}, pool, fill,
                                     [&](double) { return j; }, nullptr);
  write_plots(a, plan, spline, res.samples);
  return status;
}

}  // namespace

void add_sample_options(CLI::App& cmd, SampleArgs& a) {
  cmd.add_option("--rule", a.rule,
                 "relative-position rule: uniform (constant speed, default), accel, ease, speed, curvature, "
                 "increments, positions")
      ->check(CLI::IsMember({"uniform", "accel", "ease", "speed", "curvature", "increments", "positions"}));
  cmd.add_option("--count", a.count,
                 "number of samples M, first and last included (2..10^9); file rules and --duration with --fps "
                 "give it too");
  cmd.add_option("--v0", a.v0, "accel: speed at the start (relative units, default 0)");
  cmd.add_option("--v1", a.v1, "accel: speed at the end (relative units, default 1)");
  cmd.add_option("--ease", a.ease,
                 "ease: a CSS easing function: linear, ease, ease-in, ease-out, ease-in-out, "
                 "cubic-bezier(x1,y1,x2,y2), steps(n[,jump-start|jump-end|jump-none|jump-both|start|end]), "
                 "step-start, step-end, linear(y [p%] [q%], ...)");
  cmd.add_option("--speed-expr", a.speed_expr,
                 "speed: v as an expression of s (fraction 0..1), S (arc length), K (eq. 5), kappa, x, y, z and "
                 "the --features columns; " + expr::Expression::help());
  cmd.add_option("--features", a.features, "speed: CSV with a column s (fraction 0..1) and named feature columns");
  cmd.add_option("--increments", a.increments,
                 "increments: d_1..d_{M-1}, one per line: u_1 = 0, u_{k+1} = u_k + d_k (M = lines + 1)");
  cmd.add_option("--increments-expr", a.increments_expr, "increments: d_i as an expression of i = 1..M-1 (needs --count)");
  cmd.add_option("--positions", a.positions, "positions: u_1..u_M, one per line");
  cmd.add_option("--measure", a.measure, "curvature: K (eq. 5, default) or kappa (the true curvature)")
      ->check(CLI::IsMember({"K", "kappa"}));
  cmd.add_option("--curv-measure", a.curv_measure,
                 "curvature: integrate against length (default) or dt (the parameter, the paper's step (a))")
      ->check(CLI::IsMember({"length", "dt"}));
  cmd.add_option("--floor", a.floor, "curvature: density m/mean(m) + F, so straight runs are not crossed in one jump");
  cmd.add_option("--axis", a.axis, "curvature: polyline (the paper's length axis) or exact (default: per method)")
      ->check(CLI::IsMember({"polyline", "exact"}));
  cmd.add_option("--duration", a.duration, "time axis: duration D in seconds (adds time, speed, accel, vx, vy[, vz])");
  cmd.add_option("--fps", a.fps, "time axis: frames per second F (M = round(D F) + 1 with --duration)");
  cmd.add_option("--laps", a.laps, "closed paths: run the rule over N times the loop (adds a lap column)");
  cmd.add_option("--method", a.method,
                 "realization: exact (to rounding, default), paper (the paper's sample method 2, 2D) or fast "
                 "(a polynomial inverse with a certified bound, --tolerance)")
      ->check(CLI::IsMember({"exact", "paper", "fast"}));
  cmd.add_option("--threads", a.threads, "worker threads that place and format the samples (default 0: one per core)")
      ->check(CLI::Range(0u, 256u));
  cmd.add_option("--tolerance", a.tolerance,
                 "fast: the certified bound on |s - L| as a fraction of the ideal step L/(M-1) (default 1e-6)")
      ->check(CLI::Range(1e-15, 1.0));
  cmd.add_option("--m1", a.m1, "paper axis: sample method 1 points per segment (default 9)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  cmd.add_option("--length", a.length, "paper: length axis poly (default) or exact")->check(CLI::IsMember({"poly", "exact"}));
  cmd.add_option("--carry", a.carry, "paper: distance carried past a data point: euclid (default), linear")
      ->check(CLI::IsMember({"euclid", "linear"}));
  cmd.add_option("--correction", a.correction, "paper: end correction param (default), index, none")
      ->check(CLI::IsMember({"param", "index", "none"}));
  cmd.add_option("--grad", a.grad, "paper: slope from implicit (default), implicit-local, parametric")
      ->check(CLI::IsMember({"implicit", "implicit-local", "parametric"}));
  cmd.add_option("--out", a.out, "output FILE.csv, FILE.json or - for stdout (default)");
  cmd.add_option("--format", a.format, "csv or json (default: from the --out extension, else csv)")
      ->check(CLI::IsMember({"csv", "json"}));
  cmd.add_flag("--summary-only", a.summary_only, "do all the work, print only the JSON summary");
  cmd.add_option("--svg", a.svg, "also plot the run (2D): the curve, data points, samples coloured by speed, a speed panel");
  cmd.add_option("--animate", a.animate,
                 "also write an animated SVG (SMIL): a marker moving through the samples, one per frame at --fps "
                 "(default 24)");
}

int run_sample(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, Clock::time_point t_start) {
  if (a.method == "paper")
    require_planar(data, "the paper's method (its implicit form, eq. (2), needs 2D; use --method exact)");
  const RulePlan plan = plan_rule(a);
  check_plot_options(a, plan.count, data.dimension);
  if (!a.summary_only) refuse_overwriting_input(sa.in, a.out);
  for (const std::string& f : {a.svg, a.animate})
    if (!f.empty()) refuse_overwriting_input(sa.in, f);
  const double t_read = ms_since(t_start);
  if (a.method == "paper") return run_paper(data, sa, a, plan, t_read);
  return data.dimension == 3 ? run_exact<3>(data, sa, a, plan, t_read) : run_exact<2>(data, sa, a, plan, t_read);
}

}  // namespace splinepace::cli
