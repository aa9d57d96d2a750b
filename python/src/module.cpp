// The Python module splinepace (pybind11 + NumPy): the command's job layer in-process.
// Keyword arguments are the command's options ('_' for '-'), turned into the same option text
// and parsed by the job layer (splinepace/job/options.hpp), so every option, default and
// message is the command's; the samples come back as NumPy arrays keyed by the CSV's column
// names, with the command's summary. Nothing here knows a rule or a method.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/features.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/job/many.hpp"
#include "splinepace/job/options.hpp"
#include "splinepace/job/reports.hpp"
#include "splinepace/job/run.hpp"
#include "splinepace/splinepace.hpp"
#include "splinepace/version.hpp"

namespace py = pybind11;
using namespace splinepace;

namespace {

[[noreturn]] void fail(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

/// Points as a PointData: an (n, 2) or (n, 3) array, with optional (tension, continuity, bias) per point.
PointData points_of(const py::handle& obj, const std::optional<std::vector<std::array<double, 3>>>& tcb = std::nullopt) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
    fail("points must be an array of shape (n, 2) or (n, 3)");
  PointData d;
  d.source = "<array>";
  d.dimension = static_cast<int>(a.shape(1));
  d.coords.assign(a.data(), a.data() + a.size());
  d.lines.assign(static_cast<std::size_t>(a.shape(0)), 0);
  if (tcb) {
    if (tcb->size() != d.size()) fail("tcb needs one (tension, continuity, bias) per point");
    for (const auto& v : *tcb) d.tension.push_back(v[0]), d.continuity.push_back(v[1]), d.bias.push_back(v[2]);
  }
  return d;
}

/// A number in its shortest exact text, so that the job layer reads back the same double.
std::string number_text(double v) {
  char buf[32];
  return std::string(buf, detail::to_chars(buf, buf + sizeof buf, v).ptr);
}

/// An option's value as the command line would spell it.
std::string option_text(const std::string& name, const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return number_text(value.cast<double>());
  if (py::isinstance<py::sequence>(value) && !py::isinstance<py::array>(value)) {
    bool names = true;  // a list of column names (coords=["lon", "lat"])
    for (const py::handle item : value.cast<py::sequence>()) names = names && py::isinstance<py::str>(item);
    if (names && py::len(value) > 0) {
      std::string out;
      for (const py::handle item : value.cast<py::sequence>()) out += (out.empty() ? "" : ",") + item.cast<std::string>();
      return out;
    }
  }
  if (py::isinstance<py::array>(value) || py::isinstance<py::sequence>(value)) {
    std::string out;
    for (const py::handle item : value.cast<py::sequence>()) {
      if (!py::isinstance<py::float_>(item) && !py::isinstance<py::int_>(item) &&
          !py::isinstance(item, py::module_::import("numpy").attr("number")))
        fail(name + ": expected numbers");
      out += (out.empty() ? "" : ",") + number_text(item.cast<double>());
    }
    return out;
  }
  if (py::isinstance(value, py::module_::import("numpy").attr("number"))) return number_text(value.cast<double>());
  fail(name + ": cannot use a " + py::str(value.get_type().attr("__name__")).cast<std::string>() + " as its value");
}

/// A fitted curve: the job layer's Path.
struct PySpline {
  job::Path path;
};

/// Keyword arguments as the job layer's options, with what text cannot carry: arrays in place of
/// rule files, a dict in place of a features file, a Python speed function.
struct Options {
  job::OptionList list;
  job::OptionInputs inputs = io::file_readers();
  std::map<std::string, NumberColumn> arrays;  // pseudo file names -> values
  std::optional<FeatureTable> features;
};

constexpr const char* kArray = "\x01array:";

Options options_of(const py::kwargs& kw) {
  Options o;
  for (const auto& [key, value] : kw) {
    std::string name = py::str(key);
    if (value.is_none()) continue;
    for (char& c : name)
      if (c == '_') c = '-';
    if (name == "in-") name = "in";  // in_=FILE: "in" is a Python keyword (or the first argument)
    if (name == "speed") {  // a Python function, or the expression as text
      if (py::isinstance<py::str>(value)) {
        o.list.emplace_back("speed-expr", value.cast<std::string>());
      } else {
        const auto fn = value.cast<py::function>();
        o.inputs.speed = [fn](const job::SpeedPoint& p) {
          py::gil_scoped_acquire gil;
          py::dict d;
          d["s"] = p.s, d["S"] = p.S, d["K"] = p.K, d["kappa"] = p.kappa, d["x"] = p.x, d["y"] = p.y, d["z"] = p.z;
          return fn(py::module_::import("types").attr("SimpleNamespace")(**d)).cast<double>();
        };
      }
      continue;
    }
    if ((name == "increments" || name == "positions") && !py::isinstance<py::str>(value)) {
      std::vector<double> values;
      for (const py::handle v : value.cast<py::sequence>()) values.push_back(v.cast<double>());
      const std::string pseudo = kArray + name;
      o.arrays[pseudo] = NumberColumn{name, std::move(values), {}};
      o.list.emplace_back(name, pseudo);
      continue;
    }
    if (name == "features" && py::isinstance<py::dict>(value)) {
      // {"s": [...], "size": [...]} read as the features file would be.
      std::vector<std::string> names;
      std::vector<std::vector<double>> cols;
      for (const auto& [k, v] : value.cast<py::dict>()) {
        names.push_back(py::str(k));
        cols.push_back(v.cast<std::vector<double>>());
      }
      o.features = io::features_from_columns("features", names, cols);
      o.list.emplace_back(name, std::string(kArray) + "features");
      continue;
    }
    o.list.emplace_back(name, option_text(name, value));
  }
  const auto numbers = o.inputs.numbers;
  o.inputs.numbers = [numbers, arrays = o.arrays](const std::string& path) {
    const auto it = arrays.find(path);
    return it != arrays.end() ? it->second : numbers(path);
  };
  if (o.features) {
    const auto read = o.inputs.features;
    o.inputs.features = [read, table = *o.features](const std::string& path) {
      return path == std::string(kArray) + "features" ? table : read(path);
    };
  }
  return o;
}

bool is_fit_option(const std::string& name) {
  for (const job::OptionInfo& o : job::measure_options())
    if (name == o.name && name != "m1") return true;
  return false;
}

/// The input options given with the call's first argument: points, a file name (--in), or
/// None (with svg_path=).
void add_input(job::OptionList& list, const py::handle& curve) {
  if (py::isinstance<py::str>(curve)) list.emplace_back("in", curve.cast<std::string>());
}

/// The points of the first argument (an array) or of the input options.
PointData read_points(const py::handle& curve, const job::InputSpec& input) {
  if (curve.is_none() || py::isinstance<py::str>(curve)) return io::read_input(input);
  if (!input.svg_path.empty() || !input.path_id.empty() || input.subpath)
    fail("svg_path, path_id and subpath take the place of points: give one or the other");
  return points_of(curve);
}

/// Fills one NumPy array per column as the chunks come.
class ArraySink final : public job::SampleSink {
 public:
  void start(const job::SampleLayout& layout) override {
    py::gil_scoped_acquire gil;
    columns_.assign(layout.columns.begin(), layout.columns.end());
    for (const job::Column c : columns_) {
      const auto n = static_cast<py::ssize_t>(layout.count);
      if (job::integer_column(c)) {
        py::array_t<long long> a(n);
        ints_.push_back(a.mutable_data());
        arrays_.push_back(std::move(a));
        doubles_.push_back(nullptr);
      } else {
        py::array_t<double> a(n);
        doubles_.push_back(a.mutable_data());
        arrays_.push_back(std::move(a));
        ints_.push_back(nullptr);
      }
    }
  }
  void consume(const job::SampleChunk& chunk) override {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const double* v = chunk[columns_[i]];
      if (doubles_[i]) std::copy(v, v + chunk.size, doubles_[i] + chunk.first);
      else
        for (std::size_t j = 0; j < chunk.size; ++j) ints_[i][chunk.first + j] = static_cast<long long>(v[j]);
    }
  }
  py::dict result(const nlohmann::json& summary) const {
    py::dict out;
    for (std::size_t i = 0; i < columns_.size(); ++i) out[py::str(std::string(job::column_name(columns_[i])))] = arrays_[i];
    out["summary"] = py::module_::import("json").attr("loads")(summary.dump());
    return out;
  }

