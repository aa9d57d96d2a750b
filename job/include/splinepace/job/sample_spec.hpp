// One sampling run described as data: where the points come from, how the curve is fitted,
// the rule and its parameters, the method, the time axis, laps, threads and the output columns.
// Every front end (the command, the Python module, the web page) makes one from its own
// options (options.hpp: the command's names, shared) and runs it with run_sample (run.hpp);
// validate() checks it with the command's messages.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "splinepace/cubic_spline.hpp"
#include "splinepace/curvature_rule.hpp"
#include "splinepace/frames.hpp"
#include "splinepace/input_data.hpp"
#include "splinepace/job/columns.hpp"
#include "splinepace/paper_method.hpp"
#include "splinepace/time_optimal.hpp"

namespace splinepace::job {

/// Where the points come from; read by the front end (io::read_input), not by the job.
struct InputSpec {
  std::string in;        ///< a CSV, JSON or SVG file, "-" for stdin
  std::string svg_path;  ///< SVG path data instead of a file
  std::string path_id;   ///< the path of an SVG file
  std::optional<std::size_t> subpath;
  std::vector<std::string> coords;  ///< a CSV file's coordinate columns by name (empty: x, y[, z])
  /// Many paths: the CSV column (or NDJSON key) that holds each row's path id; an .ndjson
  /// (.jsonl) input is many paths with the key "id" without it.
  std::string group_by;
};

/// True for many paths: --group-by, or an .ndjson or .jsonl file.
bool many_paths(const InputSpec& input);

enum class Curve { natural, catmull_rom, kochanek_bartels, bezier };

/// How the curve is fitted through the points (cubic_spline.hpp, interpolants.hpp).
struct FitSpec {
  Curve curve = Curve::natural;
  Parameterization param = Parameterization::chord;  ///< the natural spline's knot intervals
  EndCondition end = EndCondition::natural;
  ExtraPoint extra = ExtraPoint::none;
  std::vector<double> start_tangent, end_tangent;  ///< clamped ends, D numbers each (empty: none)
  double alpha = 0.5;                              ///< Catmull–Rom / Kochanek–Bartels knot exponent
};

/// Constant speed.
struct UniformRule {};
/// Constant acceleration from speed v0 to v1 (relative units).
struct AccelRule {
  double v0 = 0.0, v1 = 1.0;
};
/// A CSS easing function of the time fraction.
struct EaseRule {
  std::string easing;
};
/// What a speed function sees at a place on the path: the speed expression's variables.
struct SpeedPoint {
  double s;      ///< arc length as a fraction 0..1
  double S;      ///< arc length
  double K;      ///< [HN] eq. (5)
  double kappa;  ///< |curvature|
  double x, y, z;
};
/// The speed at each place: an expression (muParser) with optional features, or a function.
struct SpeedRule {
  std::string expression;
  std::optional<FeatureTable> features;
  std::function<double(const SpeedPoint&)> function;  ///< used instead of the expression when set
};
/// Equal amounts of bending between samples ([HN] §3-1).
struct CurvatureRule {
  CurvatureOptions options;
  std::optional<bool> polyline_axis;  ///< the paper's length axis; default: for the paper's method only
};
/// u_1 = 0, u_{k+1} = u_k + d_k from a column of numbers or an expression in i.
struct IncrementsRule {
  std::optional<NumberColumn> values;
  std::string expression;
};
/// u_1..u_M given.
struct PositionsRule {
  NumberColumn values;
};
/// The fastest motion within a machine's limits (time_optimal.hpp), sampled at --fps (times
/// (k - 1)/F before the traversal time T, then T) or --count M (evenly over T).
struct LimitsRule {
  MachineLimits limits;
};
using Rule =
    std::variant<UniformRule, AccelRule, EaseRule, SpeedRule, CurvatureRule, IncrementsRule, PositionsRule, LimitsRule>;

/// The rule's name as the command spells it (--rule NAME).
const char* rule_name(const Rule& rule);
/// True for the rules defined in time (uniform, accel, ease, speed, limits).
bool defined_in_time(const Rule& rule);

enum class Method { exact, paper, fast };
const char* method_name(Method m);

struct MethodSpec {
  Method method = Method::exact;
  double tolerance = 1e-6;  ///< fast: the bound on |s - L| as a fraction of the ideal step L/(M-1)
  bool verify = false;      ///< fast: measure each sample's s exactly (else s is the target, within the bound)
  PaperOptions paper;       ///< paper; its m1 is also the curvature rule's polyline axis
};

/// Orientation along the path: in 3D a frame per sample (its quaternion, and with `vectors` its
/// tangent and up), in 2D the heading. No mode: no frames.
struct FrameSpec {
  std::optional<FrameMode> mode;
  std::optional<Vec3> up;  ///< rmf: the first frame's up (--up); up: the up vector (--frame up:X,Y,Z)
  ClosedTwist closed_twist = ClosedTwist::distribute;
  Vec3 forward_axis{{1.0, 0.0, 0.0}}, up_axis{{0.0, 0.0, 1.0}};  ///< --axes: the local axes
  bool vectors = false;   ///< --frame-vectors: tx, ty, tz, ux, uy, uz
  std::string roll_expr;  ///< --roll-expr: a bank about the tangent, degrees (the speed rule's variables)
};

/// What a run over many paths does with a path that fails: stop the run (its error names the
/// path), or leave the path out (listed in the summary).
enum class OnError { stop, skip };

struct SampleSpec {
  InputSpec input;
  FitSpec fit;
  Rule rule;
  MethodSpec method;
  std::optional<std::size_t> count;     ///< samples M, first and last included
  /// Constant speed by distance instead of count: a sample every `spacing` units of arc length
  /// from P_1, the last at P_n (the last interval shorter), or with `spacing_fit` the spacing
  /// adjusted so that the path divides into equal intervals. Needs the uniform rule.
  std::optional<double> spacing;
  bool spacing_fit = false;
  std::optional<double> duration, fps;  ///< the time axis (seconds, frames per second)
  std::size_t laps = 1;                 ///< closed paths: the rule runs over laps times the loop
  unsigned threads = 0;                 ///< workers (0: one per core); the samples do not depend on it
  FrameSpec frame;                      ///< orientation along the path
  std::string columns;                  ///< output columns, comma-separated (empty: all the run has)
  OnError on_error = OnError::stop;     ///< many paths (run_many): a path that fails
};

/// Checks the values of a spec that do not need the points (counts, the time axis, laps,
/// the rule's parameters, the method's options), with the command's messages.
/// @throws Error (invalid_argument) for bad usage; (bad_rule_input) for unusable rule input
///         (naming the file and line of a rule file).
void validate(const SampleSpec& spec);

}  // namespace splinepace::job
