// The Python module splinepace (pybind11 + NumPy): fit a spline, sample it by any rule with
// the exact or the paper's method, and get NumPy arrays back. A thin layer over the C++
// library: every number comes from the same code as the CLI's.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/io/svg_path.hpp"
#include "splinepace/splinepace.hpp"

namespace py = pybind11;
using namespace splinepace;

namespace {

template <class E>
E choose(const std::map<std::string, E>& m, const std::string& value, const char* what) {
  const auto it = m.find(value);
  if (it != m.end()) return it->second;
  std::string names;
  for (const auto& [k, v] : m) names += (names.empty() ? "" : ", ") + k;
  throw Error(ErrorCode::invalid_argument, std::string(what) + " '" + value + "' is not one of " + names);
}

const std::map<std::string, Parameterization> kParams{
    {"chord", Parameterization::chord}, {"centripetal", Parameterization::centripetal}, {"uniform", Parameterization::uniform}};
const std::map<std::string, EndCondition> kEnds{{"natural", EndCondition::natural}, {"clamped", EndCondition::clamped},
                                               {"periodic", EndCondition::periodic}, {"not-a-knot", EndCondition::not_a_knot}};
const std::map<std::string, ExtraPoint> kExtras{{"none", ExtraPoint::none}, {"last", ExtraPoint::last}, {"reflect", ExtraPoint::reflect}};

/// A fitted spline of either dimension, with its arc-length table.
class PySpline {
 public:
  template <int D>
  explicit PySpline(CubicSpline<D> s) {
    if constexpr (D == 2) {
      s2_ = std::make_unique<CubicSpline<2>>(std::move(s));
      t2_ = std::make_unique<ArcLengthTable<2>>(*s2_);
    } else {
      s3_ = std::make_unique<CubicSpline<3>>(std::move(s));
      t3_ = std::make_unique<ArcLengthTable<3>>(*s3_);
    }
  }
  int dimension() const { return s2_ ? 2 : 3; }
  const CubicSpline<2>& s2() const { return *s2_; }
  const CubicSpline<3>& s3() const { return *s3_; }
  const ArcLengthTable<2>& t2() const { return *t2_; }
  const ArcLengthTable<3>& t3() const { return *t3_; }

  template <class F>
  auto visit(F&& f) const {
    return s2_ ? f(*s2_, *t2_) : f(*s3_, *t3_);
  }