 private:
  std::vector<job::Column> columns_;
  std::vector<py::object> arrays_;
  std::vector<double*> doubles_;
  std::vector<long long*> ints_;
};

/// Keeps every column in arrays that grow (many paths: the total is known at the end), handed
/// to NumPy without a copy. Large arrays, in huge pages: fresh 4 KiB pages cost more than the
/// samples written into them.
class GrowingSink final : public job::SampleSink {
 public:
  /// Room for `rows` rows from the start (the total when it can be told: growing copies).
  explicit GrowingSink(std::size_t rows = 0) : reserve_(rows) {}
  void start(const job::SampleLayout& layout) override {
    columns_.assign(layout.columns.begin(), layout.columns.end());
    doubles_.clear();
    ints_.clear();
    for (const job::Column c : columns_) {
      doubles_.push_back(job::integer_column(c) ? nullptr : std::make_unique<LargeVector<double>>());
      ints_.push_back(job::integer_column(c) ? std::make_unique<LargeVector<long long>>() : nullptr);
      if (doubles_.back()) doubles_.back()->reserve(reserve_);
      if (ints_.back()) ints_.back()->reserve(reserve_);
    }
  }
  void consume(const job::SampleChunk& chunk) override {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const double* v = chunk[columns_[i]];
      if (doubles_[i]) doubles_[i]->insert(doubles_[i]->end(), v, v + chunk.size);
      else
        for (std::size_t j = 0; j < chunk.size; ++j) ints_[i]->push_back(static_cast<long long>(v[j]));
    }
  }
  py::dict result(const nlohmann::json& summary) {
    py::dict out;
    for (std::size_t i = 0; i < columns_.size(); ++i)
      out[py::str(std::string(job::column_name(columns_[i])))] =
          doubles_[i] ? owned(std::move(doubles_[i])) : owned(std::move(ints_[i]));
    out["summary"] = py::module_::import("json").attr("loads")(summary.dump());
    return out;
  }

 private:
  template <class T>
  static py::array owned(std::unique_ptr<LargeVector<T>> v) {
    LargeVector<T>* raw = v.release();
    py::capsule free(raw, [](void* p) { delete static_cast<LargeVector<T>*>(p); });
    return py::array_t<T>({static_cast<py::ssize_t>(raw->size())}, {static_cast<py::ssize_t>(sizeof(T))}, raw->data(),
                          free);
  }
  std::size_t reserve_;
  std::vector<job::Column> columns_;
  std::vector<std::unique_ptr<LargeVector<double>>> doubles_;
  std::vector<std::unique_ptr<LargeVector<long long>>> ints_;
};

