// A run over many independent paths with one description: each path fitted and sampled as
// run_sample would do it alone (the same numbers, bitwise), the paths spread over a pool of
// threads, their samples handed to one sink in path order with a leading path column (the
// path's index in the set). What `splinepace sample --group-by`, NDJSON input and
// splinepace.sample_many() in Python run.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "splinepace/input_data.hpp"
#include "splinepace/job/sample_sink.hpp"
#include "splinepace/job/sample_spec.hpp"

namespace splinepace::job {

/// Runs `spec` on every path of `paths` (spec.input is not read). The sink's start() gets a
/// count of 0 (the total is known only at the end) and chunks whose rows run on across paths
/// (SampleChunk::first counts rows of the output); a path's rows are never split between the
/// workers of a chunk, and a path of more than chunk_samples samples comes in chunks of its own.
///
/// A path that fails (its fit, its rule, its samples) stops the run with an Error whose message
/// starts with the path's place, "FILE:LINE: path ID: ..." (the lowest such path: the same
/// whatever the thread count), or with spec.on_error == skip is left out of the output and
/// listed in the summary.
///
/// The summary: input, dimension, the fit options, rule, method, paths (in the input),
/// paths_sampled, samples, failures and failed ([{"path": ID, "line": ..., "error": ...}]),
/// count (when every path has the same), length {total, min, max} over the paths sampled, time
/// (null without a time axis; with --spacing the duration varies), max_abs_s_error and
/// max_rel_step_error (the largest over the paths), threads, warnings, timings_ms.
/// @throws Error (invalid_argument) for bad usage (validate()) and for paths of different
///         dimensions; the failing path's error as above.
nlohmann::json run_many(const SampleSpec& spec, const PathSet& paths, SampleSink& sink);

}  // namespace splinepace::job
