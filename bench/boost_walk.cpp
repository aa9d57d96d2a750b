// The Boost.Math composite (boost_composite.hpp) as a program, timed from outside by
// scripts/end-to-end exactly as the command is: read a CSV of points (x,y per line, one header
// line), fit the natural spline (chord parameter), build the Gauss-Kronrod table, place M
// targets at constant speed. Prints a checksum of the parameters so that nothing is skipped.
//   splinepace_boost_walk walk.csv M
#include <charconv>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "boost_composite.hpp"

int main(int argc, char** argv) {
  std::size_t count = 0;
  const std::string m = argc > 2 ? argv[2] : "";
  if (argc != 3 || std::from_chars(m.data(), m.data() + m.size(), count).ec != std::errc() || count < 2) {
    std::fprintf(stderr, "usage: splinepace_boost_walk POINTS.csv M (M >= 2)\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  std::string line;
  std::vector<splinepace::Vec2> pts;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    double x = 0, y = 0;
    const auto comma = line.find(',');
    std::from_chars(line.data(), line.data() + comma, x);
    std::from_chars(line.data() + comma + 1, line.data() + line.size(), y);
    pts.push_back({{x, y}});
  }
  const auto spline = splinepace::fit_cubic_spline<2>(pts, {});
  bench::BoostComposite boost_way(spline);
  const double length = boost_way.path_length();
  double checksum = 0.0;
  for (std::size_t k = 0; k < count; ++k)
    checksum += boost_way.tau_at(length * (static_cast<double>(k) / static_cast<double>(count - 1)));
  std::printf("%zu samples, length %.17g, checksum %.17g\n", count, length, checksum);
  return 0;
}
