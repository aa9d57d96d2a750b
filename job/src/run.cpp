// One sampling run: plan (count, time axis, the rule's inputs), motion, placement in blocks on
// a pool of workers, the time-axis columns, the summary. The rule and method dispatch lives
// here and nowhere else.
#include "splinepace/job/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <thread>

#include "names.hpp"
#include "splinepace/detail/charconv.hpp"
#include "splinepace/easing.hpp"
#include "splinepace/error.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/large_allocator.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/motion.hpp"
#include "splinepace/paper_method.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"
#include "usage.hpp"
#include "worker_pool.hpp"

namespace splinepace::job {

void usage_error(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::size_t parse_count(const std::string& text) {
  if (text.empty()) usage_error("--count is required");
  double v = 0;
  const auto r = detail::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) || v != std::floor(v))
    usage_error("--count '" + text + "' is not a whole number");
  if (v < 2) usage_error("--count " + text + ": need at least 2 samples (the first and the last)");
  if (v > static_cast<double>(max_sample_count)) usage_error("--count " + text + " is absurdly large (at most 10^9)");
  return static_cast<std::size_t>(v);
}

const char* rule_name(const Rule& rule) { return names::rules[rule.index()]; }

bool defined_in_time(const Rule& rule) {
  return std::holds_alternative<UniformRule>(rule) || std::holds_alternative<AccelRule>(rule) ||
         std::holds_alternative<EaseRule>(rule) || std::holds_alternative<SpeedRule>(rule);
}

const char* method_name(Method m) { return names::name_of(names::methods, m); }

SampleChunk SampleChunk::part(std::size_t offset, std::size_t n) const {
  SampleChunk p{first + offset, n, {}};
  for (std::size_t c = 0; c < column_count; ++c) p.data[c] = data[c] ? data[c] + offset : nullptr;
  return p;
}

