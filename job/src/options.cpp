// Option text -> SampleSpec: the checks and messages of the command, for every front end.
#include "splinepace/job/options.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "names.hpp"
#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"
#include "splinepace/job/run.hpp"
#include "usage.hpp"

namespace splinepace::job {
namespace {

constexpr OptionInfo kIn{"in", "FILE", group_input,
                         "points as CSV (x,y[,z][,tension,continuity,bias]) or JSON {\"points\": [...]}, or an SVG "
                         "file (its path, --path-id); - for stdin; many paths: a CSV with --group-by, or NDJSON "
                         "(.ndjson: {\"id\": ..., \"points\": [...]} per line)"};
constexpr OptionInfo kSvgPath{"svg-path", "DATA", group_input,
                              "SVG path data (M, L, H, V, C, S, Q, T, Z) instead of --in; implies --curve bezier"};
constexpr OptionInfo kPathId{"path-id", "ID", group_input, "the id of the path to use in an SVG --in file"};
constexpr OptionInfo kCoords{"coords", "X,Y[,Z]", group_input,
                             "the CSV columns that hold the coordinates, by header name (e.g. lon,lat); the other "
                             "columns are then ignored"};
constexpr OptionInfo kSubpath{"subpath", "N", group_input, "the subpath (1-based) of a path with several"};
constexpr OptionInfo kCurve{"curve", "NAME", group_curve,
                            "natural (the paper's spline, default), catmull-rom, kochanek-bartels (TCB from the CSV "
                            "columns), bezier (a control polygon P0,C,C,P1,... or an SVG path)"};
constexpr OptionInfo kAlpha{"alpha", "A", group_curve,
                            "Catmull-Rom / Kochanek-Bartels knot exponent: 0 uniform, 0.5 centripetal (default), 1 chordal"};
constexpr OptionInfo kParam{"param", "NAME", group_curve,
                            "the natural spline's knot intervals: chord (default, the paper's), centripetal, uniform"};
constexpr OptionInfo kEnd{"end", "NAME", group_curve, "end condition: natural (default), clamped, periodic, not-a-knot"};
constexpr OptionInfo kExtra{"extra", "NAME", group_curve,
                            "the paper's additional point: none (default), last (the last input row is it), reflect "
                            "(2 P_n - P_n-1)"};
constexpr OptionInfo kStartTangent{"start-tangent", "X,Y[,Z]", group_curve, "clamped start tangent dP/dtau"};
constexpr OptionInfo kEndTangent{"end-tangent", "X,Y[,Z]", group_curve, "clamped end tangent dP/dtau"};

const std::vector<OptionInfo>& fit_table() {
  static const std::vector<OptionInfo> t{kIn,    kSvgPath, kPathId, kSubpath,      kCoords,    kCurve,
                                         kAlpha, kParam,   kEnd,    kExtra,        kStartTangent, kEndTangent};
  return t;
}

using Given = std::map<std::string, std::string>;

/// The options as a map, refusing names that `table` does not have.
Given collect(const OptionList& options, const std::vector<OptionInfo>& table) {
  Given g;
  for (const auto& [name, value] : options) {
    bool known = false;
    for (const OptionInfo& o : table) known = known || name == o.name;
    if (!known) usage_error("unknown option --" + name + " (see --help)");
    g[name] = value;
  }
  return g;
}

const std::string* find(const Given& g, const char* name) {
  const auto it = g.find(name);
  return it == g.end() ? nullptr : &it->second;
}

/// A value quoted for a message: at most 40 characters.
std::string quote(std::string_view text) {
  std::string q = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i)
    q += static_cast<unsigned char>(text[i]) < 32 || static_cast<unsigned char>(text[i]) == 127 ? '?' : text[i];
  return q + (text.size() > 40 ? "...'" : "'");
}

template <class E, std::size_t N>
E choose(const Given& g, const char* option, const names::Choices<E, N>& choices, E fallback) {
  const std::string* v = find(g, option);
  if (!v) return fallback;
  for (const auto& [name, value] : choices)
    if (*v == name) return value;
  usage_error(std::string("--") + option + " " + quote(*v) + " is not one of " + names::listed(choices));
}

std::optional<double> number(const Given& g, const char* option) {
  const std::string* v = find(g, option);
  if (!v) return std::nullopt;
  return parse_number(std::string("--") + option, *v);
}

/// A comma-separated list of finite numbers, the value of `option` (for its messages).
std::vector<double> numbers_in(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string field = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double x = 0;
    const auto r = detail::from_chars(field.data(), field.data() + field.size(), x);
    if (field.empty() || r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(x))
      usage_error(option + " " + quote(text) + ": " + quote(field) + " is not a finite number");
    out.push_back(x);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<double> number_list(const Given& g, const char* option) {
  const std::string* v = find(g, option);
  return v ? numbers_in(std::string("--") + option, *v) : std::vector<double>{};
}

/// A flag (no value): given or not.
bool flag(const Given& g, const char* option) {
  const std::string* v = find(g, option);
  if (!v) return false;
  if (*v != "true" && *v != "false") usage_error(std::string("--") + option + " takes no value");
  return *v == "true";
}

InputSpec input_of(const Given& g) {
  InputSpec in;
  if (const auto* v = find(g, "in")) in.in = *v;
  if (const auto* v = find(g, "svg-path")) in.svg_path = *v;
  if (const auto* v = find(g, "path-id")) in.path_id = *v;
  if (const auto* v = find(g, "subpath")) in.subpath = parse_whole("--subpath", *v, 1, 1000000);
  if (const auto* v = find(g, "coords")) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = v->find(',', start);
      in.coords.push_back(v->substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (in.coords.back().empty()) usage_error("--coords " + quote(*v) + ": an empty column name");
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (in.coords.size() != 2 && in.coords.size() != 3)
      usage_error("--coords " + quote(*v) + ": name 2 or 3 columns (x,y or x,y,z)");
  }
  return in;
}

FitSpec fit_of(const Given& g) {
  FitSpec f;
  f.curve = choose(g, "curve", names::curves, Curve::natural);
  f.param = choose(g, "param", names::params, Parameterization::chord);
  f.end = choose(g, "end", names::ends, EndCondition::natural);
  f.extra = choose(g, "extra", names::extras, ExtraPoint::none);
  f.start_tangent = number_list(g, "start-tangent");
  f.end_tangent = number_list(g, "end-tangent");
  if (const auto a = number(g, "alpha")) f.alpha = *a;
  return f;
}

/// Rule options that belong to one rule only are refused with the others.
Rule rule_of(const Given& g, const OptionInputs& inputs) {
  const std::string rule = find(g, "rule") ? *find(g, "rule") : "uniform";
  bool known = false;
  for (const char* r : names::rules) known = known || rule == r;
  if (!known) usage_error("--rule " + quote(rule) + " is not one of " + names::listed(names::rules));
  const auto only = [&](const char* option, const char* owner) {
    if (find(g, option) && rule != owner) usage_error(std::string("--") + option + " needs --rule " + owner);
  };
  only("positions", "positions");
  only("increments", "increments");
  only("increments-expr", "increments");
  only("v0", "accel");
  only("v1", "accel");
  only("ease", "ease");
  only("speed-expr", "speed");
  only("features", "speed");
  for (const char* o : {"v-max", "a-max", "a-normal", "j-max", "axis-v-max", "axis-a-max", "v-start", "v-end"})
    only(o, "limits");
  only("curv-measure", "curvature");
  only("measure", "curvature");
  only("floor", "curvature");
  only("axis", "curvature");
  if (rule == "uniform") return UniformRule{};
  if (rule == "accel") return AccelRule{number(g, "v0").value_or(0.0), number(g, "v1").value_or(1.0)};
  if (rule == "ease") {
    const std::string* e = find(g, "ease");
    if (!e) usage_error("--rule ease needs --ease NAME (a CSS easing function)");
    return EaseRule{*e};
  }
  if (rule == "speed") {
    SpeedRule s;
    const std::string* e = find(g, "speed-expr");
    if (e && inputs.speed) usage_error("--speed-expr and a speed function are two speeds: give one");
    if (!e && !inputs.speed) usage_error("--rule speed needs --speed-expr EXPR");
    if (e) s.expression = *e;
    s.function = inputs.speed;
    if (const std::string* f = find(g, "features")) s.features = inputs.features(*f);
    return s;
  }
  if (rule == "curvature") {
    CurvatureRule c;
    c.options.quantity = choose(g, "measure", names::quantities, CurvatureQuantity::K);
    c.options.measure = choose(g, "curv-measure", names::measures, CurvatureMeasure::length);
    c.options.floor = number(g, "floor").value_or(0.0);
    if (const std::string* a = find(g, "axis")) {
      if (*a != "polyline" && *a != "exact") usage_error("--axis " + quote(*a) + " is not one of polyline, exact");
      c.polyline_axis = *a == "polyline";
    }
    return c;
  }
  if (rule == "increments") {
    const std::string* file = find(g, "increments");
    const std::string* expr = find(g, "increments-expr");
    if (!file == !expr) usage_error("--rule increments needs one of --increments FILE and --increments-expr EXPR");
    IncrementsRule r;
    if (file) r.values = inputs.numbers(*file);
    else r.expression = *expr;
    return r;
  }
  if (rule == "limits") {
    LimitsRule r;
    const auto v = number(g, "v-max");
    if (!v) usage_error("--rule limits needs --v-max V and an acceleration limit (--a-max or --axis-a-max)");
    r.limits.v_max = *v;
    r.limits.a_max = number(g, "a-max");
    r.limits.a_normal = number(g, "a-normal");
    r.limits.j_max = number(g, "j-max");
    r.limits.axis_v_max = number_list(g, "axis-v-max");
    r.limits.axis_a_max = number_list(g, "axis-a-max");
    r.limits.v_start = number(g, "v-start").value_or(0.0);
    r.limits.v_end = number(g, "v-end").value_or(0.0);
    if (!r.limits.a_max && r.limits.axis_a_max.empty())
      usage_error("--rule limits needs an acceleration limit: --a-max A or --axis-a-max X,Y[,Z]");
    for (const auto& [name, value] :
         {std::pair{"v-max", std::optional<double>(r.limits.v_max)}, std::pair{"a-max", r.limits.a_max},
          std::pair{"a-normal", r.limits.a_normal}, std::pair{"j-max", r.limits.j_max}})
      if (value && !(*value > 0.0)) usage_error(std::string("--") + name + " " + short_number(*value) + " must be > 0");
    for (const auto& [name, list] : {std::pair{"axis-v-max", &r.limits.axis_v_max}, std::pair{"axis-a-max", &r.limits.axis_a_max}})
      for (const double x : *list)
        if (!(x > 0.0)) usage_error(std::string("--") + name + ": every limit must be > 0 (got " + short_number(x) + ")");
    for (const auto& [name, value] : {std::pair{"v-start", r.limits.v_start}, std::pair{"v-end", r.limits.v_end}})
      if (!(value >= 0.0)) usage_error(std::string("--") + name + " " + short_number(value) + " must be >= 0");
    return r;
  }
  const std::string* file = find(g, "positions");
  if (!file) usage_error("--rule positions needs --positions FILE");
  return PositionsRule{inputs.numbers(*file)};
}

/// Options that do not apply to the run are refused, with the reason: one rule for all.
void refuse_what_does_not_apply(const Given& g, const SampleSpec& spec, bool many) {
  const bool paper = spec.method.method == Method::paper, fast = spec.method.method == Method::fast;
  for (const char* o : {"length", "carry", "correction", "grad"})
    if (find(g, o) && !paper) usage_error(std::string("--") + o + " is the paper's method's: it needs --method paper");
  const auto* curvature = std::get_if<CurvatureRule>(&spec.rule);
  const bool polyline = curvature && curvature->polyline_axis.value_or(paper);
  if (find(g, "m1") && !paper && !polyline)
    usage_error("--m1 sets the paper's polyline length axis: it needs --method paper or --rule curvature --axis polyline");
  if (find(g, "tolerance") && !fast) usage_error("--tolerance is the fast method's bound: it needs --method fast");
  if (find(g, "on-error") && !many && !many_paths(spec.input))
    usage_error("--on-error is for many paths: it needs --group-by ID or an NDJSON --in file");
  if (!spec.input.group_by.empty() && !spec.input.svg_path.empty())
    usage_error("--group-by groups the rows of a CSV file; --svg-path is one path");
  if (find(g, "alpha") && spec.fit.curve != Curve::catmull_rom && spec.fit.curve != Curve::kochanek_bartels)
    usage_error("--alpha is the Catmull-Rom and Kochanek-Bartels knot exponent: it needs --curve catmull-rom or "
                "kochanek-bartels");
}

/// X,Y,Z as a vector of three finite numbers, not all zero.
Vec3 vector_of(const std::string& option, const std::string& text) {
  const std::vector<double> n = numbers_in(option, text);
  if (n.size() != 3) usage_error(option + " " + quote(text) + ": give X,Y,Z");
  const Vec3 v{{n[0], n[1], n[2]}};
  if (!(norm(v) > 0.0)) usage_error(option + " " + quote(text) + ": the vector has zero length");
  return v;
}

/// --axes A:forward,B:up[,C:side]: signed axes (x, -z, ...); side, if given, must be forward x up.
void axes_of(const std::string& text, FrameSpec& f) {
  const std::string option = "--axes " + quote(text);
  std::optional<Vec3> forward, up, side;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t colon = item.find(':');
    std::string axis = item.substr(0, colon), role = colon == std::string::npos ? "" : item.substr(colon + 1);
    double sign = 1.0;
    if (!axis.empty() && (axis[0] == '-' || axis[0] == '+')) sign = axis[0] == '-' ? -1.0 : 1.0, axis.erase(0, 1);
    if (axis != "x" && axis != "y" && axis != "z")
      usage_error(option + ": " + quote(item) + " is not AXIS:ROLE with AXIS one of x, y, z, -x, -y, -z");
    Vec3 v{};
    v[static_cast<std::size_t>(axis[0] - 'x')] = sign;
    std::optional<Vec3>* slot = role == "forward" ? &forward : role == "up" ? &up : role == "side" ? &side : nullptr;
    if (!slot) usage_error(option + ": " + quote(item) + ": the roles are forward, up and side");
    if (*slot) usage_error(option + ": " + role + " is named twice");
    *slot = v;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (!forward || !up) usage_error(option + ": name the forward and the up axis (x:forward,z:up)");
  if (std::fabs(dot(*forward, *up)) > 0.0) usage_error(option + ": forward and up name the same axis");
  if (side && norm(*side - cross(*forward, *up)) > 0.0)
    usage_error(option + ": that side makes a left-handed frame (side must be forward x up)");
  f.forward_axis = *forward;
  f.up_axis = *up;
}

FrameSpec frame_of(const Given& g) {
  FrameSpec f;
  const std::string* frame = find(g, "frame");
  if (frame) {
    if (*frame == "rmf") f.mode = FrameMode::rmf;
    else if (*frame == "frenet") f.mode = FrameMode::frenet;
    else if (frame->rfind("up:", 0) == 0) f.mode = FrameMode::up, f.up = vector_of("--frame", frame->substr(3));
    else usage_error("--frame " + quote(*frame) + " is not one of rmf, frenet, up:X,Y,Z");
  }
  for (const char* o : {"up", "closed-twist", "roll-expr", "axes", "frame-vectors"})
    if (find(g, o) && !frame) usage_error(std::string("--") + o + " is for frames: it needs --frame");
  if (const std::string* v = find(g, "up")) {
    if (f.mode != FrameMode::rmf)
      usage_error("--up is the rotation-minimizing frame's first up: it needs --frame rmf (--frame up:X,Y,Z gives "
                  "its own)");
    f.up = vector_of("--up", *v);
  }
  if (find(g, "closed-twist") && f.mode != FrameMode::rmf)
    usage_error("--closed-twist corrects the rotation-minimizing frame's seam: it needs --frame rmf");
  f.closed_twist = choose(g, "closed-twist", names::closed_twists, ClosedTwist::distribute);
  if (const std::string* v = find(g, "roll-expr")) {
    if (v->empty()) usage_error("--roll-expr needs an expression");
    f.roll_expr = *v;
  }
  if (const std::string* v = find(g, "axes")) axes_of(*v, f);
  f.vectors = flag(g, "frame-vectors");
  return f;
}

MethodSpec method_of(const Given& g) {
  MethodSpec m;
  m.method = choose(g, "method", names::methods, Method::exact);
  if (const auto t = number(g, "tolerance")) m.tolerance = *t;
  m.verify = flag(g, "verify");
  if (m.verify && m.method != Method::fast)
    usage_error("--verify needs --method fast (the exact method's s is measured, the paper's is its own)");
  if (const auto* v = find(g, "m1")) m.paper.m1 = parse_whole("--m1", *v, 1, 1000000);
  m.paper.length = choose(g, "length", names::lengths, LengthAxis::polyline);
  m.paper.carry = choose(g, "carry", names::carries, Carry::euclid);
  m.paper.correction = choose(g, "correction", names::corrections, Correction::param);
  m.paper.gradient = choose(g, "grad", names::gradients, Gradient::implicit);
  return m;
}

}  // namespace

double parse_number(const std::string& option, const std::string& text) {
  double v = 0;
  const auto r = detail::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    usage_error(option + " " + quote(text) + " is not a finite number");
  return v;
}

std::size_t parse_whole(const std::string& option, const std::string& text, std::size_t lo, std::size_t hi) {
  double v = 0;
  const auto r = detail::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v) ||
      v != std::floor(v))
    usage_error(option + " " + quote(text) + " is not a whole number");
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    usage_error(option + " " + text + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<std::size_t>(v);
}

