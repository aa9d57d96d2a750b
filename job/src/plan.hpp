// What a run knows before and after it meets a path: the rule's inputs evaluated and checked
// once (rule files, the easing, the expressions), the sample count and the time axis (which
// --spacing takes from the path's length), and the rule's motion on the fitted path. Internal
// to the job layer.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "splinepace/easing.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/input_data.hpp"
#include "splinepace/job/columns.hpp"
#include "splinepace/job/path.hpp"
#include "splinepace/job/sample_spec.hpp"
#include "splinepace/motion.hpp"
#include "splinepace/time_optimal.hpp"

namespace splinepace::job {

/// The sample count and the time axis of a run on one path.
struct Timing {
  std::size_t count = 0;
  std::optional<double> duration;  ///< seconds, when there is a time axis
  std::optional<double> fps;
  /// --spacing: the arc length between samples (0: --count's equal parts).
  double spacing = 0.0;
  /// The limits rule with --fps: samples at k / fps before the duration, then at the duration.
  bool fps_grid = false;
};

/// The rule's inputs, checked, and the timing where it does not need the path. An expression
/// keeps evaluation state: a plan serves one thread.
struct Plan {
  Timing timing;                 ///< without --spacing; with it, timing_on() gives each path's
  std::vector<double> relative;  ///< positions of the increments and positions rules
  std::optional<Easing> easing;
  std::optional<expr::SpeedExpression> speed;
  const NumberColumn* file = nullptr;  ///< the rule's file, if it has one
};

/// @throws Error (invalid_argument) for options out of range or that do not go together; what
///         the rule's inputs throw (a rule file's bad line, an expression that does not parse).
Plan make_plan(const SampleSpec& spec);

/// The timing on a path whose distance travelled (length times laps) is `travelled`.
/// @throws Error (invalid_argument) when --spacing gives more than 10^9 samples.
Timing timing_on(const SampleSpec& spec, const Plan& plan, double travelled);

/// The rule's motion (fractions of the distance travelled, with rates where the rule defines
/// them) on the fitted path.
template <int D>
Motion build_motion(const SampleSpec& spec, const Plan& plan, const Timing& timing, const Fitted<D>& f);


/// The limits rule's motion: samples at the times of `timing` (--fps, or --count M evenly over
/// T), with the profile's speed and acceleration as the rates and the times themselves.
template <int D>
Motion limits_motion(const TimeOptimalProfile<D>& profile, const Timing& timing);

/// The rule file of the increments or positions rule, if it has one.
const NumberColumn* rule_file(const Rule& rule);

nlohmann::json rule_summary(const SampleSpec& spec, const Plan& plan);
/// The columns a run of `spec` has on paths of `dimension` (`many`: a run over many paths): a
/// time axis with --duration or --fps and always for the limits rule (defined in time).
ColumnSet run_columns(const SampleSpec& spec, int dimension, bool many);

/// null without a time axis; `kinematics` says how speed and acceleration were found.
nlohmann::json time_summary(const SampleSpec& spec, const Timing& timing, const char* kinematics = nullptr);

/// Where sample k (0-based) goes: the distance travelled from P_1, and with it the lap and the
/// arc length within the loop.
struct Placement {
  double travelled;  ///< cumulative target
  double within;     ///< target within the path, in [0, L]
  long long lap;     ///< from 1; 0 or less before the start (a back easing on a closed path)
};

/// @throws Error (bad_rule_input) for a sample off an open path.
Placement locate_target(double fraction, std::size_t k, std::size_t count, std::size_t laps, double length,
                        bool closed);

}  // namespace splinepace::job
