#include "splinepace/io/input.hpp"

#include <string>

#include "splinepace/error.hpp"
#include "splinepace/io/features.hpp"
#include "splinepace/io/numbers.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/svg_path.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {
namespace {

[[noreturn]] void usage(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

}  // namespace

PointData read_input(const job::InputSpec& input) {
  const std::string& in = input.in;
  const bool svg_file = in.size() > 4 && in.compare(in.size() - 4, 4, ".svg") == 0;
  if (!input.svg_path.empty() && !in.empty()) usage("give --in or --svg-path, not both");
  if (input.svg_path.empty() && in.empty()) usage("--in FILE (or --svg-path DATA) is required");
  if (input.svg_path.empty() && !svg_file) {
    if (!input.path_id.empty() || input.subpath) usage("--path-id and --subpath belong to SVG input");
    return read_points(in, PointColumns{input.coords});
  }
  if (!input.coords.empty()) usage("--coords names the columns of a CSV file, not of SVG input");
  if (!input.svg_path.empty() && !input.path_id.empty()) usage("--path-id chooses a path of an SVG file; --svg-path is one");
  const std::vector<BezierSegment<2>> segs = input.svg_path.empty()
                                                 ? read_svg_file_path(in, input.path_id, input.subpath)
                                                 : parse_svg_path(input.svg_path, input.subpath);
  PointData data;
  data.source = input.svg_path.empty() ? display_name(in) : "--svg-path";
  data.dimension = 2;
  data.control_polygon = true;
  const auto add = [&](const Vec2& p) {
    data.coords.push_back(p[0]);
    data.coords.push_back(p[1]);
    data.lines.push_back(0);
  };
  add(segs.front().p[0]);
  for (const auto& s : segs) add(s.p[1]), add(s.p[2]), add(s.p[3]);
  return data;
}

PathSet read_many(const job::InputSpec& input) {
  const std::string& in = input.in;
  if (in.empty()) usage(input.svg_path.empty() ? "--in FILE is required" : "--group-by groups the rows of a CSV file; --svg-path is one path");
  if (!input.path_id.empty() || input.subpath) usage("--path-id and --subpath belong to SVG input, not to many paths");
  const auto ends = [&](const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return in.size() > n && in.compare(in.size() - n, n, suffix) == 0;
  };
  if (ends(".svg")) usage("--group-by groups the rows of a CSV file; " + in + " is SVG");
  if (ends(".json")) usage("--group-by groups the rows of a CSV file; for many paths in JSON give NDJSON (one {\"id\": ..., \"points\": [...]} per line, in a .ndjson file)");
  const std::string text = read_text(in);
  const std::string name = display_name(in);
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool ndjson = ends(".ndjson") || ends(".jsonl") || (first != std::string::npos && text[first] == '{');
  if (ndjson) {
    if (!input.coords.empty()) usage("--coords names the columns of a CSV file; " + name + " is NDJSON");
    return parse_paths_ndjson(text, name, input.group_by.empty() ? "id" : input.group_by);
  }
  return parse_paths_csv(text, name, input.group_by, PointColumns{input.coords});
}

job::OptionInputs file_readers() {
  job::OptionInputs r;
  r.numbers = [](const std::string& path) { return read_number_column(path); };
  r.features = [](const std::string& path) { return read_features(path); };
  return r;
}

}  // namespace splinepace::io