 private:
  std::unique_ptr<CubicSpline<2>> s2_;
  std::unique_ptr<ArcLengthTable<2>> t2_;
  std::unique_ptr<CubicSpline<3>> s3_;
  std::unique_ptr<ArcLengthTable<3>> t3_;
};

template <int D>
std::vector<Vec<D>> to_points(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  std::vector<Vec<D>> out(static_cast<std::size_t>(a.shape(0)));
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (int c = 0; c < D; ++c) out[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = r(i, c);
  return out;
}

template <int D>
std::optional<Vec<D>> to_vec(const std::optional<std::vector<double>>& v, const char* what) {
  if (!v) return std::nullopt;
  if (v->size() != D) throw Error(ErrorCode::invalid_argument, std::string(what) + " needs " + std::to_string(D) + " numbers");
  Vec<D> out;
  for (std::size_t c = 0; c < D; ++c) out[c] = (*v)[c];
  return out;
}

std::shared_ptr<PySpline> fit(const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                              const std::string& param, const std::string& end, const std::string& extra,
                              const std::optional<std::vector<double>>& start_tangent,
                              const std::optional<std::vector<double>>& end_tangent, const std::string& curve = "natural",
                              double alpha = 0.5, const std::optional<std::vector<std::array<double, 3>>>& tcb = std::nullopt) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw Error(ErrorCode::invalid_argument, "points must be an array of shape (n, 2) or (n, 3)");
  const auto go = [&](auto dim) {
    constexpr int D = decltype(dim)::value;
    FitOptions<D> o;
    o.parameterization = choose(kParams, param, "param");
    o.end = choose(kEnds, end, "end");
    o.extra = choose(kExtras, extra, "extra");
    o.start_tangent = to_vec<D>(start_tangent, "start_tangent");
    o.end_tangent = to_vec<D>(end_tangent, "end_tangent");
    const std::vector<Vec<D>> pts = to_points<D>(points);
    std::vector<Tcb> params;
    if (tcb)
      for (const auto& v : *tcb) params.push_back({v[0], v[1], v[2]});
    const bool closed = end == "periodic";
    if (curve != "natural" && curve != "catmull-rom" && curve != "kochanek-bartels" && curve != "bezier")
      throw Error(ErrorCode::invalid_argument, "curve '" + curve + "' is not one of natural, catmull-rom, kochanek-bartels, bezier");
    CubicSpline<D> s = [&] {
      py::gil_scoped_release release;
      // Other curves take the additional point as a run-out segment (with_run_out).
      if (curve == "catmull-rom") return with_run_out(fit_catmull_rom<D>(pts, alpha, closed), o.extra);
      if (curve == "kochanek-bartels") return with_run_out(fit_kochanek_bartels<D>(pts, params, alpha, closed), o.extra);
      if (curve == "bezier") return with_run_out(bezier_path<D>(bezier_segments<D>(pts)), o.extra);
      return fit_cubic_spline<D>(pts, o);
    }();
    return std::make_shared<PySpline>(std::move(s));
  };
  return points.shape(1) == 2 ? go(std::integral_constant<int, 2>{}) : go(std::integral_constant<int, 3>{});
}

/// Applies f to each element of a scalar or array of tau (or s) values.
template <class F>
py::object map_values(const py::array_t<double, py::array::forcecast>& x, int width, F f) {
  const py::ssize_t n = x.size();
  std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim());
  if (width > 1) shape.push_back(width);
  py::array_t<double> out(shape);
  const double* in = x.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) f(in[i], o + i * width);
  return std::move(out);
}

struct SampleOptions {
  std::string rule = "uniform";
  std::optional<std::size_t> count;
  std::string method = "exact";
  // rule parameters
  double v0 = 0, v1 = 1;
  std::string ease;
  std::variant<std::monostate, std::string, std::function<double(py::object)>> speed;
  std::optional<std::vector<double>> increments, positions;
  std::string increments_expr;
  std::string measure = "K", curv_measure = "length", axis;
  double floor = 0;
  // paper
  std::size_t m1 = 9;
  std::string length = "poly", carry = "euclid", correction = "param", grad = "implicit";
};

/// The namespace-like object a Python speed function receives.
template <int D>
py::object point_object(const PathPoint<D>& p) {
  py::dict d;
  d["s"] = p.s_fraction;
  d["S"] = p.s;
  d["K"] = p.K;
  d["kappa"] = p.kappa;
  d["x"] = p.point[0];
  d["y"] = p.point[1];
  d["z"] = D == 3 ? p.point[D - 1] : 0.0;
  return py::module_::import("types").attr("SimpleNamespace")(**d);
}