void warn(const nlohmann::json& summary) {
  for (const std::string& w : job::warnings(summary))
    PyErr_WarnEx(PyExc_RuntimeWarning, ("splinepace: " + w).c_str(), 2);
}

/// The ids of the paths of each row, as NumPy values: whole numbers when every id is one (as in
/// the command's .npy output), else text.
py::object ids_of(const PathSet& set, const py::array_t<long long>& index) {
  bool whole = true;
  std::vector<long long> numbers;
  for (const std::string& id : set.ids) {
    long long v = 0;
    const auto r = std::from_chars(id.data(), id.data() + id.size(), v);
    whole = whole && r.ec == std::errc() && r.ptr == id.data() + id.size() && std::to_string(v) == id;
    numbers.push_back(v);
  }
  const py::ssize_t n = index.size();
  const long long* at = index.data();
  if (whole) {
    py::array_t<long long> out(n);
    for (py::ssize_t i = 0; i < n; ++i) out.mutable_data()[i] = numbers[static_cast<std::size_t>(at[i])];
    return std::move(out);
  }
  py::list names;
  for (const std::string& id : set.ids) names.append(py::str(id));
  return py::module_::import("numpy").attr("asarray")(names)[py::object(index)];
}

/// sample() on a file of many paths (group_by=, an .ndjson file): the command's run over many
/// paths, the id column first under the input's name for it.
py::dict sample_file_of_paths(const job::SampleSpec& spec, const py::object& curve) {
  if (!curve.is_none() && !py::isinstance<py::str>(curve))
    fail("group_by groups the rows of a file; for arrays of paths use sample_many()");
  const PathSet set = io::read_many(spec.input);
  GrowingSink sink;
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    summary = job::run_many(spec, set, sink);
  }
  warn(summary);
  py::dict got = sink.result(summary), out;
  out[py::str(set.id_name)] = ids_of(set, got["path"].cast<py::array_t<long long>>());
  for (const auto& [key, value] : got)
    if (py::str(key).cast<std::string>() != "path") out[key] = value;
  return out;
}

