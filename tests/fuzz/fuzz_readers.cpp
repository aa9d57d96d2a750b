// The text readers: points as CSV or JSON, rule files, features, SVG path data. Any input must give data or
// a splinepace::Error, never a crash, a hang or non-finite data.
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "splinepace/error.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/io/features.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/numbers.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/svg_path.hpp"
#include "splinepace/arc_length.hpp"

FUZZ_TARGET(readers) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using splinepace::Error;
  try {
    const auto pts = splinepace::io::parse_points_csv(text, "fuzz.csv");
    for (double v : pts.coords) fuzz::require(std::isfinite(v), "CSV point not finite");
    fuzz::require(pts.dimension == 2 || pts.dimension == 3, "CSV dimension");
  } catch (const Error&) {
  }
  try {
    const auto pts = splinepace::io::parse_points_json(text, "fuzz.json");
    for (double v : pts.coords) fuzz::require(std::isfinite(v), "JSON point not finite");
  } catch (const Error&) {
  }
  try {
    const auto col = splinepace::io::parse_number_column(text, "fuzz.txt");
    for (double v : col.values) fuzz::require(std::isfinite(v), "number column not finite");
  } catch (const Error&) {
  }
  try {
    const auto f = splinepace::io::features_from_csv(splinepace::io::parse_csv(text, "features.csv"));
    for (std::size_t i = 1; i < f.s.size(); ++i) fuzz::require(f.s[i] > f.s[i - 1], "features unsorted");
  } catch (const Error&) {
  }
  try {
    const auto segs = splinepace::io::parse_svg_path(text);
    for (const auto& b : segs)
      for (const auto& p : b.p) fuzz::require(splinepace::all_finite(p), "SVG path point not finite");
    const auto path = splinepace::bezier_path<2>(segs);
    const splinepace::ArcLengthTable<2> table(path);
    fuzz::require(std::isfinite(table.path_length()), "SVG path length not finite");
  } catch (const Error&) {
  }
  return 0;
}
