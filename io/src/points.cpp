#include "splinepace/io/points.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_map>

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
  for (const char* name : {"tension", "continuity", "bias", "roll"})
    if (first.find(name) != std::string_view::npos) out.emplace_back(name);
  return out;
}

}  // namespace

namespace {

bool known_column(const std::string& name, const std::string& id_column) {
  return name == "x" || name == "y" || name == "z" || name == "tension" || name == "continuity" || name == "bias" ||
         name == "roll" ||
         (!id_column.empty() && name == id_column);
}

/// A CSV of points as a table, with the columns of the coordinates (and of the Kochanek–Bartels
/// parameters where the header has them; `columns` when there are none) found; `id_column`,
/// if given, is kept as text (many paths).
struct PointTable {
  CsvTable table;
  std::vector<std::size_t> cols;  // the coordinates' columns
  std::size_t tension, continuity, bias, roll;  // table.columns where absent
  bool tcb = false;
};

PointTable point_table(std::string_view text, const std::string& source, const PointColumns& columns,
                       const std::string& id_column) {
  const std::vector<std::string>& coords = columns.coords;
  if (!coords.empty() && coords.size() != 2 && coords.size() != 3)
    throw Error(ErrorCode::invalid_argument, "--coords names 2 or 3 columns (x,y or x,y,z), got " + std::to_string(coords.size()));
  PointTable p;
  CsvTable& table = p.table;
  const std::string unknown_hint =
      "; expected x, y and optionally z, tension, continuity, bias, roll" +
      (id_column.empty() ? std::string() : " and the --group-by column " + quote_value(id_column)) +
      " (or name the coordinates with --coords, e.g. --coords x,y, and the other columns are ignored)";
  if (!id_column.empty()) {
    std::size_t header_line = 0;
    const std::vector<std::string> header = csv_header(text, &header_line);
    if (header.empty()) fail(source, "--group-by needs a header row naming the columns (" + id_column + ",x,y...)");
    if (std::find(header.begin(), header.end(), id_column) == header.end())
      fail(source + ":" + std::to_string(header_line),
           "no column " + quote_value(id_column) + " in the header (--group-by names the column of the path ids)");
  }
  if (coords.empty()) {
    // Unknown columns first (their values may not be numbers at all).
    std::size_t header_line = 0;
    const std::vector<std::string> header = csv_header(text, &header_line);
    for (const std::string& name : header)
      if (std::all_of(name.begin(), name.end(), [](unsigned char c) { return c >= 0x20 && c != 0x7f; }) &&
          !known_column(name, id_column))
        fail(source + ":" + std::to_string(header_line), "unknown column " + quote_value(name) + unknown_hint);
    if (id_column.empty()) {
      table = parse_csv(text, source, 8);
    } else {
      CsvOptions o;
      o.max_columns = 8;
      o.text = {id_column};
      table = parse_csv(text, source, o);
    }
  } else {
    // Only the named columns (and the Kochanek-Bartels ones, where the header has them) are
    // read as numbers; the others are ignored on purpose.
    CsvOptions o;
    o.max_columns = 4096;
    o.numbers = coords;
    for (std::string& name : tcb_names_in(text)) o.numbers.push_back(std::move(name));
    if (!id_column.empty()) o.text = {id_column};
    table = parse_csv(text, source, o);
    for (std::size_t i = 0; i < coords.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (coords[i] == coords[j]) throw Error(ErrorCode::invalid_argument, "--coords names " + quote_value(coords[i]) + " twice");
  }
  if (table.rows() == 0) fail(source, "no data points (the input is empty)");
  if (!coords.empty()) {
    for (const std::string& name : coords) {
      if (name == id_column) throw Error(ErrorCode::invalid_argument, "--coords and --group-by name the same column " + quote_value(name));
      p.cols.push_back(table.column(name));
    }
  } else if (!table.header.empty()) {
    const std::size_t x = table.column("x"), y = table.column("y"), z = table.column("z");
    if (x == table.columns || y == table.columns)
      fail(source + ":" + std::to_string(table.header_line), "the header must name columns x and y (and optionally z)");
    p.cols = {x, y};
    if (z != table.columns) p.cols.push_back(z);
  } else {
    if (table.columns != 2 && table.columns != 3)
      fail(table.where(0), "expected 2 or 3 columns (x,y or x,y,z), got " + std::to_string(table.columns));
    for (std::size_t c = 0; c < table.columns; ++c) p.cols.push_back(c);
  }
  p.tension = table.column("tension");
  p.continuity = table.column("continuity");
  p.bias = table.column("bias");
  p.roll = table.header.empty() ? table.columns : table.column("roll");
  p.tcb = !table.header.empty() &&
          (p.tension != table.columns || p.continuity != table.columns || p.bias != table.columns);
  return p;
}

/// Rows [r0, r1) of the table as points.
PointData rows_to_points(PointTable& p, std::size_t r0, std::size_t r1, bool take_all) {
  const CsvTable& table = p.table;
  PointData out;
  out.source = table.source;
  out.dimension = static_cast<int>(p.cols.size());
  out.lines.assign(table.lines.begin() + static_cast<std::ptrdiff_t>(r0), table.lines.begin() + static_cast<std::ptrdiff_t>(r1));
  bool in_order = p.cols.size() == table.columns;  // x, y[, z] and nothing else: the values as they are
  for (std::size_t c = 0; c < p.cols.size(); ++c) in_order = in_order && p.cols[c] == c;
  if (in_order && take_all) {
    out.coords = std::move(p.table.values);
  } else {
    out.coords.reserve((r1 - r0) * p.cols.size());
    for (std::size_t r = r0; r < r1; ++r)
      for (std::size_t c : p.cols) out.coords.push_back(table.at(r, c));
  }
  if (p.roll != table.columns)
    for (std::size_t r = r0; r < r1; ++r) out.roll.push_back(table.at(r, p.roll));
  if (p.tcb)
    for (std::size_t r = r0; r < r1; ++r) {
      out.tension.push_back(p.tension != table.columns ? table.at(r, p.tension) : 0.0);
      out.continuity.push_back(p.continuity != table.columns ? table.at(r, p.continuity) : 0.0);
      out.bias.push_back(p.bias != table.columns ? table.at(r, p.bias) : 0.0);
    }
  return out;
}

}  // namespace

PointData parse_points_csv(std::string_view text, const std::string& source, const PointColumns& columns) {
  PointTable p = point_table(text, source, columns, "");
  const std::size_t rows = p.table.rows();
  return rows_to_points(p, 0, rows, true);
}

PathSet parse_paths_csv(std::string_view text, const std::string& source, const std::string& id_column,
                        const PointColumns& columns) {
  PointTable p = point_table(text, source, columns, id_column);
  const CsvTable& table = p.table;
  PathSet set;
  set.id_name = id_column;
  std::unordered_map<std::string_view, std::size_t> first_line;  // id -> line of its first row
  std::size_t r0 = 0;
  for (std::size_t r = 1; r <= table.rows(); ++r) {
    if (r < table.rows() && table.text[r] == table.text[r0]) continue;
    const std::string& id = table.text[r0];
    if (id.empty()) fail(table.where(r0), "the " + id_column + " column is empty: every row needs its path's id");
    if (const auto [it, fresh] = first_line.emplace(id, table.lines[r0]); !fresh)
      fail(table.where(r0), "path " + quote_value(id) + " appears again after other paths (its rows began at line " +
                                std::to_string(it->second) + "); the rows of a path must be together");
    set.paths.push_back(rows_to_points(p, r0, r, false));
    set.ids.push_back(id);
    r0 = r;
  }
  return set;
}

namespace {

/// The "points" array of a JSON document into `out`, errors at `where`; every point on `line`.
void json_points(const nlohmann::json& pts, const std::string& where, std::size_t line, PointData& out) {
  if (!pts.is_array()) fail(where, "\"points\" must be an array of [x, y] or [x, y, z] arrays");
  if (pts.empty()) fail(where, "no data points (\"points\" is empty)");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const std::string name = "points[" + std::to_string(i) + "]";
    if (!p.is_array() || (p.size() != 2 && p.size() != 3))
      fail(where, name + " must be an array of 2 or 3 numbers");
    if (out.dimension == 0) out.dimension = static_cast<int>(p.size());
    if (static_cast<int>(p.size()) != out.dimension)
      fail(where, name + " has " + std::to_string(p.size()) + " coordinates, points[0] has " +
                      std::to_string(out.dimension));
    for (std::size_t c = 0; c < p.size(); ++c) {
      if (!p[c].is_number())
        fail(where, name + "[" + std::to_string(c) + "] is " + (p[c].is_null() ? "null" : p[c].type_name()) +
                        ", expected a number");
      const double v = p[c].get<double>();
      if (!std::isfinite(v)) fail(where, name + "[" + std::to_string(c) + "] is not a finite number");
      out.coords.push_back(v);
    }
    out.lines.push_back(line);
  }
}

}  // namespace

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
  PointData out;
  out.source = source;
  json_points(doc["points"], source, 0, out);
  return out;
}

