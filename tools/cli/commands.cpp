#include "commands.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <string_view>

#include "splinepace/io/numbers.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/samples.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/splinepace.hpp"

namespace splinepace::cli {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

[[noreturn]] void usage_error(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

const std::map<std::string, Parameterization> kParams{
    {"chord", Parameterization::chord}, {"centripetal", Parameterization::centripetal},
    {"uniform", Parameterization::uniform}};
const std::map<std::string, EndCondition> kEnds{{"natural", EndCondition::natural},
                                               {"clamped", EndCondition::clamped},
                                               {"periodic", EndCondition::periodic},
                                               {"not-a-knot", EndCondition::not_a_knot}};
const std::map<std::string, ExtraPoint> kExtras{
    {"none", ExtraPoint::none}, {"last", ExtraPoint::last}, {"reflect", ExtraPoint::reflect}};

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

void add_spline_options(CLI::App& cmd, SplineArgs& a) {
  cmd.add_option("--in", a.in, "input points: CSV (x,y[,z]) or JSON {\"points\": [...]}; - for stdin")->required();
  cmd.add_option("--param", a.param, "parameterization: chord (default, the paper's), centripetal, uniform")
      ->check(CLI::IsMember(keys(kParams)));
  cmd.add_option("--end", a.end, "end condition: natural (default), clamped, periodic, not-a-knot")
      ->check(CLI::IsMember(keys(kEnds)));
  cmd.add_option("--extra", a.extra,
                 "the paper's additional point: none (default), last (the last input row), reflect (2 P_n - P_n-1)")
      ->check(CLI::IsMember(keys(kExtras)));
  cmd.add_option("--start-tangent", a.start_tangent, "clamped start tangent dP/dtau as X,Y[,Z]");
  cmd.add_option("--end-tangent", a.end_tangent, "clamped end tangent dP/dtau as X,Y[,Z]");
}

template <int D>
Vec<D> parse_vector(const std::string& text, const char* option) {
  Vec<D> v;
  std::size_t n = 0, start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view field(text.data() + start, (comma == std::string::npos ? text.size() : comma) - start);
    double x = 0;
    const auto r = std::from_chars(field.data(), field.data() + field.size(), x);
    if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(x))
      usage_error(std::string(option) + " " + io::quote_value(text) + ": " + io::quote_value(field) + " is not a finite number");
    if (n == D)
      usage_error(std::string(option) + " " + io::quote_value(text) + ": expected " + std::to_string(D) +
                  " comma-separated numbers for " + std::to_string(D) + "D data");
    v[n++] = x;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (n != D)
    usage_error(std::string(option) + " " + io::quote_value(text) + ": expected " + std::to_string(D) +
                " comma-separated numbers for " + std::to_string(D) + "D data");
  return v;
}

template <int D>
FitOptions<D> fit_options(const SplineArgs& a) {
  FitOptions<D> opt;
  opt.parameterization = kParams.at(a.param);
  opt.end = kEnds.at(a.end);
  opt.extra = kExtras.at(a.extra);
  if (!a.start_tangent.empty()) opt.start_tangent = parse_vector<D>(a.start_tangent, "--start-tangent");
  if (!a.end_tangent.empty()) opt.end_tangent = parse_vector<D>(a.end_tangent, "--end-tangent");
  if (opt.end == EndCondition::clamped && (!opt.start_tangent || !opt.end_tangent))
    usage_error("--end clamped needs --start-tangent X,Y[,Z] and --end-tangent X,Y[,Z]");
  if (opt.end != EndCondition::clamped && (opt.start_tangent || opt.end_tangent))
    usage_error("--start-tangent and --end-tangent need --end clamped");
  return opt;
}

/// Adds the file and line of the offending point to a library error.
[[noreturn]] void rethrow_located(const Error& e, const io::PointData& data) {
  if (e.code() == ErrorCode::invalid_argument) throw e;
  throw Error(e.code(), (e.item() ? data.where(*e.item()) : data.source) + ": " + e.what(), e.item());
}

template <int D>
CubicSpline<D> fit_from(const io::PointData& data, const SplineArgs& a) {
  const FitOptions<D> opt = fit_options<D>(a);
  const std::vector<Vec<D>> pts = data.points<D>();
  try {
    return fit_cubic_spline<D>(pts, opt);
  } catch (const Error& e) {
    rethrow_located(e, data);
  }
}

std::size_t parse_count(const std::string& text) {
  if (text.empty()) usage_error("--count is required");
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) || v != std::floor(v))
    usage_error("--count " + io::quote_value(text) + " is not a whole number");
  if (v < 2) usage_error("--count " + text + ": need at least 2 samples (the first and the last)");
  if (v > static_cast<double>(max_sample_count))
    usage_error("--count " + text + " is absurdly large (at most 10^9)");
  return static_cast<std::size_t>(v);
}

