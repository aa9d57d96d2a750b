// A column of numbers, one per line (rule files: --increments, --positions), with the
// source line of each so that errors can name it. The CSV conventions of csv.hpp apply: an
// optional one-word header, '#' comments, blank lines.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace splinepace::io {

struct NumberColumn {
  std::string source;
  std::vector<double> values;      ///< all finite
  std::vector<std::size_t> lines;  ///< 1-based source line of each value

  std::size_t size() const { return values.size(); }
  /// "FILE:LINE" of value i (i past the end: the last value).
  std::string where(std::size_t i) const;
};

/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." for a value that is not a finite
///         number, more than one number on a line, or no numbers at all.
NumberColumn parse_number_column(std::string_view text, const std::string& source);

/// Reads a file ("-" for stdin) and parses it as above.
NumberColumn read_number_column(const std::string& path);

}  // namespace splinepace::io