PathSet parse_paths_ndjson(std::string_view text, const std::string& source, const std::string& id_key) {
  PathSet set;
  set.id_name = id_key;
  std::unordered_map<std::string, std::size_t> first_line;
  std::size_t line_no = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = source + ":" + std::to_string(line_no);
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(line.begin(), line.end());
    } catch (const nlohmann::json::exception& e) {
      std::string what = e.what();
      if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
      fail(where, "invalid JSON: " + what);
    }
    if (!doc.is_object() || !doc.contains("points"))
      fail(where, "expected one JSON object per line, {\"" + id_key + "\": ..., \"points\": [[x, y], ...]}");
    if (!doc.contains(id_key)) fail(where, "no \"" + id_key + "\": every path needs its id");
    const auto& id = doc[id_key];
    std::string name;
    if (id.is_string()) name = id.get<std::string>();
    else if (id.is_number_integer()) name = id.dump();
    else fail(where, "\"" + id_key + "\" must be a string or a whole number, not " + std::string(id.type_name()));
    if (name.empty()) fail(where, "\"" + id_key + "\" is empty");
    if (const auto [it, fresh] = first_line.emplace(name, line_no); !fresh)
      fail(where, "path " + quote_value(name) + " appears twice (first at line " + std::to_string(it->second) + ")");
    PointData out;
    out.source = source;
    json_points(doc["points"], where, line_no, out);
    if (!set.paths.empty() && out.dimension != set.paths.front().dimension)
      fail(where, "path " + quote_value(name) + " has " + std::to_string(out.dimension) + " coordinates, path " +
                      quote_value(set.ids.front()) + " has " + std::to_string(set.paths.front().dimension) +
                      ": every path needs the same dimension");
    set.paths.push_back(std::move(out));
    set.ids.push_back(std::move(name));
  }
  if (set.paths.empty()) fail(source, "no paths (the input is empty)");
  return set;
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