/// --format if given, else from the --out extension.
io::OutputFormat output_format(const SampleArgs& a) {
  if (a.format.empty()) return io::format_for_path(a.out);
  return a.format == "json" ? io::OutputFormat::json : io::OutputFormat::csv;
}

void refuse_overwriting_input(const std::string& in, const std::string& out) {
  if (io::same_file(in, out)) usage_error("--out " + out + " is the input file; refusing to overwrite it");
}

void require_planar(const io::PointData& data, const std::string& what) {
  if (data.dimension != 2)
    usage_error(data.source + ": " + what + " is defined for planar curves only; this input is 3D");
}

void write_json(const std::string& path, const nlohmann::json& doc) {
  io::OutputFile out(path);
  out.write(doc.dump(2) + "\n");
  out.commit();
}

/// Writes samples 1..count from `produce(k)` to --out (or, with --summary-only, produces
/// them all and prints only the summary); `summary()` is called after the last sample.
template <int D, class Produce, class Summary>
int emit_samples(const SampleArgs& a, std::size_t count, Produce produce, Summary summary) {
  if (a.summary_only) {
    for (std::size_t k = 1; k <= count; ++k) produce(k);
    std::cout << summary().dump(2) << "\n";
    return 0;
  }
  io::OutputFile out(a.out);
  io::SampleWriter<D> writer(out, output_format(a));
  for (std::size_t k = 1; k <= count; ++k) writer.write(k, produce(k));
  writer.finish(summary());
  out.commit();
  return 0;
}

/// What a rule needs before the spline is fitted: the sample count, and the file of a file
/// rule (--increments, --positions) read and validated, its errors naming the line.
struct RuleInput {
  std::size_t count = 0;
  std::optional<io::NumberColumn> file;
  std::vector<double> relative;  // the file rule's positions u_k
};

[[noreturn]] void rethrow_located(const Error& e, const io::NumberColumn& file, std::size_t value_index) {
  throw Error(e.code(), file.where(value_index) + ": " + e.what(), e.item());
}

RuleInput read_rule_input(const SampleArgs& a) {
  const bool by_increments = a.rule == "increments", by_positions = a.rule == "positions";
  if (by_increments != !a.increments.empty()) usage_error("--rule increments and --increments FILE go together");
  if (by_positions != !a.positions.empty()) usage_error("--rule positions and --positions FILE go together");
  if (a.rule != "curvature" && a.curv_measure != "length") usage_error("--curv-measure needs --rule curvature");
  RuleInput in;
  if (!by_increments && !by_positions) {
    in.count = parse_count(a.count);
    return in;
  }
  in.file = io::read_number_column(by_increments ? a.increments : a.positions);
  const io::NumberColumn& f = *in.file;
  if (by_increments) {
    try {
      in.relative = increments_positions(f.values);
      check_relative_positions(in.relative);
    } catch (const Error& e) {
      if (!e.item()) throw Error(e.code(), f.source + ": " + e.what());
      // Increment i gives position i + 1: an error at position j is the line of increment j - 1.
      const bool on_position = std::string_view(e.what()).find("relative position") != std::string_view::npos;
      rethrow_located(e, f, on_position ? *e.item() - 1 : *e.item());
    }
  } else {
    in.relative = f.values;
    try {
      check_relative_positions(in.relative);
    } catch (const Error& e) {
      if (!e.item()) throw Error(e.code(), f.source + ": " + e.what());
      rethrow_located(e, f, *e.item());
    }
  }
  in.count = in.relative.size();
  if (in.count > max_sample_count) usage_error(f.source + ": too many samples (at most 10^9)");
  if (!a.count.empty() && parse_count(a.count) != in.count)
    usage_error("--count " + a.count + " disagrees with " + f.source + ", which gives " + std::to_string(in.count) +
                " samples; leave --count out");
  return in;
}

