#include "splinepace/io/points.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "splinepace/error.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw Error(ErrorCode::parse_error, where + ": " + what);
}

/// 1-based line of a byte offset.
std::size_t line_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

namespace {

/// The header's name of the Kochanek–Bartels parameter columns it has (read only with --coords).
std::vector<std::string> tcb_names_in(std::string_view text) {
  std::vector<std::string> out;
  const std::size_t end = text.find('\n');
  const std::string_view first = text.substr(0, end);
  for (const char* name : {"tension", "continuity", "bias"})
    if (first.find(name) != std::string_view::npos) out.emplace_back(name);
  return out;
}

}  // namespace

PointData parse_points_csv(std::string_view text, const std::string& source, const PointColumns& columns) {
  const std::vector<std::string>& coords = columns.coords;
  if (!coords.empty() && coords.size() != 2 && coords.size() != 3)
    throw Error(ErrorCode::invalid_argument, "--coords names 2 or 3 columns (x,y or x,y,z), got " + std::to_string(coords.size()));
  CsvTable table;
  if (coords.empty()) {
    // Unknown columns first (their values may not be numbers at all).
    std::size_t header_line = 0;
    for (const std::string& name : csv_header(text, &header_line))
      if (std::all_of(name.begin(), name.end(), [](unsigned char c) { return c >= 0x20 && c != 0x7f; }) && name != "x" && name != "y" && name != "z" && name != "tension" && name != "continuity" && name != "bias")
        fail(source + ":" + std::to_string(header_line), "unknown column " + quote_value(name) +
                         "; expected x, y and optionally z, tension, continuity, bias (or name the coordinates with "
                         "--coords, e.g. --coords x,y, and the other columns are ignored)");
    table = parse_csv(text, source, 8);
  } else {
    // Only the named columns (and the Kochanek-Bartels ones, where the header has them) are
    // read as numbers; the others are ignored on purpose.
    CsvOptions o;
    o.max_columns = 4096;
    o.numbers = coords;
    for (std::string& name : tcb_names_in(text)) o.numbers.push_back(std::move(name));
    table = parse_csv(text, source, o);
    for (std::size_t i = 0; i < coords.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (coords[i] == coords[j]) throw Error(ErrorCode::invalid_argument, "--coords names " + quote_value(coords[i]) + " twice");
  }
  PointData out;
  out.source = source;
  std::vector<std::size_t> cols;
  if (table.rows() == 0) fail(source, "no data points (the input is empty)");
  if (!coords.empty()) {
    for (const std::string& name : coords) cols.push_back(table.column(name));
  } else if (!table.header.empty()) {
    for (const auto& name : table.header)
      if (name != "x" && name != "y" && name != "z" && name != "tension" && name != "continuity" && name != "bias")
        fail(source + ":" + std::to_string(table.header_line),
             "unknown column " + quote_value(name) +
                 "; expected x, y and optionally z, tension, continuity, bias (or name the coordinates with --coords, "
                 "e.g. --coords x,y, and the other columns are ignored)");
    const std::size_t x = table.column("x"), y = table.column("y"), z = table.column("z");
    if (x == table.columns || y == table.columns)
      fail(source + ":" + std::to_string(table.header_line), "the header must name columns x and y (and optionally z)");
    cols = {x, y};
    if (z != table.columns) cols.push_back(z);
  } else {
    if (table.columns != 2 && table.columns != 3)
      fail(table.where(0),
           "expected 2 or 3 columns (x,y or x,y,z), got " + std::to_string(table.columns));
    for (std::size_t c = 0; c < table.columns; ++c) cols.push_back(c);
  }
  out.dimension = static_cast<int>(cols.size());
  out.lines = table.lines;
  bool in_order = cols.size() == table.columns;  // x, y[, z] and nothing else: the values as they are
  for (std::size_t c = 0; c < cols.size(); ++c) in_order = in_order && cols[c] == c;
  if (in_order) {
    out.coords = std::move(table.values);
  } else {
    out.coords.reserve(table.rows() * cols.size());
    for (std::size_t r = 0; r < table.rows(); ++r)
      for (std::size_t c : cols) out.coords.push_back(table.at(r, c));
  }
  const std::size_t tc = table.column("tension"), cc = table.column("continuity"), bc = table.column("bias");
  if (!table.header.empty() && (tc != table.columns || cc != table.columns || bc != table.columns))
    for (std::size_t r = 0; r < table.rows(); ++r) {
      out.tension.push_back(tc != table.columns ? table.at(r, tc) : 0.0);
      out.continuity.push_back(cc != table.columns ? table.at(r, cc) : 0.0);
      out.bias.push_back(bc != table.columns ? table.at(r, bc) : 0.0);
    }
  return out;
}

PointData parse_points_json(std::string_view text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: ...".
    if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    fail(source + ":" + std::to_string(line_of(text, e.byte == 0 ? 0 : e.byte - 1)), "invalid JSON: " + what);
  } catch (const nlohmann::json::exception& e) {
    fail(source, std::string("invalid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("points"))
    fail(source, "expected a JSON object with \"points\": [[x, y], ...]");
  const auto& pts = doc["points"];
  if (!pts.is_array()) fail(source, "\"points\" must be an array of [x, y] or [x, y, z] arrays");
  if (pts.empty()) fail(source, "no data points (\"points\" is empty)");
  PointData out;
  out.source = source;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const std::string name = "points[" + std::to_string(i) + "]";
    if (!p.is_array() || (p.size() != 2 && p.size() != 3))
      fail(source, name + " must be an array of 2 or 3 numbers");
    if (out.dimension == 0) out.dimension = static_cast<int>(p.size());
    if (static_cast<int>(p.size()) != out.dimension)
      fail(source, name + " has " + std::to_string(p.size()) + " coordinates, points[0] has " +
                       std::to_string(out.dimension));
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (!p[c].is_number())
        fail(source, name + "[" + std::to_string(c) + "] is " + (p[c].is_null() ? "null" : p[c].type_name()) +
                         ", expected a number");
      const double v = p[c].get<double>();
      if (!std::isfinite(v)) fail(source, name + "[" + std::to_string(c) + "] is not a finite number");
      out.coords.push_back(v);
    }
    out.lines.push_back(0);
  }
  return out;
}

PointData read_points(const std::string& path, const PointColumns& columns) {
  const std::string text = read_text(path);
  const std::string name = display_name(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool json = ends_with(path, ".json") || (first != std::string::npos && text[first] == '{');
  if (json && !columns.coords.empty())
    throw Error(ErrorCode::invalid_argument, "--coords names the columns of a CSV file; " + name + " is JSON");
  return json ? parse_points_json(text, name) : parse_points_csv(text, name, columns);
}

}  // namespace splinepace::io