template <int D>
Motion build_motion(const SampleOptions& o, std::size_t count, const ArcLengthTable<D>& table) {
  if (o.rule == "uniform") return uniform_motion(count);
  if (o.rule == "accel") return accel_motion(count, o.v0, o.v1);
  if (o.rule == "ease") return ease_motion(count, Easing::parse(o.ease.empty() ? "ease" : o.ease));
  if (o.rule == "speed") {
    if (const auto* text = std::get_if<std::string>(&o.speed)) {
      const expr::SpeedExpression v(*text);
      py::gil_scoped_release release;
      return speed_motion<D>(table, count, [&v](const PathPoint<D>& p) { return v(p); });
    }
    if (const auto* fn = std::get_if<std::function<double(py::object)>>(&o.speed))
      return speed_motion<D>(table, count, [fn](const PathPoint<D>& p) { return (*fn)(point_object(p)); });
    throw Error(ErrorCode::invalid_argument, "rule 'speed' needs speed= (an expression string or a function of a point)");
  }
  if (o.rule == "curvature") {
    CurvatureOptions c;
    c.quantity = choose(std::map<std::string, CurvatureQuantity>{{"K", CurvatureQuantity::K}, {"kappa", CurvatureQuantity::kappa}},
                        o.measure, "measure");
    c.measure = choose(std::map<std::string, CurvatureMeasure>{{"length", CurvatureMeasure::length}, {"dt", CurvatureMeasure::parameter}},
                       o.curv_measure, "curv_measure");
    c.floor = o.floor;
    const bool polyline = o.axis.empty() ? o.method == "paper" : o.axis == "polyline";
    py::gil_scoped_release release;
    return motion_from_positions(polyline ? curvature_positions_polyline(table.spline(), o.m1, count, c)
                                          : curvature_positions_exact(table, count, c));
  }
  if (o.rule == "increments") {
    if (o.increments) return motion_from_positions(increments_positions(*o.increments));
    if (!o.increments_expr.empty())
      return motion_from_positions(increments_positions(expr::increments_from_expression(o.increments_expr, count)));
    throw Error(ErrorCode::invalid_argument, "rule 'increments' needs increments= (an array) or increments_expr=");
  }
  if (o.rule == "positions") {
    if (!o.positions) throw Error(ErrorCode::invalid_argument, "rule 'positions' needs positions= (an array)");
    return motion_from_positions(*o.positions);
  }
  throw Error(ErrorCode::invalid_argument, "unknown rule '" + o.rule +
                                               "'; expected uniform, accel, ease, speed, curvature, increments, positions");
}

std::size_t resolve_count(const SampleOptions& o) {
  if (o.rule == "increments" && o.increments) return o.increments->size() + 1;
  if (o.rule == "positions" && o.positions) return o.positions->size();
  if (!o.count) throw Error(ErrorCode::invalid_argument, "count= is required for rule '" + o.rule + "'");
  check_sample_count(*o.count);
  return *o.count;
}