py::dict sample(const py::object& curve, const py::kwargs& kw) {
  Options o = options_of(kw);
  const bool fitted = py::isinstance<PySpline>(curve);
  if (fitted)
    for (const auto& [name, value] : o.list)
      if (is_fit_option(name))
        fail("--" + name + " belongs to the fit, and this spline is fitted already: give points instead, or the "
             "option to splinepace.fit()");
  add_input(o.list, curve);
  const job::SampleSpec spec = job::parse_sample_options(o.list, o.inputs);
  if (job::many_paths(spec.input)) return sample_file_of_paths(spec, curve);
  ArraySink sink;
  nlohmann::json summary;
  if (fitted) {
    const job::Path& path = curve.cast<const PySpline&>().path;
    py::gil_scoped_release release;
    summary = job::run_sample(spec, path, sink);
  } else {
    const PointData data = read_points(curve, spec.input);
    py::gil_scoped_release release;
    summary = job::run_sample(spec, data, sink);
  }
  warn(summary);
  return sink.result(summary);
}

/// Options for many paths: the command's, without the input ones (the paths are given).
Options many_options(const py::kwargs& kw) {
  Options o = options_of(kw);
  for (const auto& [name, value] : o.list)
    if (name == "in" || name == "svg-path" || name == "path-id" || name == "subpath" || name == "group-by" ||
        name == "coords")
      fail("--" + name + " names an input; sample_many takes the paths themselves");
  o.inputs.many_paths = true;
  return o;
}

py::dict sample_many(const py::sequence& paths, const std::optional<std::vector<std::string>>& ids,
                     const py::kwargs& kw) {
  Options o = many_options(kw);
  const job::SampleSpec spec = job::parse_sample_options(o.list, o.inputs);
  PathSet set;
  set.id_name = "path";
  const std::size_t n = py::len(paths);
  if (ids && ids->size() != n) fail("sample_many: one id per path");
  set.paths.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    PointData d = points_of(paths[i]);
    d.source = "sample_many";
    set.paths.push_back(std::move(d));
    set.ids.push_back(ids ? (*ids)[i] : std::to_string(i));
  }
  // Every path has --count samples (a skipped path fewer): the arrays never grow.
  GrowingSink sink(spec.count && !spec.spacing ? std::min(*spec.count * n, std::size_t{1} << 31) : 0);
  nlohmann::json summary;
  {
    py::gil_scoped_release release;
    summary = job::run_many(spec, set, sink);
  }
  warn(summary);
  return sink.result(summary);
}

/// A vector per element of `tau`: an array of shape tau.shape + (D,).
template <class F>
py::object per_tau(const py::array_t<double, py::array::forcecast>& tau, F value) {
  using V = decltype(value(0.0));
  constexpr int D = static_cast<int>(std::tuple_size_v<decltype(V::c)>);
  std::vector<py::ssize_t> shape(tau.shape(), tau.shape() + tau.ndim());
  shape.push_back(D);
  py::array_t<double> out(shape);
  for (py::ssize_t i = 0; i < tau.size(); ++i) {
    const V p = value(tau.data()[i]);
    for (int c = 0; c < D; ++c) out.mutable_data()[i * D + c] = p[static_cast<std::size_t>(c)];
  }
  return std::move(out);
}

