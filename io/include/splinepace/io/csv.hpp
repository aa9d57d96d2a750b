// CSV tables of numbers: an optional header row, '#' comments (whole-line or trailing),
// blank lines, CRLF line ends, a UTF-8 byte-order mark and scientific notation accepted.
// Fields are separated by commas; surrounding spaces and tabs are ignored; a field in double
// quotes may hold commas and '#', and "" for a quote (RFC 4180, within one line). Columns a
// caller names can be kept as text or skipped (CsvOptions).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace splinepace::io {

/// Which columns are numbers. By default every column must be; with `numbers` only the header
/// columns named there are (the others are skipped unread), and the columns named in `text` are
/// kept as text.
struct CsvOptions {
  std::size_t max_columns = 64;
  std::vector<std::string> numbers;  ///< empty: every column not in `text`
  std::vector<std::string> text;
};

struct CsvTable {
  std::string source;                ///< file name for messages
  std::vector<std::string> header;   ///< column names; empty when the file has no header
  std::size_t header_line = 0;       ///< 1-based line of the header (0 without one)
  std::size_t columns = 0;
  std::vector<double> values;        ///< row-major, rows() * columns, all finite (0 where not a number column)
  std::vector<std::size_t> text_columns;  ///< the columns kept as text, in order
  std::vector<std::string> text;          ///< row-major over text_columns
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
/// The same with named columns kept as text or skipped (a header is then required).
/// @throws Error (parse_error) also for a named column the header lacks.
CsvTable parse_csv(std::string_view text, const std::string& source, const CsvOptions& options);

/// The header's column names, or nothing when the first content row holds a number (no header).
/// `line`, if given, gets the header's 1-based line.
std::vector<std::string> csv_header(std::string_view text, std::size_t* line = nullptr);

/// Quotes a field for CSV output where it needs it (a comma, a quote, '#', leading or trailing
/// space): in double quotes, quotes doubled (RFC 4180).
std::string csv_field(std::string_view text);

}  // namespace splinepace::io
