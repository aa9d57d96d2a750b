// Curves shared by the benchmarks.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "splinepace/vec.hpp"

namespace bench {

/// A planar random walk of n points with step lengths uniform in [0.2, 1.8] (seeded, so
/// every run measures the same curve).
inline std::vector<splinepace::Vec2> random_walk(std::size_t n, unsigned seed = 42) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * 3.14159265358979323846), len(0.2, 1.8);
  std::vector<splinepace::Vec2> pts;
  splinepace::Vec2 p{};
  for (std::size_t i = 0; i < n; ++i) {
    pts.push_back(p);
    const double a = angle(rng), l = len(rng);
    p += splinepace::Vec2{{l * std::cos(a), l * std::sin(a)}};
  }
  return pts;
}

}  // namespace bench