py::object report(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

/// measure() and implicit(): the command's report of the curve, as a dict.
template <class Parse, class Report>
py::object report_of(const py::object& curve, const py::kwargs& kw, Parse parse, Report make) {
  Options o = options_of(kw);
  add_input(o.list, curve);
  const auto spec = parse(o.list);
  return report(make(spec, read_points(curve, spec.input)));
}

std::string options_help(const std::vector<job::OptionInfo>& table) {
  std::string out, group;
  for (const job::OptionInfo& o : table) {
    if (group != o.group) out += std::string("\n") + o.group + ":\n", group = o.group;
    std::string name = o.name;
    for (char& c : name)
      if (c == '-') c = '_';
    out += "  " + name + (*o.value ? std::string("=") + o.value : "") + ": " + o.help + "\n";
  }
  return out;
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
      .def_property_readonly("dimension", [](const PySpline& s) { return s.path.dimension(); }, "2 or 3")
      .def_property_readonly("length", [](const PySpline& s) { return s.path.length(); }, "exact arc length from P_1 to P_n")
      .def_property_readonly("tau_end", [](const PySpline& s) { return s.path.visit([](auto& f) { return f.spline.path_end(); }); },
                             "global parameter of P_n")
      .def_property_readonly("segments", [](const PySpline& s) {
            return s.path.visit([](auto& f) { return f.spline.path_segment_count(); }); }, "segments from P_1 to P_n")
      .def_property_readonly("closed", [](const PySpline& s) { return s.path.visit([](auto& f) { return f.spline.closed(); }); })
      .def_property_readonly("knots", [](const PySpline& s) {
            return s.path.visit([](auto& f) { return std::vector<double>(f.spline.knots().begin(), f.spline.knots().end()); }); },
            "global parameter at each knot")
      .def_property_readonly("summary", [](const PySpline& s) { return report(s.path.summary()); },
                             "what a run's summary says of the fit (input, curve, end, ...)")
      .def("evaluate", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau) {
            return s.path.visit([&](auto& f) {
              return per_tau(tau, [&](double t) { return f.spline.position(t); });
            });
          }, py::arg("tau"), "the point(s) at global parameter tau (array of shape tau.shape + (dim,))")
      .def("derivative", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau, int order) {
            return s.path.visit([&](auto& f) {
              return per_tau(tau, [&](double t) {
                const SegmentParam at = f.spline.locate(t);
                return f.spline.derivative(at.segment, at.t, order);
              });
            });
          }, py::arg("tau"), py::arg("order") = 1, "d^order P / dtau^order at tau (order 1, 2 or 3)")
      .def("s", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& tau) {
            return s.path.visit([&](auto& f) {
              py::array_t<double> out(std::vector<py::ssize_t>(tau.shape(), tau.shape() + tau.ndim()));
              for (py::ssize_t i = 0; i < tau.size(); ++i) out.mutable_data()[i] = f.table.length_at(tau.data()[i]);
              return out;
            });
          }, py::arg("tau"), "arc length s(tau) from P_1")
      .def("tau", [](const PySpline& s, const py::array_t<double, py::array::forcecast>& length) {
            return s.path.visit([&](auto& f) {
              py::array_t<double> out(std::vector<py::ssize_t>(length.shape(), length.shape() + length.ndim()));
              for (py::ssize_t i = 0; i < length.size(); ++i) {
                const SegmentParam at = f.table.param_at(length.data()[i]);
                out.mutable_data()[i] = f.spline.knots()[at.segment] + at.t;
              }
              return out;
            });
          }, py::arg("s"), "the inverse: global parameter tau(s)");

  m.def("fit", [](const py::object& points, const py::kwargs& kw) {
        std::optional<std::vector<std::array<double, 3>>> tcb;
        py::kwargs rest;
        for (const auto& [k, v] : kw) {
          if (py::str(k).cast<std::string>() == "tcb") {
            if (!v.is_none()) tcb = v.cast<std::vector<std::array<double, 3>>>();
          } else {
            rest[k] = v;
          }
        }
        Options o = options_of(rest);
        for (const auto& [name, value] : o.list)
          if (!is_fit_option(name)) fail("unknown option --" + name + " (fit takes the curve options; see help(splinepace.fit))");
        add_input(o.list, points);
        const job::MeasureSpec spec = job::parse_measure_options(o.list);
        const PointData data = points.is_none() || py::isinstance<py::str>(points) ? io::read_input(spec.input)
                                                                                   : points_of(points, tcb);
        py::gil_scoped_release release;
        return std::make_shared<PySpline>(PySpline{job::Path(data, spec.fit)});
      }, py::arg("points") = py::none(), py::pos_only(),
      ("Fit a curve through points (an array of shape (n, 2) or (n, 3), or a file name: the --in of the command),\n"
       "or along svg_path=DATA. Options are the command's curve options, '_' for '-'; tcb=[(tension, continuity,\n"
       "bias), ...] per point for kochanek-bartels. Raises splinepace.Error.\n" +
       options_help(job::measure_options())).c_str());

  m.def("svg_path", [](const std::string& d, std::optional<std::size_t> subpath, const std::string& extra) {
        job::OptionList list{{"svg-path", d}, {"extra", extra}};
        if (subpath) list.emplace_back("subpath", std::to_string(*subpath));
        const job::MeasureSpec spec = job::parse_measure_options(list);
        return std::make_shared<PySpline>(PySpline{job::Path(io::read_input(spec.input), spec.fit)});
      }, py::arg("d"), py::arg("subpath") = std::nullopt, py::arg("extra") = "none",
      "A Spline from SVG path data (M L H V C S Q T Z); extra='reflect' adds a straight run-out for the paper's method.");

  m.def("sample", &sample, py::arg("curve_or_points") = py::none(), py::pos_only(),
        ("Sample a curve as `splinepace sample` does, in-process.\n\n"
         "curve: a Spline (from fit), points (an (n, 2) or (n, 3) array, fitted with the curve options), a file\n"
         "name (the command's --in), or None with svg_path=DATA. Every option of the command is a keyword\n"
         "argument, '_' for '-'. Besides the command's: speed= an expression or a Python function of a point p\n"
         "(p.s, p.S, p.K, p.kappa, p.x, p.y, p.z); increments= and positions= arrays; features= a dict of\n"
         "arrays with a key 's'. Returns a dict of NumPy arrays keyed by the CSV's column names and 'summary',\n"
         "the command's summary. Raises splinepace.Error with the command's message.\n" +
         options_help(job::sample_options())).c_str());

  m.def("sample_many", &sample_many, py::arg("paths"), py::arg("ids") = std::nullopt, py::pos_only(),
        "Many paths (a sequence of (n_i, 2) or (n_i, 3) arrays) as one run: splinepace.sample_many() calls it.");
  m.def("sample_columns", [](int dimension, bool many, const py::kwargs& kw) {
        Options o = many_options(kw);
        std::vector<std::pair<std::string, bool>> out;
        for (const job::Column c : job::sample_columns(job::parse_sample_options(o.list, o.inputs), dimension, many))
          out.emplace_back(std::string(job::column_name(c)), job::integer_column(c));
        return out;
      }, py::arg("dimension"), py::arg("many"), py::pos_only(),
      "The columns (name, whole number?) a run with these options gives, in order.");

  m.def("measure", [](const py::object& curve, const py::kwargs& kw) {
        return report_of(curve, kw, job::parse_measure_options, job::measure_report);
      }, py::arg("points") = py::none(), py::pos_only(),
      ("What `splinepace measure` prints, as a dict: the exact and polyline lengths and each segment's.\n" +
       options_help(job::measure_options())).c_str());
  m.def("implicit", [](const py::object& curve, const py::kwargs& kw) {
        return report_of(curve, kw, job::parse_implicit_options, job::implicit_report);
      }, py::arg("points") = py::none(), py::pos_only(),
      ("What `splinepace implicit` prints, as a dict: each segment's coefficients and implicit form A..J.\n" +
       options_help(job::implicit_options())).c_str());

  m.def("options", [] {
        py::dict out;
        for (const auto& [name, table] : {std::pair{"sample", &job::sample_options()}, std::pair{"measure", &job::measure_options()},
                                          std::pair{"implicit", &job::implicit_options()}}) {
          py::list l;
          for (const job::OptionInfo& o : *table) l.append(py::make_tuple(o.name, o.value, o.group, o.help));
          out[name] = l;
        }
        return out;
      }, "The options of sample, measure and implicit: (name, value, group, help), as the command names them.");

  m.def("ease", [](const std::string& name, const py::array_t<double, py::array::forcecast>& theta) {
        const Easing e = Easing::parse(name);
        py::array_t<double> out(std::vector<py::ssize_t>(theta.shape(), theta.shape() + theta.ndim()));
        for (py::ssize_t i = 0; i < theta.size(); ++i) out.mutable_data()[i] = e(theta.data()[i]);
        return out;
      }, py::arg("name"), py::arg("theta"), "a CSS easing function evaluated at theta");
  m.def("accel_fractions", [](std::size_t count, double v0, double v1) { return accel_motion(count, v0, v1).fraction; },
        py::arg("count"), py::arg("v0") = 0.0, py::arg("v1") = 1.0, "the accel rule's path fractions");
  m.def("increments_positions", [](const std::vector<double>& d) { return increments_positions(d); }, py::arg("d"),
        "u_1 = 0, u_{k+1} = u_k + d_k");
  m.attr("__version__") = version_string;
}