template <int D>
py::dict run_sample(const CubicSpline<D>& spline, const ArcLengthTable<D>& table, const SampleOptions& o) {
  const std::size_t count = resolve_count(o);
  const Motion motion = build_motion<D>(o, count, table);
  std::vector<Sample<D>> samples;
  py::dict summary;
  const double L = table.path_length();
  if (o.method == "paper") {
    if constexpr (D == 3) {
      throw Error(ErrorCode::invalid_argument, "the paper's method is defined for planar curves only (use method='exact')");
    } else {
      if (!motion.forward_over_path())
        throw Error(ErrorCode::bad_rule_input, "the paper's method needs positions that never decrease and run from P_1 to P_n");
      PaperOptions p;
      p.m1 = o.m1;
      p.length = choose(std::map<std::string, LengthAxis>{{"poly", LengthAxis::polyline}, {"exact", LengthAxis::exact}}, o.length, "length");
      p.carry = choose(std::map<std::string, Carry>{{"euclid", Carry::euclid}, {"linear", Carry::linear}}, o.carry, "carry");
      p.correction = choose(std::map<std::string, Correction>{{"param", Correction::param}, {"index", Correction::index}, {"none", Correction::none}},
                            o.correction, "correction");
      p.gradient = choose(std::map<std::string, Gradient>{{"implicit", Gradient::implicit}, {"implicit-local", Gradient::implicit_local},
                                                          {"parametric", Gradient::parametric}},
                          o.grad, "grad");
      PaperResult res;
      PaperAccuracy acc;
      {
        py::gil_scoped_release release;
        res = place_paper(table, motion.fraction, p);
        acc = paper_accuracy(table, motion.fraction, res);
      }
      samples = res.samples;
      summary["raw_end_overshoot"] = res.raw_end_overshoot;
      summary["raw_end_tau"] = res.raw_end_tau;
      summary["max_rel_spacing_error"] = acc.max_rel_spacing_error;
      summary["rms_rel_spacing_error"] = acc.rms_rel_spacing_error;
      summary["max_distance_to_exact"] = acc.max_distance_to_exact;
      summary["fallbacks"] = res.stats.fallbacks;
      summary["extrapolated"] = res.stats.extrapolated;
      summary["carries"] = res.stats.carries;
    }
  } else if (o.method == "exact") {
    for (std::size_t k = 0; k < count; ++k)
      if (!(motion.fraction[k] >= 0.0 && motion.fraction[k] <= 1.0) && !spline.closed())
        throw Error(ErrorCode::bad_rule_input, "the rule sends sample " + std::to_string(k + 1) + " off the open path");
    py::gil_scoped_release release;
    ExactPlacer<D> placer(table);
    samples.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      double q = motion.fraction[k];
      if (spline.closed()) q -= std::floor(q);
      if (k + 1 == count && motion.fraction[k] == 1.0) q = 1.0;
      samples.push_back(placer.place(std::clamp(q, 0.0, 1.0) * L));
    }
  } else {
    throw Error(ErrorCode::invalid_argument, "method '" + o.method + "' is not one of exact, paper");
  }
  const auto column = [&](auto get) {
    py::array_t<double> a(static_cast<py::ssize_t>(samples.size()));
    double* p = a.mutable_data();
    for (std::size_t k = 0; k < samples.size(); ++k) p[k] = get(samples[k]);
    return a;
  };
  py::dict out;
  py::array_t<long long> k(static_cast<py::ssize_t>(samples.size())), seg(static_cast<py::ssize_t>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    k.mutable_data()[i] = static_cast<long long>(i + 1);
    seg.mutable_data()[i] = static_cast<long long>(samples[i].segment + 1);
  }
  out["k"] = k;
  out["segment"] = seg;
  out["t"] = column([](const Sample<D>& s) { return s.t; });
  out["tau"] = column([](const Sample<D>& s) { return s.tau; });
  out["x"] = column([](const Sample<D>& s) { return s.point[0]; });
  out["y"] = column([](const Sample<D>& s) { return s.point[1]; });
  if constexpr (D == 3) out["z"] = column([](const Sample<D>& s) { return s.point[2]; });
  out["s"] = column([](const Sample<D>& s) { return s.s; });
  out["L"] = column([](const Sample<D>& s) { return s.target; });
  summary["rule"] = o.rule;
  summary["method"] = o.method;
  summary["count"] = count;
  summary["length"] = L;
  summary["dimension"] = D;
  out["summary"] = summary;
  return out;
}

