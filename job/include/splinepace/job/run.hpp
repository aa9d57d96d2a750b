// One sampling run: the rule's targets along the fitted path, placed by the method, with the
// time axis and laps, handed to a sink chunk by chunk; the summary is returned. This is what
// `splinepace sample`, splinepace.sample() in Python and the web page all do.
//
// The samples do not depend on the number of threads, bitwise: the samples are placed in
// blocks of `placement_block` that start at fixed sample indices (a multiple of the block),
// each block with a fresh march, whatever the worker that takes it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "splinepace/input_data.hpp"
#include "splinepace/job/path.hpp"
#include "splinepace/job/sample_sink.hpp"
#include "splinepace/job/sample_spec.hpp"

namespace splinepace::job {

/// Samples per placement block (each placed by its own march) and per chunk handed to a sink.
inline constexpr std::size_t placement_block = 4096;
inline constexpr std::size_t chunk_samples = 16 * placement_block;

/// The samples' count: --count, a rule file's and --duration x --fps, which must agree.
/// @throws Error (invalid_argument) when they disagree or none gives it, or for --spacing, whose
///         count comes with the path (the overload below).
std::size_t sample_count(const SampleSpec& spec);
/// The same on a path: --spacing's count from its length.
std::size_t sample_count(const SampleSpec& spec, const Path& path);

/// Fits the points as spec.fit says, then runs the spec on that path. The summary holds the
/// fit (Path::summary), the rule, the method and its report, count, length, threads, laps,
/// time, max_abs_s_error, max_rel_step_error, warnings (only when there are any) and timings_ms.
/// @throws Error as validate(), the fit, the rule and the method (the run stops at the first
///         error; a sink may have received earlier chunks).
nlohmann::json run_sample(const SampleSpec& spec, const PointData& points, SampleSink& sink);
/// The same on a path fitted before (spec.fit and spec.input are not used).
nlohmann::json run_sample(const SampleSpec& spec, const Path& path, SampleSink& sink);

/// The columns a run of `spec` writes on paths of `dimension` (2 or 3), in order: --columns or
/// all the run has; `many` puts the path column first (run_many).
/// @throws Error (invalid_argument) for --columns naming a column the run does not have.
std::vector<Column> sample_columns(const SampleSpec& spec, int dimension, bool many);

/// The summary's warnings (one line each; the command prints them as "splinepace: warning: ...").
std::vector<std::string> warnings(const nlohmann::json& summary);

}  // namespace splinepace::job
