// CSV tables of numbers: an optional header row, '#' comments (whole-line or trailing),
// blank lines, CRLF line ends, a UTF-8 byte-order mark and scientific notation accepted.
// Fields are separated by commas; surrounding spaces and tabs are ignored.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace splinepace::io {

struct CsvTable {
  std::string source;                ///< file name for messages
  std::vector<std::string> header;   ///< column names; empty when the file has no header
  std::size_t header_line = 0;       ///< 1-based line of the header (0 without one)
  std::size_t columns = 0;
  std::vector<double> values;        ///< row-major, rows() * columns, all finite
  std::vector<std::size_t> lines;    ///< 1-based source line of each row

  std::size_t rows() const { return lines.size(); }
  double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
  /// Index of a named column, or columns when there is no such column.
  std::size_t column(std::string_view name) const;
  /// "FILE:LINE" of a row.
  std::string where(std::size_t row) const;
};

/// Parses CSV text. The first content row is a header when none of its fields is a number.
/// @throws splinepace::Error (parse_error) "FILE:LINE: what is wrong" for a field that is not
///         a number, NaN or Inf, a number out of the double range, rows with different
///         numbers of fields, more than max_columns columns.
CsvTable parse_csv(std::string_view text, const std::string& source, std::size_t max_columns = 64);

}  // namespace splinepace::io
