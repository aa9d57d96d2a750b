// A column of numbers, one per line (rule files: --increments, --positions), with the
// source line of each so that errors can name it. The CSV conventions of csv.hpp apply: an
// optional one-word header, '#' comments, blank lines.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "splinepace/input_data.hpp"

namespace splinepace::io {

using NumberColumn = splinepace::NumberColumn;  // input_data.hpp

/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." for a value that is not a finite
///         number, more than one number on a line, or no numbers at all.
NumberColumn parse_number_column(std::string_view text, const std::string& source);

/// Reads a file ("-" for stdin) and parses it as above.
NumberColumn read_number_column(const std::string& path);

}  // namespace splinepace::io
