#include "splinepace/io/numbers.hpp"

#include <algorithm>

#include "splinepace/error.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {

NumberColumn parse_number_column(std::string_view text, const std::string& source) {
  const CsvTable table = parse_csv(text, source);
  if (table.columns > 1)
    throw Error(ErrorCode::parse_error, (table.rows() ? table.where(0) : source + ":" + std::to_string(table.header_line)) +
                                            ": expected one number per line, got " + std::to_string(table.columns) +
                                            " columns");
  if (table.rows() == 0) throw Error(ErrorCode::parse_error, source + ": no numbers (the file is empty)");
  return {source, table.values, table.lines};
}

NumberColumn read_number_column(const std::string& path) {
  return parse_number_column(read_text(path), display_name(path));
}

}  // namespace splinepace::io
