// The WebAssembly module of the npm package (web/package) and so of the web page, which uses the
// package: the job layer for the package's fit/sample API (options arrive as the command's option
// text, turned into a spec by the job layer, as in Python), the real `splinepace` command line,
// run on files in Emscripten's in-memory file system, and the command's input reader, so that the
// page can show and drag the points of a loaded file or SVG path.
//
// Nothing here throws into JavaScript: a failure comes back as {error: message} and the
// package's JavaScript throws it as an Error (a C++ exception through embind is only a number).
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <sys/stat.h>

#include <cmath>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "figures.hpp"
#include "run.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/features.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/job/options.hpp"
#include "splinepace/job/path.hpp"
#include "splinepace/job/run.hpp"
#include "splinepace/version.hpp"

namespace {

using emscripten::val;

/// Sends std::cout and std::cerr to strings for the lifetime of the object.
class CapturedOutput {
 public:
  CapturedOutput() : old_out_(std::cout.rdbuf(out_.rdbuf())), old_err_(std::cerr.rdbuf(err_.rdbuf())) {}
  ~CapturedOutput() {
    std::cout.rdbuf(old_out_);
    std::cerr.rdbuf(old_err_);
  }
  CapturedOutput(const CapturedOutput&) = delete;
  CapturedOutput& operator=(const CapturedOutput&) = delete;
  std::string out() const { return out_.str(); }
  std::string err() const { return err_.str(); }

 private:
  std::ostringstream out_, err_;
  std::streambuf* old_out_;
  std::streambuf* old_err_;
};

/// run(["sample", "--in", "/work/points.csv", ...]) -> {status, stdout, stderr}, exactly what
/// the command prints and returns.
val run(const val& arguments) {
  const std::vector<std::string> args = emscripten::vecFromJSArray<std::string>(arguments);
  // Emscripten starts with umask 0777, which would leave every output file unreadable (mode 0).
  ::umask(022);
  int status = 0;
  std::string out, err;
  {
    CapturedOutput capture;
    status = splinepace::cli::run_command_line(args);
    out = capture.out();
    err = capture.err();
  }
  val result = val::object();
  result.set("status", status);
  result.set("stdout", out);
  result.set("stderr", err);
  return result;
}

/// The points of an input, read as the command reads `--in FILE` or `--svg-path DATA`:
/// {in: "/work/drawing.svg" | "/work/points.csv", svgPath: "M ...", pathId: "", subpath: 0 (none)}
/// -> {dimension, points: [x0, y0, ...], tension, continuity, bias (when the file has them),
/// bezier: true for an SVG path (the points are its control polygon P0, C, C, P1, ...)}
/// or {error: "splinepace: error: ..."}.
val read_input(const val& source) {
  splinepace::job::InputSpec a;
  a.svg_path = source["svgPath"].isString() ? source["svgPath"].as<std::string>() : "";
  a.in = source["in"].isString() ? source["in"].as<std::string>() : "";
  a.path_id = source["pathId"].isString() ? source["pathId"].as<std::string>() : "";
  const int subpath = source["subpath"].isNumber() ? source["subpath"].as<int>() : 0;
  if (subpath > 0) a.subpath = static_cast<std::size_t>(subpath);
  val result = val::object();
  try {
    const splinepace::PointData data = splinepace::io::read_input(a);
    const auto array = [](const std::vector<double>& v) {
      val out = val::array();
      for (double c : v) out.call<void>("push", c);
      return out;
    };
    result.set("dimension", data.dimension);
    result.set("points", array(data.coords));
    if (!data.tension.empty()) {
      result.set("tension", array(data.tension));
      result.set("continuity", array(data.continuity));
      result.set("bias", array(data.bias));
    }
    result.set("bezier", data.control_polygon);
  } catch (const std::exception& e) {
    result.set("error", std::string("splinepace: error: ") + e.what());
  }
  return result;
}

/// The bundled figure-eight (examples/figure8.csv) as CSV text.
std::string figure_eight_csv() { return splinepace::cli::figure8_csv; }

// ---- The package's API -------------------------------------------------------------------

using splinepace::Error;
using splinepace::ErrorCode;
namespace job = splinepace::job;

[[noreturn]] void fail(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

/// {value: f()} or {error: message}.
template <class F>
val guarded(F&& f) {
  val result = val::object();
  try {
    result.set("value", f());
  } catch (const std::bad_alloc&) {
    result.set("error", std::string("out of memory (a WebAssembly module has at most 2 GiB): ask for fewer samples"));
  } catch (const std::exception& e) {
    result.set("error", std::string(e.what()));
  }
  return result;
}

/// [[name, text], ...] (the package spells every option as the command's text) as an OptionList.
job::OptionList option_list(const val& pairs) {
  job::OptionList list;
  const auto n = pairs["length"].as<unsigned>();
  for (unsigned i = 0; i < n; ++i) list.emplace_back(pairs[i][0].as<std::string>(), pairs[i][1].as<std::string>());
  return list;
}

std::vector<double> numbers_of(const val& array) { return emscripten::convertJSArrayToNumberVector<double>(array); }

val float64_array(const double* data, std::size_t n) {
  return val::global("Float64Array").new_(emscripten::typed_memory_view(n, data));  // a copy
}

bool is_fit_option(const std::string& name) {
  for (const job::OptionInfo& o : job::measure_options())
    if (name == o.name && name != "m1") return true;
  return false;
}

/// Fills one vector per column as the chunks come; handed over as Float64Arrays.
class ColumnSink final : public job::SampleSink {
 public:
  void start(const job::SampleLayout& layout) override {
    columns_.assign(layout.columns.begin(), layout.columns.end());
    values_.assign(columns_.size(), std::vector<double>(layout.count));
  }
  void consume(const job::SampleChunk& chunk) override {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const double* v = chunk[columns_[i]];
      std::copy(v, v + chunk.size, values_[i].begin() + static_cast<std::ptrdiff_t>(chunk.first));
    }
  }
  val columns() const {
    val out = val::object();
    for (std::size_t i = 0; i < columns_.size(); ++i)
      out.set(std::string(job::column_name(columns_[i])), float64_array(values_[i].data(), values_[i].size()));
    return out;
  }

 private:
  std::vector<job::Column> columns_;
  std::vector<std::vector<double>> values_;
};

/// A fitted curve with its arc-length table: the job layer's Path.
class JsPath {
 public:
  explicit JsPath(job::Path path) : path_(std::move(path)) {}