CurvatureOptions curvature_options(const SampleArgs& a) {
  CurvatureOptions o;
  o.measure = a.curv_measure == "dt" ? CurvatureMeasure::parameter : CurvatureMeasure::length;
  return o;
}

/// The rule's relative positions u_1..u_M for the exact method (the curvature rule against
/// the exact arc length). Uniform is streamed instead and never gets here.
template <int D>
std::vector<double> exact_relative_positions(const SampleArgs& a, const RuleInput& in, const ArcLengthTable<D>& table) {
  if (a.rule == "curvature") return curvature_positions_exact(table, in.count, curvature_options(a));
  return in.relative;
}

/// The rule's relative positions for the paper's method (the curvature rule on the
/// sample-method-1 axis, paper-notes §2 step 3).
std::vector<double> paper_relative_positions(const SampleArgs& a, const RuleInput& in, const CubicSpline<2>& spline) {
  if (a.rule == "uniform") return uniform_positions(in.count);
  if (a.rule == "curvature") return curvature_positions_polyline(spline, a.m1, in.count, curvature_options(a));
  return in.relative;
}

/// The summary's description of the rule.
nlohmann::json rule_summary(const SampleArgs& a, const RuleInput& in) {
  nlohmann::json j{{"name", a.rule}};
  if (a.rule == "curvature") j["measure"] = a.curv_measure;
  if (in.file) j["file"] = in.file->source;
  return j;
}

template <int D>
nlohmann::json spline_summary(const io::PointData& data, const SplineArgs& a, const CubicSpline<D>& spline) {
  return {{"input", data.source},       {"dimension", D},
          {"points", data.size()},       {"segments", spline.path_segment_count()},
          {"closed", spline.closed()},   {"param", a.param},
          {"end", a.end},                {"extra", a.extra},
          {"tau_end", spline.path_end()}};
}

template <int D>
int run_sample(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, Clock::time_point t_start) {
  const RuleInput in = read_rule_input(a);
  const std::size_t count = in.count;
  if (!a.summary_only) refuse_overwriting_input(sa.in, a.out);
  const double t_read = ms_since(t_start);
  auto t0 = Clock::now();
  const CubicSpline<D> spline = fit_from<D>(data, sa);
  const double t_fit = ms_since(t0);
  t0 = Clock::now();
  const ArcLengthTable<D> table(spline);
  const double t_table = ms_since(t0);
  const double length = table.path_length();

  t0 = Clock::now();
  // Uniform targets are generated as they are placed (any count in constant memory); the
  // other rules give their positions first.
  const std::vector<double> targets =
      a.rule == "uniform" ? std::vector<double>{} : map_to_targets(exact_relative_positions(a, in, table), length);
  const double t_rule = ms_since(t0);
  t0 = Clock::now();
  ExactPlacer<D> placer(table);
  double max_abs_error = 0.0;
  auto place = [&](std::size_t k) {
    const Sample<D> s = placer.place(targets.empty() ? uniform_target(k, count, length) : targets[k - 1]);
    max_abs_error = std::max(max_abs_error, std::fabs(s.s - s.target));
    return s;
  };
  auto summary = [&] {
    nlohmann::json j = spline_summary(data, sa, spline);
    j["rule"] = rule_summary(a, in);
    j["method"] = a.method;
    j["count"] = count;
    j["length"] = length;
    j["max_abs_s_error"] = max_abs_error;
    j["max_rel_step_error"] = max_abs_error / (length / static_cast<double>(count - 1));
    j["timings_ms"] = {{"read", t_read},
                       {"fit", t_fit},
                       {"arc_length_table", t_table},
                       {"rule", t_rule},
                       {"place", ms_since(t0)}};
    return j;
  };
  return emit_samples<D>(a, count, place, summary);
}