const std::vector<OptionInfo>& sample_options() {
  static const std::vector<OptionInfo> t = [] {
    std::vector<OptionInfo> o = fit_table();
    const std::vector<OptionInfo> more{
        {"group-by", "ID", group_input,
         "many paths: the CSV column (long format: ID,x,y[,z], a path's rows together) or NDJSON key that holds each "
         "path's id; the output gains it as its first column"},
        {"rule", "NAME", group_rule,
         "uniform (constant speed, default), accel, ease, speed, curvature, increments, positions, limits"},
        {"count", "M", group_rule,
         "samples M, first and last included (2..10^9); or --spacing, a rule file, --duration with --fps"},
        {"spacing", "D", group_rule,
         "a sample every D units of arc length from P_1 (constant speed), the last at P_n: the last interval "
         "shorter, or with --spacing-fit D adjusted to divide the path evenly"},
        {"spacing-fit", "", group_rule, "with --spacing: adjust D so that the path divides into equal intervals"},
        {"v-max", "V", group_rule, "limits: the largest speed (length units per second)"},
        {"a-max", "A", group_rule, "limits: the largest tangential acceleration"},
        {"a-normal", "A", group_rule, "limits: the largest normal (centripetal) acceleration v^2 kappa (default --a-max)"},
        {"j-max", "J", group_rule,
         "limits: the largest jerk d a_t/dt (an S-curve: the moving average of a tighter profile; not time-optimal, "
         "the summary gives the J-free time beside it)"},
        {"axis-v-max", "X,Y[,Z]", group_rule, "limits: the largest velocity along each axis"},
        {"axis-a-max", "X,Y[,Z]", group_rule, "limits: the largest acceleration along each axis"},
        {"v-start", "V", group_rule, "limits: the speed at the start (default 0)"},
        {"v-end", "V", group_rule, "limits: the speed at the end (default 0)"},
        {"v0", "V", group_rule, "accel: speed at the start (relative units, default 0)"},
        {"v1", "V", group_rule, "accel: speed at the end (relative units, default 1)"},
        {"ease", "NAME", group_rule,
         "ease: a CSS easing function: linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(x1,y1,x2,y2), "
         "steps(n[,jump-start|jump-end|jump-none|jump-both|start|end]), step-start, step-end, linear(y [p%] [q%], ...)"},
        {"speed-expr", "EXPR", group_rule,
         "speed: v as an expression of s (fraction 0..1), S (arc length), K (eq. 5), kappa, x, y, z and the "
         "--features columns; constants pi, e; ^ is a power; functions sin cos tan asin acos atan atan2 sinh cosh "
         "tanh exp ln log (natural) log10 log2 sqrt abs min max floor ceil"},
        {"features", "FILE", group_rule, "speed: CSV with a column s (fraction 0..1) and named feature columns"},
        {"increments", "FILE", group_rule,
         "increments: d_1..d_{M-1}, one per line: u_1 = 0, u_{k+1} = u_k + d_k (M = lines + 1)"},
        {"increments-expr", "EXPR", group_rule, "increments: d_i as an expression of i = 1..M-1 (needs --count)"},
        {"positions", "FILE", group_rule, "positions: u_1..u_M, one per line"},
        {"measure", "NAME", group_rule, "curvature: K (eq. 5, default) or kappa (the true curvature)"},
        {"curv-measure", "NAME", group_rule,
         "curvature: integrate against length (default) or dt (the parameter, the paper's step (a))"},
        {"floor", "F", group_rule, "curvature: density m/mean(m) + F, so straight runs are not crossed in one jump"},
        {"axis", "NAME", group_rule, "curvature: polyline (the paper's length axis) or exact (default: per method)"},
        {"method", "NAME", group_method,
         "exact (to rounding, default), paper (the paper's sample method 2, 2D) or fast (a polynomial inverse with "
         "an error bound estimated at build time, --tolerance)"},
        {"tolerance", "F", group_method,
         "fast: the bound on |s - L| (estimated at build time) as a fraction of the ideal step L/(M-1), in [1e-15, 1] (default 1e-6)"},
        {"verify", "", group_method,
         "fast: measure every sample's s exactly (slower); without it s is the target, within the estimated bound"},
        {"threads", "N", group_method, "worker threads (default 0: one per core); the samples do not depend on it"},
        {"duration", "D", group_time, "duration D in seconds (adds time, speed, accel, vx, vy[, vz])"},
        {"fps", "F", group_time, "frames per second F (M = round(D F) + 1 with --duration)"},
        {"laps", "N", group_time, "closed paths: run the rule over N times the loop (adds a lap column)"},
        {"frame", "NAME", group_frames,
         "orientation along the path: rmf (rotation-minimizing), frenet, or up:X,Y,Z (that up vector projected); "
         "3D adds qw, qx, qy, qz, 2D the heading"},
        {"up", "X,Y,Z", group_frames, "rmf: the first frame's up (default 0,0,1), projected onto the normal plane"},
        {"closed-twist", "NAME", group_frames,
         "closed paths, rmf: distribute (default: the seam's correction spread in arc length) or keep"},
        {"roll-expr", "EXPR", group_frames,
         "a roll about the tangent in degrees, an expression of s, S, K, kappa, x, y, z (as --speed-expr)"},
        {"axes", "LIST", group_frames,
         "the local axes the quaternion takes to the frame: x:forward,z:up (default); z:forward,y:up (Unity), "
         "-z:forward,y:up (Godot)"},
        {"frame-vectors", "", group_frames, "adds tx, ty, tz, ux, uy, uz: the tangent and the up"},
        {"columns", "LIST", group_output,
         "the output's columns, comma-separated (default: all the run has): k, segment, t, tau, x, y, z, s, L, lap, "
         "time, speed, accel, vx, vy, vz, qw, qx, qy, qz, tx, ty, tz, ux, uy, uz, heading"},
        {"on-error", "NAME", group_output,
         "many paths: stop (default: the error names the path) or skip (such paths are left out and listed in the "
         "summary)"},
        {"m1", "N", group_paper, "sample method 1 points per segment, the polyline length axis (default 9)"},
        {"length", "NAME", group_paper, "length axis: poly (default) or exact"},
        {"carry", "NAME", group_paper, "distance carried past a data point: euclid (default), linear"},
        {"correction", "NAME", group_paper, "end correction: param (default), index, none"},
        {"grad", "NAME", group_paper, "slope from: implicit (default), implicit-local, parametric"},
    };
    o.insert(o.end(), more.begin(), more.end());
    return o;
  }();
  return t;
}

