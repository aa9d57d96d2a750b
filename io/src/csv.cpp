#include "splinepace/io/csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

enum class Parsed { number, not_a_number, out_of_range, not_finite };

Parsed parse_double(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return Parsed::not_a_number;
  const auto r = detail::from_chars(field.data(), field.data() + field.size(), value);
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  if (r.ec != std::errc() || r.ptr != field.data() + field.size()) return Parsed::not_a_number;
  if (!std::isfinite(value)) return Parsed::not_finite;
  return Parsed::number;
}

/// The end of a content line: before a '#' that is not inside quotes.
std::size_t content_end(std::string_view line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    else if (line[i] == '#' && !quoted) return i;
  }
  return line.size();
}

/// Splits a content line into trimmed fields (quoted ones with their quotes), stopping with an
/// error past max fields.
bool split_fields(std::string_view line, std::vector<std::string_view>& fields, std::size_t max) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    std::size_t comma = start;
    bool quoted = false;
    while (comma < line.size() && (quoted || line[comma] != ',')) {
      if (line[comma] == '"') quoted = !quoted;
      ++comma;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    if (fields.size() > max) return false;
    if (comma >= line.size()) return true;
    start = comma + 1;
  }
}

[[noreturn]] void fail_at(const std::string& source, std::size_t line, const std::string& what) {
  throw Error(ErrorCode::parse_error, source + ":" + std::to_string(line) + ": " + what);
}

/// A header name fit to appear unquoted in a message: short, letters, digits, '_' or '-'.
bool plain_name(const std::string& name) {
  if (name.empty() || name.size() > 40) return false;
  for (unsigned char c : name)
    if (!(std::isalnum(c) || c == '_' || c == '-')) return false;
  return true;
}

/// A field without its quotes ("" inside quotes is one quote).
std::string unquote(std::string_view s) {
  if (s.size() < 2 || s.front() != '"' || s.back() != '"') return std::string(trim(s));
  std::string out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    out += s[i];
    if (s[i] == '"' && s[i + 1] == '"') ++i;
  }
  return out;
}

}  // namespace

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return columns;
}

std::string CsvTable::where(std::size_t row) const { return source + ":" + std::to_string(lines[row]); }

CsvTable parse_csv(std::string_view text, const std::string& source, std::size_t max_columns) {
  CsvOptions options;
  options.max_columns = max_columns;
  return parse_csv(text, source, options);
}

std::vector<std::string> csv_header(std::string_view text, std::size_t* line_no) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::string_view> fields;
  std::size_t number = 0;
  for (std::size_t pos = 0; pos <= text.size();) {
    ++number;
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    line = trim(line.substr(0, content_end(line)));
    if (line.empty()) continue;
    if (!split_fields(line, fields, 4096)) return {};
    std::vector<std::string> names;
    double v;
    for (auto f : fields) {
      if (parse_double(f, v) != Parsed::not_a_number) return {};
      names.push_back(unquote(f));
    }
    if (line_no) *line_no = number;
    return names;
  }
  return {};
}

std::string csv_field(std::string_view text) {
  const bool plain = !text.empty() && text.find_first_of(",\"#\r\n") == std::string_view::npos && text.front() != ' ' &&
                     text.back() != ' ';
  if (plain) return std::string(text);
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvTable parse_csv(std::string_view text, const std::string& source, const CsvOptions& options) {
  const std::size_t max_columns = options.max_columns;
  const bool selective = !options.numbers.empty() || !options.text.empty();
  // Per column: 0 a number, 1 text, 2 skipped (known once the header is read).
  std::vector<unsigned char> kind;
  CsvTable table;
  table.source = source;
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<std::string_view> fields;
  std::size_t line_no = 0;
  bool first = true;
  // Room for every line at once (a count of newlines is cheap): growing by doubling would copy
  // the values several times, each time into fresh memory.
  const std::size_t line_estimate = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  table.lines.reserve(line_estimate);
  bool reserved = false;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    line = line.substr(0, content_end(line));
    line = trim(line);
    if (line.empty()) continue;
    if (!split_fields(line, fields, max_columns))
      fail_at(source, line_no, "more than " + std::to_string(max_columns) + " columns");
    if (first) {
      first = false;
      bool any_number = false;
      double v;
      for (auto f : fields)
        if (parse_double(f, v) != Parsed::not_a_number) any_number = true;
      if (!any_number) {
        for (auto f : fields) {
          std::string name = unquote(f);
          if (name.empty()) fail_at(source, line_no, "empty column name in the header");
          for (unsigned char ch : name)
            if (ch < 0x20 || ch == 0x7f)
              fail_at(source, line_no, "neither numbers nor a header of column names: " + quote_value(f) +
                                           " (binary data?)");
          for (const auto& seen : table.header)
            if (seen == name) fail_at(source, line_no, "column " + quote_value(name) + " appears twice in the header");
          table.header.push_back(std::move(name));
        }
        table.columns = fields.size();
        table.header_line = line_no;
        if (selective) {
          kind.assign(table.columns, options.numbers.empty() ? 0 : 2);
          for (const auto* names : {&options.numbers, &options.text})
            for (const std::string& name : *names) {
              const std::size_t c = table.column(name);
              if (c == table.columns)
                fail_at(source, line_no, "no column " + quote_value(name) + " in the header");
              kind[c] = names == &options.text ? 1 : 0;
            }
          for (std::size_t c = 0; c < table.columns; ++c)
            if (kind[c] == 1) table.text_columns.push_back(c);
        }
        continue;
      }
      if (selective) fail_at(source, line_no, "the first row must be a header naming the columns");
      table.columns = fields.size();
    }
    if (!reserved) {
      table.values.reserve(line_estimate * table.columns);
      table.text.reserve(line_estimate * table.text_columns.size());
      reserved = true;
    }
    if (fields.size() != table.columns)
      fail_at(source, line_no, "row has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(table.columns) +
           " like the " + (table.header.empty() ? "first row" : "header"));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0.0;
      if (selective && kind[c] != 0) {  // text or skipped
        if (kind[c] == 1) table.text.push_back(unquote(fields[c]));
        table.values.push_back(0.0);
        continue;
      }
      const std::string_view field = fields[c].size() >= 2 && fields[c].front() == '"' && fields[c].back() == '"'
                                         ? trim(fields[c].substr(1, fields[c].size() - 2))
                                         : fields[c];
      const Parsed parsed = parse_double(field, v);
      if (parsed != Parsed::number) {  // the column's name only for the message
        const std::string col = table.header.empty() || !plain_name(table.header[c]) ? "column " + std::to_string(c + 1)
                                                                                    : table.header[c];
        switch (parsed) {
          case Parsed::number: break;
          case Parsed::not_a_number:
            fail_at(source, line_no, fields[c].empty() ? col + " is empty" : col + " is not a number: " + quote_value(fields[c]));
          case Parsed::out_of_range: fail_at(source, line_no, col + " is out of the range of a double: " + quote_value(fields[c]));
          case Parsed::not_finite: fail_at(source, line_no, col + " is " + (std::isnan(v) ? "NaN" : "infinite") + "; values must be finite");
        }
      }
      table.values.push_back(v);
    }
    table.lines.push_back(line_no);
  }
  return table;
}

}  // namespace splinepace::io