  int dimension() const { return path_.dimension(); }
  double length() const { return path_.length(); }
  bool closed() const { return path_.visit([](const auto& f) { return f.spline.closed(); }); }
  /// Global parameter at each knot from P_1 to P_n (segments + 1 values).
  val knots() const {
    return path_.visit([](const auto& f) {
      return float64_array(f.spline.knots().data(), f.spline.path_segment_count() + 1);
    });
  }
  std::string summary() const { return path_.summary().dump(); }

  /// sample(): `pairs` the options, `arrays` {positions|increments: numbers}, `features`
  /// {names, columns} or undefined, `speed` a function of a point or undefined.
  /// -> {value: {columns, summary (JSON text)}} or {error}.
  val sample(const val& pairs, const val& arrays, const val& features, const val& speed) const {
    return guarded([&] {
      job::OptionList list = option_list(pairs);
      for (const auto& [name, value] : list)
        if (name == "in" || name == "svg-path" || name == "path-id" || name == "subpath" || name == "coords" ||
            name == "group-by" || name == "on-error")
          fail("--" + name + " names an input; sample() samples this path (make another with fit() or svgPath())");
        else if (is_fit_option(name))
          fail("--" + name + " belongs to the fit, and this path is fitted already: give it to fit()");
      job::OptionInputs inputs;
      std::map<std::string, splinepace::NumberColumn> given;
      for (const char* name : {"positions", "increments"})
        if (!arrays[name].isUndefined()) {
          const std::string pseudo = std::string("<") + name + ">";
          given[pseudo] = splinepace::NumberColumn{name, numbers_of(arrays[name]), {}};
          list.emplace_back(name, pseudo);
        }
      inputs.numbers = [given](const std::string& path) {
        const auto it = given.find(path);
        if (it == given.end()) fail(path + ": no such array (give the numbers themselves)");
        return it->second;
      };
      std::optional<splinepace::FeatureTable> table;
      if (!features.isUndefined()) {
        std::vector<std::vector<double>> columns;
        const auto n = features["columns"]["length"].as<unsigned>();
        for (unsigned i = 0; i < n; ++i) columns.push_back(numbers_of(features["columns"][i]));
        table = splinepace::io::features_from_columns(
            "features", emscripten::vecFromJSArray<std::string>(features["names"]), columns);
        list.emplace_back("features", "<features>");
      }
      inputs.features = [table](const std::string&) { return *table; };
      if (!speed.isUndefined()) {
        inputs.speed = [speed](const job::SpeedPoint& p) {
          val point = val::object();
          point.set("s", p.s), point.set("S", p.S), point.set("K", p.K), point.set("kappa", p.kappa);
          point.set("x", p.x), point.set("y", p.y), point.set("z", p.z);
          const val v = speed(point);  // the package's wrapper turns a throw into {thrown: message}
          if (!v.isNumber() && !v.isNull() && !v.isUndefined() && v.typeOf().as<std::string>() == "object" && !v["thrown"].isUndefined())
            fail("speed: the function threw at s = " + std::to_string(p.s) + ": " + v["thrown"].as<std::string>());
          if (!v.isNumber()) fail("speed: the function must return a number");
          return v.as<double>();
        };
      }
      const job::SampleSpec spec = job::parse_sample_options(list, inputs);
      ColumnSink sink;
      const nlohmann::json summary = job::run_sample(spec, path_, sink);
      val out = val::object();
      out.set("columns", sink.columns());
      out.set("summary", summary.dump());
      return out;
    });
  }

