#include "splinepace/io/features.hpp"

#include <algorithm>
#include <cmath>

#include "splinepace/error.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw Error(ErrorCode::parse_error, where + ": " + what);
}

}  // namespace

FeatureTable features_from_csv(const CsvTable& t) {
  if (t.header.empty())
    fail(t.rows() ? t.where(0) : t.source, "a features file needs a header naming its columns (s and the features)");
  const std::string head = t.source + ":" + std::to_string(t.header_line);
  const std::size_t sc = t.column("s");
  if (sc == t.columns) fail(head, "a features file needs a column s (the arc length as a fraction 0..1)");
  if (t.columns < 2) fail(head, "a features file needs at least one feature column besides s");
  if (t.rows() == 0) fail(t.source, "the features file has no rows");
  const std::vector<std::string> builtins = expr::speed_variables(nullptr);
  FeatureTable out;
  out.source = t.source;
  for (std::size_t c = 0; c < t.columns; ++c) {
    if (c == sc) continue;
    const std::string& name = t.header[c];
    if (std::find(builtins.begin(), builtins.end(), name) != builtins.end())
      fail(head, "feature column " + quote_value(name) + " has the name of a built-in variable");
    if (std::find(out.names.begin(), out.names.end(), name) != out.names.end())
      fail(head, "feature column " + quote_value(name) + " appears twice");
    out.names.push_back(name);
    std::vector<double> v(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) v[r] = t.at(r, c);
    out.values.push_back(std::move(v));
  }
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double s = t.at(r, sc);
    if (!(s >= 0.0 && s <= 1.0)) fail(t.where(r), "s = " + std::to_string(s) + " is outside 0..1 (s is a fraction of the path)");
    if (r > 0 && !(s > out.s.back()))
      fail(t.where(r), "s must increase strictly from row to row (the file is unsorted or has a repeated s)");
    out.s.push_back(s);
  }
  return out;
}

FeatureTable read_features(const std::string& path) {
  return features_from_csv(parse_csv(read_text(path), display_name(path)));
}

FeatureTable features_from_columns(const std::string& source, const std::vector<std::string>& names,
                                   const std::vector<std::vector<double>>& columns) {
  CsvTable t;
  t.source = source;
  t.header = names;
  t.columns = columns.size();
  const std::size_t rows = columns.empty() ? 0 : columns[0].size();
  for (const auto& c : columns)
    if (c.size() != rows) throw Error(ErrorCode::invalid_argument, source + ": every column needs the same number of values");
  for (std::size_t r = 0; r < rows; ++r) {
    for (const auto& c : columns) {
      if (!std::isfinite(c[r])) throw Error(ErrorCode::invalid_argument, source + ": values must be finite numbers");
      t.values.push_back(c[r]);
    }
    t.lines.push_back(r + 1);
  }
  return features_from_csv(t);
}

}  // namespace splinepace::io