/// --method paper: the whole walk runs first (it is sequential and needs the end
/// correction), then the samples are written.
int run_sample_paper(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, Clock::time_point t_start) {
  require_planar(data, "the paper's method (its implicit form, eq. (2), needs 2D; use --method exact)");
  const RuleInput in = read_rule_input(a);
  const std::size_t count = in.count;
  if (!a.summary_only) refuse_overwriting_input(sa.in, a.out);
  const double t_read = ms_since(t_start);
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
  const std::vector<double> u = paper_relative_positions(a, in, spline);
  const PaperResult res = place_paper(table, u, opt);
  const double t_place = ms_since(t0);
  // The accuracy is measured against the exact realization of the same positions u (for
  // the curvature rule, those of the polyline axis: the placement error, not the rule's).
  const PaperAccuracy acc = paper_accuracy(table, u, res);
  nlohmann::json j = spline_summary(data, sa, spline);
  j["rule"] = rule_summary(a, in);
  j["method"] = "paper";
  j["count"] = count;
  j["length"] = table.path_length();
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
  return emit_samples<2>(
      a, count, [&](std::size_t k) { return res.samples[k - 1]; }, [&] { return j; });
}

template <int D>
int run_measure(const io::PointData& data, const SplineArgs& sa, const MeasureArgs& a) {
  refuse_overwriting_input(sa.in, a.out);
  const CubicSpline<D> spline = fit_from<D>(data, sa);
  const ArcLengthTable<D> table(spline);
  nlohmann::json j = spline_summary(data, sa, spline);
  j["length"] = table.path_length();
  j["m1"] = a.m1;
  j["polyline_length"] = method1_length(spline, a.m1);
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    nlohmann::json s{{"segment", i + 1}, {"t_length", spline.segments()[i].h}, {"length", table.segment_length(i)}};
    if (i >= spline.path_segment_count()) s["runout"] = true;
    segs.push_back(std::move(s));
  }
  j["segments"] = std::move(segs);
  write_json(a.out, j);
  return 0;
}

int run_implicit(const io::PointData& data, const SplineArgs& sa, const ImplicitArgs& a) {
  refuse_overwriting_input(sa.in, a.out);
  require_planar(data, "the implicit form of [HN] eq. (2)");
  const CubicSpline<2> spline = fit_from<2>(data, sa);
  static constexpr const char* names[] = {"A", "B", "C", "D", "E", "F", "G", "H", "I", "J"};
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    const Segment<2>& seg = spline.segments()[i];
    const ImplicitCubic f = a.local ? implicitize_local(seg) : implicitize(seg);
    nlohmann::json j{{"segment", i + 1},
                     {"t_length", seg.h},
                     {"a", {seg.a[0][0], seg.a[1][0], seg.a[2][0], seg.a[3][0]}},
                     {"b", {seg.a[0][1], seg.a[1][1], seg.a[2][1], seg.a[3][1]}}};
    for (std::size_t k = 0; k < 10; ++k) j[names[k]] = f.coeff[k];
    if (a.local) j["origin"] = {f.origin[0], f.origin[1]};
    if (i >= spline.path_segment_count()) j["runout"] = true;
    segs.push_back(std::move(j));
  }
  write_json(a.out, {{"form", a.local ? "local" : "global"}, {"segments", std::move(segs)}});
  return 0;
}

}  // namespace

