// Fit and place with arbitrary numbers and options: every sample that comes out is finite,
// on the path, in order, and the last is P_n; the fast method's bound is finite and holds; the
// paper's method and the curvature rule either work or throw splinepace::Error.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "splinepace/splinepace.hpp"

using namespace splinepace;

FUZZ_TARGET(fit_place) {
  fuzz::Bytes in(data, size);
  FitOptions<2> opt;
  const uint8_t o = in.byte();
  opt.parameterization = static_cast<Parameterization>(o % 3);
  opt.end = static_cast<EndCondition>((o / 3) % 4);
  opt.extra = static_cast<ExtraPoint>((o / 12) % 3);
  if (opt.end == EndCondition::clamped) {
    opt.start_tangent = Vec2{{in.number(), in.number()}};
    opt.end_tangent = Vec2{{in.number(), in.number()}};
  }
  const std::size_t count = 2 + in.byte() % 64;
  std::vector<Vec2> pts;
  while (!in.empty() && pts.size() < 64) pts.push_back(Vec2{{in.number(), in.number()}});
  try {
    const CubicSpline<2> spline = fit_cubic_spline<2>(pts, opt);
    const ArcLengthTable<2> table(spline);
    const double L = table.path_length();
    fuzz::require(std::isfinite(L) && L > 0, "length");
    const auto samples = place_exact(table, map_to_targets(uniform_positions(count), L));
    for (std::size_t k = 0; k < samples.size(); ++k) {
      fuzz::require(all_finite(samples[k].point) && std::isfinite(samples[k].s), "sample not finite");
      fuzz::require(k == 0 || samples[k].s >= samples[k - 1].s - 1e-9 * L, "arc length decreases");
      // The arc length at the sample, measured again from the table, is the target.
      const double s = table.length_at(SegmentParam{samples[k].segment, samples[k].t});
      fuzz::require(std::fabs(s - samples[k].target) <= 1e-9 * L, "sample off its target");
    }
    fuzz::require(samples.back().point == spline.path_end_point(), "last sample is not P_n");
    // The fast method at a tolerance from 1 down to 1e-14 of the step (the top bits of the
    // options byte): its build ends, its bound is finite and holds at every sample, against
    // the table's arc length, which is itself accurate to arc_length_relative_accuracy of each
    // segment, so of the arc length s up to the sample (the bound's own rounding term counts
    // the sample's segment only: a path with segments from 1e32 to 1e112 long went 1.45 times
    // past it at the rounding floor, 7e-14 of L).
    {
      const double step = L / static_cast<double>(count - 1);
      const FastInverse<2> inverse(table, std::pow(10.0, -2.0 * ((o / 36) % 8)) * step);
      fuzz::require(std::isfinite(inverse.error_bound()), "fast bound not finite");
      fuzz::require(inverse.piece_count() <= 64 * table.panel_count() + 4096 + 64, "fast pieces without end");
      FastPlacer<2> placer(inverse);
      for (std::size_t k = 1; k <= count; ++k) {
        const Sample<2> f = placer.place(uniform_target(k, count, L));
        const double s = table.length_at(SegmentParam{f.segment, f.t});
        fuzz::require(all_finite(f.point), "fast sample not finite");
        fuzz::require(std::fabs(s - f.target) <= inverse.error_bound() + 8 * arc_length_relative_accuracy * s +
                                                       8 * DBL_EPSILON * L,
                      "fast bound broken");
      }
    }
    try {
      const PaperResult p = place_paper(table, uniform_positions(count));
      for (const auto& s : p.samples) fuzz::require(all_finite(s.point), "paper sample not finite");
    } catch (const Error&) {
    }
    try {
      for (double s : curvature_positions_exact(table, count)) fuzz::require(std::isfinite(s), "curvature rule");
    } catch (const Error&) {
    }
  } catch (const Error&) {
  }
  return 0;
}
