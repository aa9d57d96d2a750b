// A run's input as the front ends read it: the points of a CSV, JSON or SVG file or of SVG
// path data, and the readers of the files that options name (job::OptionInputs).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "splinepace/input_data.hpp"
#include "splinepace/job/options.hpp"

namespace splinepace::io {

/// The points of `in` (CSV or JSON, "-" for stdin; an .svg file: its path `path_id`) or of SVG
/// path data `svg_path`; an SVG path gives its control polygon P0, C, C, P1, ...
/// (PointData::control_polygon), `subpath` choosing one of several.
/// @throws Error (invalid_argument) for both or neither of `in` and `svg_path`, or SVG options
///         without SVG input; what the readers throw.
PointData read_input(const job::InputSpec& input);

/// The paths of many-path input (job::many_paths): a CSV grouped by input.group_by, or an
/// .ndjson / .jsonl file (its id key input.group_by, default "id"); stdin with --group-by is
/// NDJSON when it starts with '{'.
/// @throws Error (invalid_argument) for SVG input or a JSON file; what the readers throw.
PathSet read_many(const job::InputSpec& input);

/// The readers of rule files (read_number_column) and features (read_features).
job::OptionInputs file_readers();

}  // namespace splinepace::io