const std::vector<OptionInfo>& measure_options() {
  static const std::vector<OptionInfo> t = [] {
    std::vector<OptionInfo> o = fit_table();
    o.push_back({"m1", "N", group_output, "sample method 1 density: points per segment (default 9)"});
    return o;
  }();
  return t;
}

const std::vector<OptionInfo>& implicit_options() {
  static const std::vector<OptionInfo> t = [] {
    std::vector<OptionInfo> o = fit_table();
    o.push_back({"local", "", group_output,
                 "segment start moved to the origin: F is then evaluated at (x - a0, y - b0)"});
    return o;
  }();
  return t;
}

SampleSpec parse_sample_options(const OptionList& options, const OptionInputs& inputs) {
  const Given g = collect(options, sample_options());
  SampleSpec spec;
  spec.input = input_of(g);
  spec.fit = fit_of(g);
  spec.method = method_of(g);
  spec.rule = rule_of(g, inputs);
  if (const auto* v = find(g, "count")) spec.count = parse_count(*v);
  spec.spacing = number(g, "spacing");
  spec.spacing_fit = flag(g, "spacing-fit");
  spec.duration = number(g, "duration");
  spec.fps = number(g, "fps");
  if (const auto* v = find(g, "laps")) spec.laps = parse_whole("--laps", *v, 1, 1000000000);
  if (const auto* v = find(g, "threads")) spec.threads = static_cast<unsigned>(parse_whole("--threads", *v, 0, 256));
  if (const auto* v = find(g, "columns")) {
    if (v->empty()) usage_error("--columns needs at least one column name");
    spec.columns = *v;
  }
  if (const auto* v = find(g, "group-by")) {
    if (v->empty()) usage_error("--group-by needs the name of the id column");
    spec.input.group_by = *v;
  }
  spec.on_error = choose(g, "on-error", names::on_errors, OnError::stop);
  spec.frame = frame_of(g);
  if (spec.frame.mode && spec.method.method == Method::paper)
    usage_error("--frame needs --method exact or fast (the paper's method gives positions only)");
  refuse_what_does_not_apply(g, spec, inputs.many_paths);
  validate(spec);
  return spec;
}

MeasureSpec parse_measure_options(const OptionList& options) {
  const Given g = collect(options, measure_options());
  MeasureSpec spec{input_of(g), fit_of(g)};
  if (find(g, "alpha") && spec.fit.curve != Curve::catmull_rom && spec.fit.curve != Curve::kochanek_bartels)
    usage_error("--alpha is the Catmull-Rom and Kochanek-Bartels knot exponent: it needs --curve catmull-rom or "
                "kochanek-bartels");
  if (const auto* v = find(g, "m1")) spec.m1 = parse_whole("--m1", *v, 1, 1000000);
  return spec;
}

ImplicitSpec parse_implicit_options(const OptionList& options) {
  const Given g = collect(options, implicit_options());
  ImplicitSpec spec{input_of(g), fit_of(g)};
  spec.local = flag(g, "local");
  return spec;
}

}  // namespace splinepace::job