  /// The points at arc lengths s (from P_1), dimension() numbers each.
  val points_at(const val& lengths) const {
    return along(lengths, [](const auto& f, double s) {
      // The last point as given (as the samples' last), not a polynomial's rounding of it.
      if (checked_length(f, s) == f.table.path_length()) return f.spline.path_end_point();
      const splinepace::SegmentParam at = f.table.param_at(s);
      return f.spline.position(at.segment, at.t);
    });
  }
  /// The unit tangents there.
  val tangents_at(const val& lengths) const {
    return along(lengths, [](const auto& f, double s) { return unit_tangent(f, f.table.param_at(checked_length(f, s))); });
  }
  /// The points at global parameters tau (three.js's getPoint maps its t to them).
  val points_at_parameter(const val& taus) const {
    return along(taus, [](const auto& f, double tau) {
      return checked_tau(f, tau) == f.spline.path_end() ? f.spline.path_end_point() : f.spline.position(tau);
    });
  }
  val tangents_at_parameter(const val& taus) const {
    return along(taus, [](const auto& f, double tau) { return unit_tangent(f, f.spline.locate(checked_tau(f, tau))); });
  }
  /// Arc length at global parameters tau, and the global parameters at arc lengths s.
  val lengths_at_parameter(const val& taus) const {
    return path_.visit([&](const auto& f) {
      return guarded([&] {
        const std::vector<double> in = numbers_of(taus);
        std::vector<double> out(in.size());
        for (std::size_t i = 0; i < in.size(); ++i) out[i] = f.table.length_at(checked_tau(f, in[i]));
        return float64_array(out.data(), out.size());
      });
    });
  }
  val parameters_at(const val& lengths) const {
    return path_.visit([&](const auto& f) {
      return guarded([&] {
        const std::vector<double> in = numbers_of(lengths);
        std::vector<double> out(in.size());
        for (std::size_t i = 0; i < in.size(); ++i) {
          const splinepace::SegmentParam at = f.table.param_at(checked_length(f, in[i]));
          out[i] = f.spline.knots()[at.segment] + at.t;
        }
        return float64_array(out.data(), out.size());
      });
    });
  }

 private:
  template <class F>
  static double checked_length(const F& f, double s) {
    const double L = f.table.path_length();
    if (!(s >= 0.0 && s <= L)) fail("arc length " + std::to_string(s) + " is outside the path [0, " + std::to_string(L) + "]");
    return s;
  }
  template <class F>
  static double checked_tau(const F& f, double tau) {
    if (!(tau >= 0.0 && tau <= f.spline.path_end()))
      fail("parameter " + std::to_string(tau) + " is outside the path [0, " + std::to_string(f.spline.path_end()) + "]");
    return tau;
  }
  /// dP/dtau normalized; at a cusp (dP/dtau = 0) the direction of the second derivative.
  template <class F>
  static auto unit_tangent(const F& f, splinepace::SegmentParam at) {
    auto d = f.spline.derivative(at.segment, at.t, 1);
    if (norm(d) == 0.0) d = f.spline.derivative(at.segment, at.t, 2);
    const double n = norm(d);
    return n > 0.0 ? d * (1.0 / n) : d;
  }
  /// One point per input value; lengths checked against the path (`point_of` gets s or tau).
  template <class G>
  val along(const val& input, G point_of) const {
    return path_.visit([&](const auto& f) {
      return guarded([&] {
        using Point = decltype(point_of(f, 0.0));
        constexpr std::size_t D = std::tuple_size_v<decltype(Point::c)>;
        const std::vector<double> in = numbers_of(input);
        std::vector<double> out(in.size() * D);
        for (std::size_t i = 0; i < in.size(); ++i) {
          const Point p = point_of(f, in[i]);
          for (std::size_t c = 0; c < D; ++c) out[i * D + c] = p[c];
        }
        return float64_array(out.data(), out.size());
      });
    });
  }