SampleOptions parse_options(const py::kwargs& kw) {
  SampleOptions o;
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    if (k == "rule") o.rule = value.cast<std::string>();
    else if (k == "count") o.count = value.cast<std::size_t>();
    else if (k == "method") o.method = value.cast<std::string>();
    else if (k == "v0") o.v0 = value.cast<double>();
    else if (k == "v1") o.v1 = value.cast<double>();
    else if (k == "ease") o.ease = value.cast<std::string>();
    else if (k == "speed") {
      if (py::isinstance<py::str>(value)) o.speed = value.cast<std::string>();
      else o.speed = value.cast<std::function<double(py::object)>>();
    } else if (k == "speed_expr") o.speed = value.cast<std::string>();
    else if (k == "increments") o.increments = value.cast<std::vector<double>>();
    else if (k == "increments_expr") o.increments_expr = value.cast<std::string>();
    else if (k == "positions") o.positions = value.cast<std::vector<double>>();
    else if (k == "measure") o.measure = value.cast<std::string>();
    else if (k == "curv_measure") o.curv_measure = value.cast<std::string>();
    else if (k == "floor") o.floor = value.cast<double>();
    else if (k == "axis") o.axis = value.cast<std::string>();
    else if (k == "m1") o.m1 = value.cast<std::size_t>();
    else if (k == "length") o.length = value.cast<std::string>();
    else if (k == "carry") o.carry = value.cast<std::string>();
    else if (k == "correction") o.correction = value.cast<std::string>();
    else if (k == "grad") o.grad = value.cast<std::string>();
    else if (k != "param" && k != "end" && k != "extra" && k != "start_tangent" && k != "end_tangent" && k != "curve" &&
             k != "alpha")
      throw Error(ErrorCode::invalid_argument, "sample() got an unknown option '" + k + "'");
  }
  return o;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "splinepace: sample points on cubic splines with spacing that follows a rule (C++ core)";
  static py::exception<Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    }
  });

  py::class_<PySpline, std::shared_ptr<PySpline>>(m, "Spline", "A fitted cubic spline with its exact arc length.")
      .def_property_readonly("dimension", &PySpline::dimension, "2 or 3")
      .def_property_readonly("length", [](const PySpline& s) { return s.visit([](auto&, auto& t) { return t.path_length(); }); },
                             "exact arc length from P_1 to P_n")
      .def_property_readonly("tau_end", [](const PySpline& s) { return s.visit([](auto& sp, auto&) { return sp.path_end(); }); },
                             "global parameter of P_n")
      .def_property_readonly("segments", [](const PySpline& s) {
            return s.visit([](auto& sp, auto&) { return sp.path_segment_count(); }); }, "segments from P_1 to P_n")
      .def_property_readonly("closed", [](const PySpline& s) { return s.visit([](auto& sp, auto&) { return sp.closed(); }); })
      .def_property_readonly("knots", [](const PySpline& s) {
            return s.visit([](auto& sp, auto&) { return std::vector<double>(sp.knots().begin(), sp.knots().end()); }); },
            "global parameter at each knot")
      .def("evaluate", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau) {
            return s.visit([&](auto& sp, auto&) {
              constexpr int D = std::remove_reference_t<decltype(sp)>::dimension;
              return map_values(tau, D, [&](double x, double* o) {
                const auto p = sp.position(x);
                for (int c = 0; c < D; ++c) o[c] = p[static_cast<std::size_t>(c)];
              });
            });
          }, py::arg("tau"), "the point(s) at global parameter tau (array of shape tau.shape + (dim,))")
      .def("derivative", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau, int order) {
            return s.visit([&](auto& sp, auto&) {
              constexpr int D = std::remove_reference_t<decltype(sp)>::dimension;
              return map_values(tau, D, [&](double x, double* o) {
                const SegmentParam at = sp.locate(x);
                const auto p = sp.derivative(at.segment, at.t, order);
                for (int c = 0; c < D; ++c) o[c] = p[static_cast<std::size_t>(c)];
              });
            });
          }, py::arg("tau"), py::arg("order") = 1, "d^order P / dtau^order at tau (order 1, 2 or 3)")
      .def("s", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau) {
            return s.visit([&](auto&, auto& t) { return map_values(tau, 1, [&](double x, double* o) { *o = t.length_at(x); }); });
          }, py::arg("tau"), "arc length s(tau) from P_1")
      .def("tau", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& length) {
            return s.visit([&](auto& sp, auto& t) {
              return map_values(length, 1, [&](double x, double* o) {
                const SegmentParam at = t.param_at(x);
                *o = sp.knots()[at.segment] + at.t;
              });
            });
          }, py::arg("s"), "the inverse: global parameter tau(s)");

  m.def("fit", &fit, py::arg("points"), py::arg("param") = "chord", py::arg("end") = "natural", py::arg("extra") = "none",
        py::arg("start_tangent") = std::nullopt, py::arg("end_tangent") = std::nullopt, py::arg("curve") = "natural",
        py::arg("alpha") = 0.5, py::arg("tcb") = std::nullopt,
        "Fit a cubic spline through points (shape (n, 2) or (n, 3)).\n\n"
        "param: chord | centripetal | uniform; end: natural | clamped | periodic | not-a-knot;\n"
        "extra: none | last | reflect (the paper's additional point).\n"
        "curve: natural | catmull-rom | kochanek-bartels (tcb: one (tension, continuity, bias) per point) |\n"
        "bezier (points are the control polygon P0, C, C, P1, ...); alpha: the Catmull-Rom knot exponent.\n"
        "Raises splinepace.Error.");
  m.def("svg_path", [](const std::string& d, std::optional<std::size_t> subpath, const std::string& extra) {
        const ExtraPoint e = choose(kExtras, extra, "extra");
        if (e == ExtraPoint::last)
          throw Error(ErrorCode::invalid_argument, "extra='last' takes the last point as the additional one; an SVG path ends on a segment: use extra='reflect'");
        return std::make_shared<PySpline>(with_run_out(bezier_path<2>(io::parse_svg_path(d, subpath, "svg path")), e));
      }, py::arg("d"), py::arg("subpath") = std::nullopt, py::arg("extra") = "none",
      "A Spline from SVG path data (M L H V C S Q T Z); extra='reflect' adds a straight run-out for the paper's method.");

  m.def("sample", [](const py::object& curve, const py::kwargs& kw) {
        const SampleOptions o = parse_options(kw);
        std::shared_ptr<PySpline> spline;
        if (py::isinstance<PySpline>(curve)) {
          spline = curve.cast<std::shared_ptr<PySpline>>();
        } else {
          const auto get = [&](const char* k, const char* d) { return kw.contains(k) ? kw[k].cast<std::string>() : std::string(d); };
          const auto vec = [&](const char* k) {
            return kw.contains(k) ? std::optional(kw[k].cast<std::vector<double>>()) : std::nullopt;
          };
          spline = fit(curve.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(), get("param", "chord"),
                       get("end", "natural"), get("extra", "none"), vec("start_tangent"), vec("end_tangent"),
                       get("curve", "natural"), kw.contains("alpha") ? kw["alpha"].cast<double>() : 0.5);
        }
        return spline->dimension() == 2 ? run_sample<2>(spline->s2(), spline->t2(), o)
                                        : run_sample<3>(spline->s3(), spline->t3(), o);
      }, py::arg("curve"),
      "Sample a spline (or points, fitted with param/end/extra) by a rule.\n\n"
      "rule: uniform | accel (v0, v1) | ease (ease='ease-in-out', CSS) | speed (speed='1/(1+10*kappa)' or a\n"
      "function of a point p with p.s, p.S, p.K, p.kappa, p.x, p.y, p.z) | curvature (measure, curv_measure,\n"
      "floor, axis) | increments (increments=array or increments_expr='...') | positions (positions=array).\n"
      "count: samples M. method: exact | paper (m1, length, carry, correction, grad).\n"
      "Returns a dict of NumPy arrays k, segment, t, tau, x, y[, z], s, L and a 'summary' dict.");

  m.def("ease", [](const std::string& name, const py::array_t<double, py::array::forcecast>& theta) {
        const Easing e = Easing::parse(name);
        return map_values(theta, 1, [&](double x, double* o) { *o = e(x); });
      }, py::arg("name"), py::arg("theta"), "a CSS easing function evaluated at theta");
  m.def("accel_fractions", [](std::size_t count, double v0, double v1) { return accel_motion(count, v0, v1).fraction; },
        py::arg("count"), py::arg("v0") = 0.0, py::arg("v1") = 1.0, "the accel rule's path fractions");
  m.def("increments_positions", [](const std::vector<double>& d) { return increments_positions(d); }, py::arg("d"),
        "u_1 = 0, u_{k+1} = u_k + d_k");
  m.attr("__version__") = version_string;
}
