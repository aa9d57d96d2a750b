// The options of a run as text, named as the command names them (--rule, --speed-expr, ...):
// the one place where option text becomes a SampleSpec, so that the command, the Python module
// (keyword arguments, '_' for '-') and the web page accept the same options with the same
// messages. The table of options (names, groups, help) is here too: the command builds its
// --help from it and the Python module its docstring.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "splinepace/input_data.hpp"
#include "splinepace/job/reports.hpp"
#include "splinepace/job/sample_spec.hpp"

namespace splinepace::job {

/// One option: `name` without the leading "--", the name of its value ("" for a flag), the
/// group it is listed under, and one line of help.
struct OptionInfo {
  const char* name;
  const char* value;
  const char* group;
  const char* help;
};

/// The groups, in the order the help lists them; the README's reference has a section of
/// each name in the same order (CTest ReadmeFollowsTheHelp checks it).
inline constexpr const char* group_input = "Input";
inline constexpr const char* group_curve = "Curves";
inline constexpr const char* group_rule = "Rules";
inline constexpr const char* group_method = "Methods";
inline constexpr const char* group_time = "Time";
inline constexpr const char* group_frames = "Frames";
inline constexpr const char* group_output = "Output";
inline constexpr const char* group_paper = "The paper's method";

/// The options of `splinepace sample` that the job layer takes (the command adds its own
/// output options: --out, --format, --summary-only, --svg, --animate).
const std::vector<OptionInfo>& sample_options();

/// Options as given: (name without "--", value text), in order; a flag's value is "true".
using OptionList = std::vector<std::pair<std::string, std::string>>;

/// What the options cannot carry as text: how to read the files they name (rule files,
/// features; the front end supplies the readers, io::file_readers(), so that the job layer
/// reads no files itself), and a speed function in place of --speed-expr (Python).
struct OptionInputs {
  std::function<NumberColumn(const std::string& path)> numbers;
  std::function<FeatureTable(const std::string& path)> features;
  std::function<double(const SpeedPoint&)> speed;
  /// The front end gives many paths itself (Python's sample_many): --on-error applies.
  bool many_paths = false;
};

/// The spec of `sample` options; reads the rule files they name, then validate()s it.
/// @throws Error (invalid_argument) for an unknown option, a bad value or options that do not
///         go together (exit status 2 in the command); what the readers and validate() throw.
SampleSpec parse_sample_options(const OptionList& options, const OptionInputs& inputs);

/// The options of `splinepace measure` (the fit's and --m1) and `splinepace implicit` (the
/// fit's and --local), and their specs.
const std::vector<OptionInfo>& measure_options();
const std::vector<OptionInfo>& implicit_options();
MeasureSpec parse_measure_options(const OptionList& options);
ImplicitSpec parse_implicit_options(const OptionList& options);

/// --m1 and other counts: a whole number in [lo, hi], else a usage error naming the option.
std::size_t parse_whole(const std::string& option, const std::string& text, std::size_t lo, std::size_t hi);
/// A finite number, else a usage error naming the option.
double parse_number(const std::string& option, const std::string& text);

}  // namespace splinepace::job