  job::Path path_;
};

/// fit(coords, dimension, pairs, tcb) -> {value: JsPath} or {error}: a flat array of
/// coordinates (dimension 2 or 3 per point) and the fit options; tcb flat (tension, continuity,
/// bias) per point, or undefined.
val fit(const val& coords, int dimension, const val& pairs, const val& tcb) {
  return guarded([&] {
    const job::OptionList list = option_list(pairs);
    for (const auto& [name, value] : list)
      if (!is_fit_option(name)) fail("unknown option --" + name + " for fit() (it takes the curve options)");
    const job::MeasureSpec spec = job::parse_measure_options(list);
    if (dimension != 2 && dimension != 3) fail("dimension must be 2 or 3");
    splinepace::PointData d;
    d.source = "<points>";
    d.dimension = dimension;
    d.coords = numbers_of(coords);
    if (d.coords.size() % static_cast<std::size_t>(dimension) != 0)
      fail("points: " + std::to_string(d.coords.size()) + " numbers is not a whole number of " +
           std::to_string(dimension) + "-D points");
    d.lines.assign(d.coords.size() / static_cast<std::size_t>(dimension), 0);
    if (!tcb.isUndefined()) {
      const std::vector<double> v = numbers_of(tcb);
      if (v.size() != 3 * d.size()) fail("tcb needs one (tension, continuity, bias) per point");
      for (std::size_t i = 0; i < d.size(); ++i)
        d.tension.push_back(v[3 * i]), d.continuity.push_back(v[3 * i + 1]), d.bias.push_back(v[3 * i + 2]);
    }
    return val(std::make_shared<JsPath>(job::Path(d, spec.fit)));
  });
}

/// svgPath(pairs) -> {value: JsPath} or {error}: the options --svg-path D and the fit's.
val svg_path(const val& pairs) {
  return guarded([&] {
    const job::OptionList list = option_list(pairs);
    for (const auto& [name, value] : list)
      if (!is_fit_option(name)) fail("unknown option --" + name + " for svgPath() (it takes the curve options)");
    const job::MeasureSpec spec = job::parse_measure_options(list);
    return val(std::make_shared<JsPath>(job::Path(splinepace::io::read_input(spec.input), spec.fit)));
  });
}

/// The options of sample() and fit() as the command lists them: [{name, value, group, help}].
val option_table() {
  val out = val::array();
  for (const auto* table : {&job::measure_options(), &job::sample_options()})
    for (const job::OptionInfo& o : *table) {
      val row = val::object();
      row.set("name", std::string(o.name));
      row.set("value", std::string(o.value));
      row.set("group", std::string(o.group));
      row.set("help", std::string(o.help));
      out.call<void>("push", row);
    }
  return out;
}

std::string version() { return splinepace::version_string; }

}  // namespace

EMSCRIPTEN_BINDINGS(splinepace_web) {
  emscripten::function("run", &run);
  emscripten::function("readInput", &read_input);
  emscripten::function("figureEightCsv", &figure_eight_csv);
  emscripten::class_<JsPath>("Path")
      .smart_ptr<std::shared_ptr<JsPath>>("PathPtr")
      .function("dimension", &JsPath::dimension)
      .function("length", &JsPath::length)
      .function("closed", &JsPath::closed)
      .function("knots", &JsPath::knots)
      .function("summary", &JsPath::summary)
      .function("sample", &JsPath::sample)
      .function("pointsAt", &JsPath::points_at)
      .function("tangentsAt", &JsPath::tangents_at)
      .function("pointsAtParameter", &JsPath::points_at_parameter)
      .function("tangentsAtParameter", &JsPath::tangents_at_parameter)
      .function("lengthsAtParameter", &JsPath::lengths_at_parameter)
      .function("parametersAt", &JsPath::parameters_at);
  emscripten::function("fit", &fit);
  emscripten::function("svgPath", &svg_path);
  emscripten::function("optionTable", &option_table);
  emscripten::function("version", &version);
}
