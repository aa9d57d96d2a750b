// The WebAssembly module of the web page: the real `splinepace` command line, run in the
// browser on files in Emscripten's in-memory file system, and the command's input reader, so
// that the page can show and drag the points of a loaded file or SVG path.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <sys/stat.h>

#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "figures.hpp"
#include "run.hpp"
#include "splinepace/io/input.hpp"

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

}  // namespace

EMSCRIPTEN_BINDINGS(splinepace_web) {
  emscripten::function("run", &run);
  emscripten::function("readInput", &read_input);
  emscripten::function("figureEightCsv", &figure_eight_csv);
}
