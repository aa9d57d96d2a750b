// One sampling run: the plan (plan.cpp), the path's sampler (sampler.cpp), its blocks on a pool
// of workers chunk by chunk, the summary.
#include "splinepace/job/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "emit.hpp"
#include "names.hpp"
#include "plan.hpp"
#include "sampler.hpp"
#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"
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
         std::holds_alternative<EaseRule>(rule) || std::holds_alternative<SpeedRule>(rule) ||
         std::holds_alternative<LimitsRule>(rule);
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

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void require_planar(const Path& path) {
  if (path.dimension() != 2)
    usage_error(path.source() + ": the paper's method (its implicit form, eq. (2), needs 2D; use --method exact) is "
                                "defined for planar curves only; this input is 3D");
}

/// One path's run with its sampler: the blocks of each chunk on the pool's workers.
template <class Sampler, int D>
nlohmann::json run_with(const SampleSpec& spec, const Plan& plan, const Path& path, const Sampler& sampler,
                        SampleSink& sink, Clock::time_point t0) {
  const std::size_t count = sampler.count();
  WorkerPool pool(workers_for(spec.threads, count));
  std::vector<Scratch<D>> scratch(pool.size());
  const double measured = emit_path(count, sampler.columns(), output_columns(spec, sampler.columns()), pool, sink,
                                    [&](unsigned part, std::size_t first, std::size_t n, ChunkColumns* columns,
                                        std::size_t offset) {
                                      return sampler.fill(scratch[part], first, n, columns, offset);
                                    });
  nlohmann::json j = path.summary();
  j["rule"] = rule_summary(spec, plan);
  sampler.summarize(j, measured);
  j["threads"] = pool.size();
  if constexpr (std::is_same_v<Sampler, PaperSampler>)
    j["timings_ms"] = {{"fit", path.fit_ms() + path.table_ms()}, {"place", sampler.place_ms()}};
  else
    j["timings_ms"] = {{"fit", path.fit_ms()}, {"arc_length_table", path.table_ms()}, {"rule", sampler.rule_ms()},
                       {"place", ms_since(t0)}};
  return j;
}

nlohmann::json run_planned(const SampleSpec& spec, const Plan& plan, const Path& path, SampleSink& sink) {
  const Timing timing = timing_on(spec, plan, path.length() * static_cast<double>(spec.laps));
  const auto t0 = Clock::now();
  if (spec.method.method == Method::paper) {
    require_planar(path);
    return path.visit([&](const auto& f) -> nlohmann::json {
      if constexpr (std::decay_t<decltype(f.spline)>::dimension == 2)
        return run_with<PaperSampler, 2>(spec, plan, path, PaperSampler(spec, plan, timing, f), sink, t0);
      else return {};
    });
  }
  return path.visit([&](const auto& f) {
    constexpr int D = std::decay_t<decltype(f.spline)>::dimension;
    return run_with<WalkSampler<D>, D>(spec, plan, path, WalkSampler<D>(spec, plan, timing, f), sink, t0);
  });
}

}  // namespace

std::size_t sample_count(const SampleSpec& spec, const Path& path) {
  if (const auto* r = std::get_if<LimitsRule>(&spec.rule); r && !spec.count) {
    const double T = path.visit([&](const auto& f) { return TimeOptimalProfile(f.table, r->limits, spec.laps).duration(); });
    return fps_sample_count(T, *spec.fps);
  }
  if (!spec.spacing) return sample_count(spec);
  return timing_on(spec, make_plan(spec), path.length() * static_cast<double>(spec.laps)).count;
}

std::size_t sample_count(const SampleSpec& spec) {
  if (spec.spacing) usage_error("--spacing gives the count with the path: job::sample_count(spec, path)");
  if (std::holds_alternative<LimitsRule>(spec.rule)) {
    if (spec.count) return *spec.count;
    usage_error("--rule limits with --fps gives the count with the path: job::sample_count(spec, path)");
  }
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

std::vector<Column> sample_columns(const SampleSpec& spec, int dimension, bool many) {
  return output_columns(spec, run_columns(spec, dimension, many));
}

nlohmann::json run_sample(const SampleSpec& spec, const PointData& points, SampleSink& sink) {
  if (spec.method.method == Method::paper && points.dimension == 3)
    usage_error(points.source + ": the paper's method (its implicit form, eq. (2), needs 2D; use --method exact) is "
                                "defined for planar curves only; this input is 3D");
  const Plan plan = make_plan(spec);
  const Path path(points, spec.fit, spec.threads);
  return run_planned(spec, plan, path, sink);
}

nlohmann::json run_sample(const SampleSpec& spec, const Path& path, SampleSink& sink) {
  if (spec.method.method == Method::paper) require_planar(path);
  return run_planned(spec, make_plan(spec), path, sink);
}

}  // namespace splinepace::job
