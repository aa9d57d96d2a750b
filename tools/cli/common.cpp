#include "common.hpp"

#include <charconv>
#include <cmath>
#include <map>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/io/svg_path.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::cli {
namespace {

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

template <int D>
Vec<D> parse_vector(const std::string& text, const char* option) {
  Vec<D> v;
  std::size_t n = 0, start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view field(text.data() + start, (comma == std::string::npos ? text.size() : comma) - start);
    double x = 0;
    const auto r = detail::from_chars(field.data(), field.data() + field.size(), x);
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

}  // namespace

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void usage_error(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

void add_spline_options(CLI::App& cmd, SplineArgs& a) {
  cmd.add_option("--in", a.in,
                 "input: points as CSV (x,y[,z][,tension,continuity,bias]) or JSON {\"points\": [...]}, or an SVG "
                 "file (its path, --path-id); - for stdin");
  cmd.add_option("--curve", a.curve,
                 "the interpolant: natural (the paper's spline, default), catmull-rom, kochanek-bartels (TCB from the "
                 "CSV columns), bezier (a control polygon P0,C,C,P1,... or an SVG path)")
      ->check(CLI::IsMember({"natural", "catmull-rom", "kochanek-bartels", "bezier"}));
  cmd.add_option("--alpha", a.alpha, "Catmull-Rom / Kochanek-Bartels knot exponent: 0 uniform, 0.5 centripetal (default), 1 chordal")
      ->check(CLI::Range(0.0, 1.0));
  cmd.add_option("--svg-path", a.svg_path, "SVG path data (M, L, H, V, C, S, Q, T, Z) instead of --in; implies bezier");
  cmd.add_option("--path-id", a.path_id, "the id of the path to use in an SVG --in file");
  cmd.add_option("--subpath", a.subpath, "the subpath (1-based) of a path with several");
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
CubicSpline<D> fit_from(const io::PointData& data, const SplineArgs& a) {
  const std::vector<Vec<D>> pts = data.points<D>();
  if (a.curve != "natural") {
    // Other interpolants: open, or closed with --end periodic; no tangents. The additional
    // point is a run-out segment (with_run_out).
    if (a.end != "natural" && a.end != "periodic")
      usage_error("--curve " + a.curve + " takes --end natural (open) or periodic (closed) only");
    if (!a.start_tangent.empty() || !a.end_tangent.empty()) usage_error("end tangents belong to --curve natural");
    if (a.extra != "none" && a.end == "periodic") usage_error("--extra needs an open path (not --end periodic)");
    if (a.extra == "last" && a.curve == "bezier")
      usage_error("--extra last takes the last point as the additional one; a Bézier path ends on a segment: use --extra reflect");
    if (a.param != "chord") usage_error("--param belongs to --curve natural; Catmull-Rom uses --alpha");
  }
  const bool closed = a.end == "periodic";
  try {
    const ExtraPoint extra = kExtras.at(a.extra);
    if (a.curve == "catmull-rom") return with_run_out(fit_catmull_rom<D>(pts, a.alpha, closed), extra);
    if (a.curve == "kochanek-bartels") {
      std::vector<Tcb> tcb;
      for (std::size_t i = 0; i < data.tension.size(); ++i) tcb.push_back({data.tension[i], data.continuity[i], data.bias[i]});
      return with_run_out(fit_kochanek_bartels<D>(pts, tcb, a.alpha, closed), extra);
    }
    if (a.curve == "bezier") {
      if (closed) usage_error("--curve bezier closes by itself when the path ends where it starts; leave out --end");
      const auto segs = bezier_segments<D>(pts);
      return with_run_out(bezier_path<D>(segs), extra);
    }
    return fit_cubic_spline<D>(pts, fit_options<D>(a));
  } catch (const Error& e) {
    if (e.code() == ErrorCode::invalid_argument) throw;
    rethrow_located(e, data);
  }
}

io::PointData read_input(SplineArgs& a) {
  const bool svg_file = a.in.size() > 4 && a.in.compare(a.in.size() - 4, 4, ".svg") == 0;
  if (!a.svg_path.empty() && !a.in.empty()) usage_error("give --in or --svg-path, not both");
  if (a.svg_path.empty() && a.in.empty()) usage_error("--in FILE (or --svg-path DATA) is required");
  if (a.svg_path.empty() && !svg_file) {
    if (!a.path_id.empty() || a.subpath) usage_error("--path-id and --subpath belong to SVG input");
    return io::read_points(a.in);
  }
  if (a.curve != "natural" && a.curve != "bezier") usage_error("SVG paths are Bézier curves: leave out --curve or use bezier");
  a.curve = "bezier";
  const std::vector<BezierSegment<2>> segs = a.svg_path.empty() ? io::read_svg_file_path(a.in, a.path_id, a.subpath)
                                                                : io::parse_svg_path(a.svg_path, a.subpath);
  // The control polygon P0, C, C, P1, ... as points, for the same path through fit_from.
  io::PointData data;
  data.source = a.svg_path.empty() ? io::display_name(a.in) : "--svg-path";
  data.dimension = 2;
  const auto add = [&](const Vec2& p) {
    data.coords.push_back(p[0]);
    data.coords.push_back(p[1]);
    data.lines.push_back(0);
  };
  add(segs.front().p[0]);
  for (const auto& s : segs) add(s.p[1]), add(s.p[2]), add(s.p[3]);
  if (a.in.empty()) a.in = "--svg-path";
  return data;
}

std::size_t parse_count(const std::string& text) {
  if (text.empty()) usage_error("--count is required");
  double v = 0;
  const auto r = detail::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) || v != std::floor(v))
    usage_error("--count " + io::quote_value(text) + " is not a whole number");
  if (v < 2) usage_error("--count " + text + ": need at least 2 samples (the first and the last)");
  if (v > static_cast<double>(max_sample_count))
    usage_error("--count " + text + " is absurdly large (at most 10^9)");
  return static_cast<std::size_t>(v);
}

io::OutputFormat output_format(const std::string& out, const std::string& format) {
  if (format.empty()) return io::format_for_path(out);
  return format == "json" ? io::OutputFormat::json : io::OutputFormat::csv;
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

template <int D>
nlohmann::json spline_summary(const io::PointData& data, const SplineArgs& a, const CubicSpline<D>& spline) {
  nlohmann::json j{{"input", data.source},       {"dimension", D},
                   {"points", data.size()},       {"segments", spline.path_segment_count()},
                   {"closed", spline.closed()},   {"curve", a.curve},
                   {"end", a.end},                {"tau_end", spline.path_end()}};
  if (a.curve == "natural") j["param"] = a.param;
  j["extra"] = a.extra;
  if (a.curve == "catmull-rom" || a.curve == "kochanek-bartels") j["alpha"] = a.alpha;
  return j;
}

template CubicSpline<2> fit_from<2>(const io::PointData&, const SplineArgs&);
template CubicSpline<3> fit_from<3>(const io::PointData&, const SplineArgs&);
template nlohmann::json spline_summary<2>(const io::PointData&, const SplineArgs&, const CubicSpline<2>&);
template nlohmann::json spline_summary<3>(const io::PointData&, const SplineArgs&, const CubicSpline<3>&);

}  // namespace splinepace::cli
