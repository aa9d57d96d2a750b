// 41 samples at constant speed on the paper's figure-eight, from an installed splinepace.
#include <cmath>
#include <cstdio>
#include <splinepace/splinepace.hpp>
#include <vector>

int main() {
  std::vector<splinepace::Vec2> pts;
  for (int k = 0; k <= 19; ++k) {  // 19 points and the additional 20th (= P2)
    const double phi = std::acos(-1.0) * (0.5 + 2.0 * (k == 19 ? 1 : k) / 18.0);
    pts.push_back({{100 * std::cos(phi), 100 * std::sin(phi) * std::cos(phi)}});
  }
  splinepace::FitOptions<2> opt;
  opt.extra = splinepace::ExtraPoint::last;
  const auto spline = splinepace::fit_cubic_spline<2>(pts, opt);
  const splinepace::ArcLengthTable<2> table(spline);
  const auto samples = splinepace::place_exact(table, splinepace::map_to_targets(splinepace::uniform_positions(41), table.path_length()));
  std::printf("length %.10f\nsample 21 %.10f %.10f\n", table.path_length(), samples[20].point[0], samples[20].point[1]);
  return std::fabs(table.path_length() - 609.4715014447673) < 1e-9 ? 0 : 1;
}
