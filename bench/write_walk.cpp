// Writes the benchmarks' random walk (bench_curves.hpp) as a CSV file of points, so that the
// command can be timed from outside on the very curve the benchmarks use:
//   splinepace_walk [N] > walk.csv   (N = 10000 by default)
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_curves.hpp"

int main(int argc, char** argv) {
  std::size_t n = 10000;
  if (argc > 1) {
    const std::string text = argv[1];
    const auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 2) {
      std::fprintf(stderr, "splinepace_walk: the point count must be a whole number >= 2, got '%s'\n", argv[1]);
      return 2;
    }
  }
  std::printf("x,y\n");
  for (const auto& p : bench::random_walk(n)) std::printf("%.17g,%.17g\n", p[0], p[1]);
  return 0;
}