Commands::Commands(CLI::App& app) {
  sample_ = app.add_subcommand("sample", "place samples on the spline by a rule");
  add_spline_options(*sample_, spline_);
  sample_->add_option("--rule", sample_args_.rule,
                      "relative-position rule: uniform (constant speed, default), curvature (equal integral of K, "
                      "eq. 5, between samples), increments (--increments FILE), positions (--positions FILE)")
      ->check(CLI::IsMember({"uniform", "curvature", "increments", "positions"}));
  sample_->add_option("--count", sample_args_.count,
                      "number of samples M, first and last included (2..10^9); file rules take it from the file");
  sample_->add_option("--increments", sample_args_.increments,
                      "increments d_1..d_{M-1}, one per line: u_1 = 0, u_{k+1} = u_k + d_k (M = lines + 1)");
  sample_->add_option("--positions", sample_args_.positions, "relative positions u_1..u_M, one per line");
  sample_->add_option("--curv-measure", sample_args_.curv_measure,
                      "curvature rule: integrate K against length (default; the polyline axis for --method paper) "
                      "or dt (the parameter)")
      ->check(CLI::IsMember({"length", "dt"}));
  sample_->add_option("--method", sample_args_.method,
                      "realization: exact (to rounding, default) or paper (the paper's sample method 2, 2D)")
      ->check(CLI::IsMember({"exact", "paper"}));
  sample_->add_option("--m1", sample_args_.m1, "paper: sample method 1 points per segment (default 9)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  sample_->add_option("--length", sample_args_.length, "paper: length axis poly (default) or exact")
      ->check(CLI::IsMember({"poly", "exact"}));
  sample_->add_option("--carry", sample_args_.carry, "paper: distance carried past a data point: euclid (default), linear")
      ->check(CLI::IsMember({"euclid", "linear"}));
  sample_->add_option("--correction", sample_args_.correction, "paper: end correction param (default), index, none")
      ->check(CLI::IsMember({"param", "index", "none"}));
  sample_->add_option("--grad", sample_args_.grad, "paper: slope from implicit (default), implicit-local, parametric")
      ->check(CLI::IsMember({"implicit", "implicit-local", "parametric"}));
  sample_->add_option("--out", sample_args_.out, "output FILE.csv, FILE.json or - for stdout (default)");
  sample_->add_option("--format", sample_args_.format, "csv or json (default: from the --out extension, else csv)")
      ->check(CLI::IsMember({"csv", "json"}));
  sample_->add_flag("--summary-only", sample_args_.summary_only, "do all the work, print only the JSON summary");

  measure_ = app.add_subcommand("measure", "print the spline's exact and polyline lengths as JSON");
  add_spline_options(*measure_, spline_);
  measure_->add_option("--m1", measure_args_.m1, "sample method 1 density: points per segment (default 9)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  measure_->add_option("--out", measure_args_.out, "output JSON file or - for stdout (default)");

  implicit_ = app.add_subcommand("implicit", "print each segment's coefficients and the implicit form A..J of "
                                             "[HN] eq. (2) as JSON (2D only)");
  add_spline_options(*implicit_, spline_);
  implicit_->add_flag("--local", implicit_args_.local,
                      "segment start moved to the origin: F is then evaluated at (x - a0, y - b0)");
  implicit_->add_option("--out", implicit_args_.out, "output JSON file or - for stdout (default)");
}

int Commands::run() {
  const auto t_start = Clock::now();
  const io::PointData data = io::read_points(spline_.in);
  const bool three = data.dimension == 3;
  if (sample_->parsed() && sample_args_.method == "paper") return run_sample_paper(data, spline_, sample_args_, t_start);
  if (sample_->parsed())
    return three ? run_sample<3>(data, spline_, sample_args_, t_start)
                 : run_sample<2>(data, spline_, sample_args_, t_start);
  if (measure_->parsed())
    return three ? run_measure<3>(data, spline_, measure_args_) : run_measure<2>(data, spline_, measure_args_);
  if (implicit_->parsed()) return run_implicit(data, spline_, implicit_args_);
  return 2;
}

}  // namespace splinepace::cli