std::vector<std::string> warnings(const nlohmann::json& summary) {
  std::vector<std::string> out;
  if (summary.contains("warnings"))
    for (const auto& w : summary["warnings"]) out.push_back(w.get<std::string>());
  return out;
}

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// What is known about a run before the curve: the sample count, the time axis, and the rule's
/// inputs evaluated and checked (rule files, the easing, the expressions).
struct Plan {
  std::size_t count = 0;
  std::optional<double> duration;  // seconds, when there is a time axis
  std::optional<double> fps;
  /// --spacing: the arc length between samples (0: --count's equal parts); known with the path.
  double spacing = 0.0;
  std::vector<double> relative;  // positions of the increments and positions rules
  std::optional<Easing> easing;
  std::optional<expr::SpeedExpression> speed;
  const NumberColumn* file = nullptr;  // the rule's file, if it has one
};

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
    return plan;  // the count and the time axis come with the path (resolve_spacing)
  }
  if (spec.spacing_fit) usage_error("--spacing-fit adjusts --spacing: give --spacing D");
  plan.count = sample_count(spec);
  if (spec.duration) plan.duration = *spec.duration;
  else if (spec.fps) plan.duration = static_cast<double>(plan.count - 1) / *spec.fps;
  if (plan.duration) plan.fps = static_cast<double>(plan.count - 1) / *plan.duration;

  if (const auto* r = std::get_if<IncrementsRule>(&spec.rule)) {
    if (r->values.has_value() == !r->expression.empty())
      usage_error("--rule increments needs one of --increments FILE and --increments-expr EXPR");
    if (!r->values) plan.relative = increments_positions(expr::increments_from_expression(r->expression, plan.count));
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
Motion build_motion(const SampleSpec& spec, const Plan& plan, const Fitted<D>& f) {
  const std::size_t m = plan.count;
  return std::visit(
      [&](const auto& r) -> Motion {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, UniformRule>) {
          if (plan.spacing <= 0.0) return uniform_motion(m);
          // --spacing: the samples' places as fractions of the path, at constant speed.
          Motion spaced;
          const double length = f.table.path_length() * static_cast<double>(spec.laps);
          for (std::size_t k = 0; k + 1 < m; ++k) spaced.fraction.push_back(static_cast<double>(k) * plan.spacing / length);
          spaced.fraction.push_back(1.0);
          spaced.rate.assign(m, 1.0);
          spaced.rate2.assign(m, 0.0);
          return spaced;
        } else if constexpr (std::is_same_v<R, AccelRule>) {
          return accel_motion(m, r.v0, r.v1);
        } else if constexpr (std::is_same_v<R, EaseRule>) {
          return ease_motion(m, *plan.easing, plan.duration.has_value());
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
  if (plan.file) j["file"] = plan.file->source;
  return j;
}

nlohmann::json time_summary(const SampleSpec& spec, const Plan& plan, const char* kinematics = nullptr) {
  if (!plan.duration) return nullptr;
  return {{"duration", *plan.duration},
          {"fps", *plan.fps},
          {"kinematics", kinematics                     ? kinematics
                         : defined_in_time(spec.rule) ? "from the rule's definition"
                                                      : "central differences of s"}};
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

/// --spacing on a path: the sample count and the time axis, from the distance travelled (the
/// path's length, times the laps).
Plan with_spacing(const SampleSpec& spec, Plan&& plan, double travelled) {
  if (!spec.spacing) return std::move(plan);
  const double d = *spec.spacing, parts = travelled / d;
  if (!(parts < 999999998.0))
    usage_error("--spacing " + short_number(d) + " gives more than 10^9 samples on this path (length " +
                short_number(travelled) + ")");
  double step = d;
  if (spec.spacing_fit) {
    const double n = std::max(1.0, std::round(parts));
    step = travelled / n;
    plan.count = static_cast<std::size_t>(n) + 1;  // equal parts: the constant-speed rule itself
  } else {
    // A path that divides into whole spacings (to 1e-9 of one) ends on a sample; else the last
    // interval is shorter.
    double n = std::floor(parts);
    if (travelled - (n + 1.0) * d >= -1e-9 * d) n += 1.0;
    const bool divides = travelled - n * d <= 1e-9 * d;
    plan.count = static_cast<std::size_t>(n) + (divides ? 1 : 2);
    plan.spacing = d;
  }
  if (spec.fps) {
    plan.fps = *spec.fps;
    plan.duration = travelled / (step * *spec.fps);
  } else if (spec.duration) {
    plan.duration = *spec.duration;
    plan.fps = travelled / (step * *spec.duration);
  }
  return std::move(plan);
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

/// The optional values of one sample.
template <int D>
struct Extras {
  long long lap = 1;
  double time = 0, speed = 0, accel = 0;
  Vec<D> velocity{};
};

/// The chunk's column arrays, filled by the workers at disjoint indices.
class ChunkColumns {
 public:
  ChunkColumns(const ColumnSet& set, std::size_t size) {
    for (const Column c : set.all()) {
      store_[static_cast<std::size_t>(c)].resize(size);
      ptr_[static_cast<std::size_t>(c)] = store_[static_cast<std::size_t>(c)].data();
    }
  }
  /// Row i of the chunk (sample k, 1-based); every value is finite, and -0 is written as 0.
  /// @throws Error (computation_failed) naming the sample and the column of a value that is not.
  template <int D>
  void set(std::size_t i, std::size_t k, const Sample<D>& s, const Extras<D>& x) {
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
    if (!finite)
      for (std::size_t c = 0; c < column_count; ++c)
        if (ptr_[c] && !std::isfinite(ptr_[c][i]))
          throw Error(ErrorCode::computation_failed, "sample " + std::to_string(k) + ": " +
                                                         std::string(column_name(static_cast<Column>(c))) +
                                                         " is not finite");
  }
  SampleChunk chunk(std::size_t first, std::size_t size) const {
    SampleChunk c{first, size, {}};
    for (std::size_t i = 0; i < column_count; ++i) c.data[i] = ptr_[i];
    return c;
  }

 private:
  std::array<LargeVector<double>, column_count> store_;
  std::array<double*, column_count> ptr_{};
};

/// Hands `count` samples to `sink` chunk by chunk. `fill(part, first, n, columns, chunk_offset)` makes
/// samples [first, first + n) (0-based, one placement block or less, at a fixed place) and
/// returns their largest |s - L|; blocks run on the pool's workers at once (`part` is the worker).
template <class Fill>
double emit(std::size_t count, const ColumnSet& set, const std::vector<Column>& selection, WorkerPool& pool,
            SampleSink& sink, Fill fill) {
  const bool keep = sink.wants_samples();
  const unsigned parts = pool.size();
  sink.start({selection, count, parts});
  ChunkColumns columns(keep ? set : ColumnSet{0, false, false}, keep ? std::min(count, chunk_samples) : 0);
  std::vector<double> worst(parts, 0.0);
  for (std::size_t first = 0; first < count; first += chunk_samples) {
    const std::size_t n = std::min(chunk_samples, count - first);
    const std::size_t blocks = (n + placement_block - 1) / placement_block;
    const SampleChunk chunk = columns.chunk(first, n);
    pool.run([&](unsigned part) {
      const std::size_t b0 = blocks * part / parts, b1 = blocks * (part + 1) / parts;
      if (b0 == b1) return;
      for (std::size_t b = b0; b < b1; ++b) {
        const std::size_t offset = b * placement_block, m = std::min(placement_block, n - offset);
        worst[part] = std::max(worst[part], fill(part, first + offset, m, keep ? &columns : nullptr, offset));
      }
      if (keep) {
        const std::size_t begin = b0 * placement_block, end = std::min(n, b1 * placement_block);
        sink.prepare(chunk.part(begin, end - begin), part);
      }
    });
    sink.consume(chunk);
  }
  return *std::max_element(worst.begin(), worst.end());
}

unsigned workers_for(unsigned threads, std::size_t count) {
  const unsigned wanted = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  const std::size_t blocks = (std::min(count, chunk_samples) + placement_block - 1) / placement_block;
  return static_cast<unsigned>(std::min<std::size_t>(wanted, blocks));
}

std::vector<Column> output_columns(const SampleSpec& spec, const ColumnSet& set) {
  return spec.columns.empty() ? set.all() : parse_columns(spec.columns, set);
}

/// The exact and fast methods: targets from the motion (or, for the uniform rule, made as they
/// are placed: any count in constant memory), placed block by block.
template <int D>
nlohmann::json run_walk(const SampleSpec& spec, const Plan& plan, const Path& path, const Fitted<D>& f,
                        SampleSink& sink) {
  const std::size_t count = plan.count, laps = spec.laps;
  const CubicSpline<D>& spline = f.spline;
  const ArcLengthTable<D>& table = f.table;
  const double length = table.path_length();
  if (laps > 1 && !spline.closed()) usage_error("--laps needs a closed path (--end periodic)");
  const ColumnSet set{D, laps > 1, plan.duration.has_value()};
  const std::vector<Column> selection = output_columns(spec, set);

  auto t0 = Clock::now();
  const bool stream = std::holds_alternative<UniformRule>(spec.rule);
  const Motion motion = stream ? Motion{} : build_motion(spec, plan, f);
  for (std::size_t k = 0; k < motion.size(); ++k)  // off-path targets fail before any output
    (void)locate_target(motion.fraction[k], k, count, laps, length, spline.closed());
  const double t_rule = ms_since(t0);
  const double travelled = length * static_cast<double>(laps);
  const double spacing = plan.spacing;  // --spacing: a sample every `spacing` of the distance travelled
  const auto fraction = [&](std::size_t k) {  // 0-based
    if (!stream) return motion.fraction[k];
    if (k + 1 == count) return 1.0;
    return spacing > 0.0 ? static_cast<double>(k) * spacing / travelled
                         : static_cast<double>(k) / static_cast<double>(count - 1);
  };
  const double lap_count = static_cast<double>(laps);
  const double dt = plan.duration ? *plan.duration / static_cast<double>(count - 1) : 1.0;

  t0 = Clock::now();
  // --method fast: the certified polynomial inverse; its samples' s is then measured exactly.
  const bool fast = spec.method.method == Method::fast;
  const double step = length / static_cast<double>(count - 1);
  std::optional<FastInverse<D>> inverse;
  double t_fast_build = 0.0;
  if (fast) {
    const auto tb = Clock::now();
    inverse.emplace(table, spec.method.tolerance * step);
    t_fast_build = ms_since(tb);
  }
  // The extras of sample k (1-based) at `p`; laps and a start before P_1 shift s and L to
  // the distance travelled.
  const auto add_extras = [&](std::size_t k, const Placement& p, Sample<D>& s, Extras<D>& x) {
    x.lap = p.lap;
    if (p.travelled != p.within) {
      s.s += p.travelled - p.within;
      s.target = p.travelled;
    }
    if (!plan.duration) return;
    x.time = spacing > 0.0 ? *plan.duration * fraction(k - 1)
                           : *plan.duration * (static_cast<double>(k - 1) / static_cast<double>(count - 1));
    if (stream) {
      x.speed = lap_count * length / *plan.duration;
      x.accel = 0.0;
    } else if (motion.has_rates()) {
      x.speed = lap_count * length * motion.rate[k - 1] / *plan.duration;
      x.accel = lap_count * length * motion.rate2[k - 1] / (*plan.duration * *plan.duration);
    } else {
      const auto dist = [&](std::size_t j) { return fraction(j) * lap_count * length; };
      std::tie(x.speed, x.accel) = differenced(dist, k - 1, count, dt);
    }
    x.velocity = unit_tangent(spline, s) * x.speed;
  };
  WorkerPool pool(workers_for(spec.threads, count));
  struct Scratch {  // per worker, reused from block to block (fresh pages cost more than the work)
    LargeVector<Placement> at;
    LargeVector<double> targets;
    LargeVector<Sample<D>> samples;
  };
  std::vector<Scratch> scratch(pool.size());
  for (Scratch& s : scratch) {
    s.at.resize(placement_block);
    s.targets.resize(placement_block);
    s.samples.resize(placement_block);
  }
  // One block: locate the targets, place them in one batch when they do not decrease (one at a
  // time otherwise), each block with a fresh march, then add the extras.
  const bool closed = spline.closed();
  const bool verify = spec.method.verify;
  const auto fill = [&](unsigned part, std::size_t first, std::size_t n, ChunkColumns* columns, std::size_t offset) {
    Scratch& sc = scratch[part];
    double* targets = sc.targets.data();
    bool sorted = true;
    if (!closed && stream) {
      // Constant speed on an open path: in order and on the path by construction (loops that
      // vectorize; the last sample is the path's end exactly). Indices as 32-bit integers, which
      // every x86-64 converts in vectors (counts are at most 10^9).
      const double last = static_cast<double>(count - 1);
      const auto k0 = static_cast<std::int32_t>(first);
      if (spacing > 0.0)
        for (std::int32_t j = 0; j < static_cast<std::int32_t>(n); ++j) targets[j] = static_cast<double>(k0 + j) * spacing;
      else
        for (std::int32_t j = 0; j < static_cast<std::int32_t>(n); ++j)
          targets[j] = static_cast<double>(k0 + j) / last * length;
      if (first + n == count) targets[n - 1] = length;
    } else if (!closed) {
      // An open path: the fractions were checked before any output; one a few ulps past an end
      // is the end.
      const double* q = motion.fraction.data() + first;
      for (std::size_t j = 0; j < n; ++j) targets[j] = std::clamp(q[j], 0.0, 1.0) * length;
      sorted = std::is_sorted(targets, targets + n);
    } else {
      for (std::size_t j = 0; j < n; ++j) {
        sc.at[j] = locate_target(fraction(first + j), first + j, count, laps, length, true);
        targets[j] = sc.at[j].within;
      }
      sorted = std::is_sorted(targets, targets + n);
    }
    const std::span<const double> in(targets, n);
    const std::span<Sample<D>> out(sc.samples.data(), n);
    if (fast) {
      if (sorted) {
        inverse->place_sorted(in, out);
      } else {
        FastPlacer<D> placer(*inverse);
        for (std::size_t j = 0; j < n; ++j) out[j] = placer.place(in[j]);
      }
      // The fast method's s is the target, within the certified bound; --verify measures it.
      if (verify)
        for (std::size_t j = 0; j < n; ++j) out[j].s = table.length_at(SegmentParam{out[j].segment, out[j].t});
    } else if (sorted) {
      place_exact_sorted<D>(table, in, out);
    } else {
      ExactPlacer<D> placer(table);
      for (std::size_t j = 0; j < n; ++j) out[j] = placer.place(in[j]);
    }
    double worst = 0.0;  // (the fast method's s is the target unless verified)
    if (!fast || verify)
      for (std::size_t j = 0; j < n; ++j) worst = std::max(worst, std::fabs(out[j].s - out[j].target));
    if (columns)
      for (std::size_t j = 0; j < n; ++j) {
        Extras<D> x;
        add_extras(first + j + 1, closed ? sc.at[j] : Placement{out[j].target, out[j].target, 1}, out[j], x);
        columns->set(offset + j, first + j + 1, out[j], x);
      }
    return worst;
  };
  // Without --verify the fast method's own error is its certified bound.
  const double measured = emit(count, set, selection, pool, sink, fill);
  const double max_error = fast && !verify ? inverse->error_bound() : measured;

  nlohmann::json j = path.summary();
  j["rule"] = rule_summary(spec, plan);
  j["method"] = method_name(spec.method.method);
  if (fast)
    j["fast"] = {{"tolerance_rel_step", spec.method.tolerance},
                 {"verified", verify},
                 {"error_bound", inverse->error_bound()},
                 {"error_bound_rel_step", inverse->error_bound() / step},
                 {"pieces", inverse->piece_count()},
                 {"build_ms", t_fast_build}};
  j["count"] = count;
  j["length"] = length;
  j["threads"] = pool.size();
  if (laps > 1) j["laps"] = laps;
  j["time"] = time_summary(spec, plan);
  j["max_abs_s_error"] = max_error;
  j["max_rel_step_error"] = max_error / step;
  j["timings_ms"] = {{"fit", path.fit_ms()}, {"arc_length_table", path.table_ms()}, {"rule", t_rule}, {"place", ms_since(t0)}};
  return j;
}

/// The paper's method: the whole walk first (it is sequential and needs the end correction),
/// then the samples in chunks.
nlohmann::json run_paper(const SampleSpec& spec, const Plan& plan, const Path& path, const Fitted<2>& f,
                         SampleSink& sink) {
  const std::size_t count = plan.count;
  if (spec.laps > 1) usage_error("--laps needs --method exact (the paper's method runs once from P_1 to P_n)");
  const ColumnSet set{2, false, plan.duration.has_value()};
  const std::vector<Column> selection = output_columns(spec, set);
  const ArcLengthTable<2>& table = f.table;
  const PaperOptions& opt = spec.method.paper;
  auto t0 = Clock::now();
  const Motion motion = build_motion(spec, plan, f);
  if (!motion.forward_over_path())
    throw Error(ErrorCode::bad_rule_input, std::string("the paper's method needs positions that never decrease and run "
                                                       "from P_1 to P_n; this ") +
                                               rule_name(spec.rule) +
                                               " rule goes backwards or does not start at 0 and end at 1 (use --method exact)");
  const std::vector<double>& u = motion.fraction;
  const PaperResult res = place_paper(table, u, opt);
  const double t_place = ms_since(t0);
  // The accuracy is measured against the exact realization of the same positions u (for
  // the curvature rule, those of the chosen axis: the placement error, not the rule's).
  const PaperAccuracy acc = paper_accuracy(table, u, res);
  nlohmann::json j = path.summary();
  j["rule"] = rule_summary(spec, plan);
  j["method"] = "paper";
  j["count"] = count;
  j["length"] = table.path_length();
  j["time"] = time_summary(spec, plan, "central differences of the paper method's s");
  j["paper"] = {{"m1", opt.m1},
                {"length_axis", names::name_of(names::lengths, opt.length)},
                {"carry", names::name_of(names::carries, opt.carry)},
                {"correction", names::name_of(names::corrections, opt.correction)},
                {"grad", names::name_of(names::gradients, opt.gradient)},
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
  // The walk may run past P_n (the paper extrapolates the last cubic); past more than a
  // segment's length the end correction moves the samples far: say so.
  const CubicSpline<2>& spline = f.spline;
  const std::size_t n = spline.path_segment_count();
  const double segment = table.segment_length(n < spline.segments().size() ? n : n - 1);
  const double overrun = res.raw_end_overshoot * table.path_length();
  if (overrun > segment) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the paper's method ran past P_n by %.3g %% of the path length (%.3g times the last segment) "
                  "before its end correction took the samples back; see paper.max_rel_spacing_error",
                  100.0 * res.raw_end_overshoot, overrun / segment);
    j["warnings"] = {text};
  }
  j["timings_ms"] = {{"fit", path.fit_ms() + path.table_ms()}, {"place", t_place}};

  const double dt = plan.duration ? *plan.duration / static_cast<double>(count - 1) : 1.0;
  WorkerPool pool(workers_for(spec.threads, count));  // the sink's prepare() on several
  const auto fill = [&](unsigned, std::size_t first, std::size_t m, ChunkColumns* columns, std::size_t offset) {
    if (!columns) return 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t k = first + i;  // 0-based
      const Sample<2>& s = res.samples[k];
      Extras<2> x;
      if (plan.duration) {
        const auto s_of = [&](std::size_t q) { return res.samples[q].s; };
        if (plan.spacing > 0.0) {
          const auto time_of = [&](std::size_t q) { return *plan.duration * u[q]; };
          x.time = time_of(k);
          std::tie(x.speed, x.accel) = differenced_uneven(s_of, time_of, k, count);
        } else {
          x.time = *plan.duration * (static_cast<double>(k) / static_cast<double>(count - 1));
          std::tie(x.speed, x.accel) = differenced(s_of, k, count, dt);
        }
        x.velocity = unit_tangent(spline, s) * x.speed;
      }
      columns->set(offset + i, k + 1, s, x);
    }
    return 0.0;
  };
  (void)emit(count, set, selection, pool, sink, fill);
  return j;
}

void require_planar(const Path& path) {
  if (path.dimension() != 2)
    usage_error(path.source() + ": the paper's method (its implicit form, eq. (2), needs 2D; use --method exact) is "
                                "defined for planar curves only; this input is 3D");
}

nlohmann::json run_planned(const SampleSpec& spec, Plan&& unspaced, const Path& path, SampleSink& sink) {
  const Plan plan = with_spacing(spec, std::move(unspaced), path.length() * static_cast<double>(spec.laps));
  if (spec.method.method == Method::paper) {
    require_planar(path);
    return path.visit([&](const auto& f) -> nlohmann::json {
      if constexpr (std::decay_t<decltype(f.spline)>::dimension == 2) return run_paper(spec, plan, path, f, sink);
      else return {};
    });
  }
  return path.visit([&](const auto& f) { return run_walk(spec, plan, path, f, sink); });
}

}  // namespace

std::size_t sample_count(const SampleSpec& spec, const Path& path) {
  if (!spec.spacing) return sample_count(spec);
  return with_spacing(spec, make_plan(spec), path.length() * static_cast<double>(spec.laps)).count;
}

std::size_t sample_count(const SampleSpec& spec) {
  if (spec.spacing) usage_error("--spacing gives the count with the path: job::sample_count(spec, path)");
  std::optional<std::size_t> count;
  std::string source;
  const auto agree = [&](std::size_t m, const std::string& from) {
    if (count && *count != m)
      usage_error(source + " gives " + std::to_string(*count) + " samples but " + from + " gives " + std::to_string(m));
    count = m;
    source = from;
  };
  if (spec.count) agree(*spec.count, "--count " + std::to_string(*spec.count));
  if (const NumberColumn* file = rule_file(spec.rule))
    agree(std::holds_alternative<IncrementsRule>(spec.rule) ? file->size() + 1 : file->size(), file->source);
  if (spec.duration && spec.fps) {
    const double frames = std::round(*spec.duration * *spec.fps);
    if (!(frames >= 1.0)) usage_error("--duration x --fps gives fewer than 2 samples");
    if (frames >= static_cast<double>(max_sample_count))
      usage_error("--duration x --fps gives too many samples (at most 10^9)");
    agree(static_cast<std::size_t>(frames) + 1, "--duration x --fps (M = round(D F) + 1)");
  }
  if (!count) usage_error("how many samples? give --count M, --spacing D, or --duration and --fps (or a rule file)");
  return *count;
}

void validate(const SampleSpec& spec) { (void)make_plan(spec); }

nlohmann::json run_sample(const SampleSpec& spec, const PointData& points, SampleSink& sink) {
  if (spec.method.method == Method::paper && points.dimension == 3)
    usage_error(points.source + ": the paper's method (its implicit form, eq. (2), needs 2D; use --method exact) is "
                                "defined for planar curves only; this input is 3D");
  Plan plan = make_plan(spec);
  const Path path(points, spec.fit, spec.threads);
  return run_planned(spec, std::move(plan), path, sink);
}

nlohmann::json run_sample(const SampleSpec& spec, const Path& path, SampleSink& sink) {
  if (spec.method.method == Method::paper) require_planar(path);
  return run_planned(spec, make_plan(spec), path, sink);
}

}  // namespace splinepace::job
