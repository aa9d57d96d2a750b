// [HN] sample method 2, as docs/paper-notes.md §2 reads it; see the header.
#include "splinepace/paper_method.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "splinepace/error.hpp"
#include "splinepace/implicit.hpp"
#include "splinepace/measures.hpp"
#include "splinepace/rules.hpp"

namespace splinepace {
namespace {

/// Arc length from P_1 to global tau, also past the end of the spline (extrapolation).
double arc_length_at(const ArcLengthTable<2>& table, double tau) {
  const CubicSpline<2>& s = table.spline();
  const double end = s.knots().back();
  if (tau <= end) return table.length_at(std::max(tau, 0.0));
  const std::size_t last = s.segments().size() - 1;
  const Segment<2>& seg = s.segments()[last];
  const double t0 = seg.h, t1 = tau - s.knots()[last];
  double extra = 0;
  const int pieces = 16;
  for (int k = 0; k < pieces; ++k)
    extra += gauss_arc_length(seg, t0 + (t1 - t0) * k / pieces, t0 + (t1 - t0) * (k + 1) / pieces);
  return table.total_length() + extra;
}

/// (segment, t) of tau, the last segment extended past its end.
SegmentParam locate_extended(const CubicSpline<2>& s, double tau) {
  if (tau <= s.knots().back()) return s.locate(std::max(tau, 0.0));
  const std::size_t last = s.segments().size() - 1;
  return {last, tau - s.knots()[last]};
}

}  // namespace

PaperResult place_paper(const ArcLengthTable<2>& table, std::span<const double> relative, const PaperOptions& opt) {
  const CubicSpline<2>& spline = table.spline();
  const auto segs = spline.segments();
  const std::size_t last_segment = segs.size() - 1;
  PaperResult out;
  // [HN] §3-1: L_total from the sample method 1 polyline (the Fig. 1 axis), or exact.
  out.total_length = opt.length == LengthAxis::polyline ? method1_length(spline, opt.m1) : table.path_length();
  const std::vector<double> targets = map_to_targets(relative, out.total_length);
  const std::size_t count = targets.size();

  std::vector<ImplicitCubic> implicit;
  if (opt.gradient != Gradient::parametric) {
    implicit.reserve(segs.size());
    for (const auto& seg : segs)
      implicit.push_back(opt.gradient == Gradient::implicit ? implicitize(seg) : implicitize_local(seg));
  }

  std::vector<SegmentParam> raw(count);
  raw[0] = {0, 0.0};
  std::size_t i = 0;
  double tp = 0.0;
  PaperStats& st = out.stats;
  for (std::size_t k = 1; k < count; ++k) {
    double T = targets[k] - targets[k - 1];  // T_k (paper-notes §5.5: M - 1 distances)
    while (true) {
      const Segment<2>& seg = segs[i];
      const Vec2 p = seg.position(tp);
      const Vec2 d1 = seg.first_derivative(tp);
      const Vec2 normal{{d1[1], -d1[0]}};
      Vec2 g = normal;
      if (opt.gradient != Gradient::parametric) {
        g = implicit[i].gradient(p);  // eq. (9)
        if (!(std::isfinite(g[0]) && std::isfinite(g[1])) || (g[0] == 0.0 && g[1] == 0.0)) {
          g = normal;  // F identically 0 (a3 = b3 = 0) or the double point: fall back
          ++st.fallbacks;
        }
      }
      // eq. (8) steps in x when |F_x| <= |F_y|, eq. (10) in y otherwise.
      const bool in_x = std::fabs(g[0]) <= std::fabs(g[1]);
      const std::size_t c = in_x ? 0 : 1;
      const double r = g[1 - c] != 0.0 ? g[c] / g[1 - c] : 0.0;
      const double stretch = std::sqrt(1.0 + r * r);
      // Corrected eq. (11): |M| = T / sqrt(1 + r^2), in the direction of travel sigma.
      const double m_abs = T / stretch;
      const double a1 = seg.a[1][c], a2 = seg.a[2][c], a3 = seg.a[3][c];
      const double lin = (3 * a3 * tp + 2 * a2) * tp + a1, quad = 3 * a3 * tp + a2;
      const double sigma = lin >= 0 ? 1.0 : -1.0;
      // eq. (11): a3 dt^3 + (3 a3 t_p + a2) dt^2 + (3 a3 t_p^2 + 2 a2 t_p + a1) dt = sigma |M|.
      auto g11 = [&](double dt) { return sigma * (((a3 * dt + quad) * dt + lin) * dt) - m_abs; };
      // On the last segment the step is solved on its cubic extended past its end, however far
      // the walk runs, as the paper extrapolates it (paper-notes §5.12): the end correction takes
      // the overshoot back, and the caller reports how far it went.
      const bool last = i == last_segment;
      const double rem = last ? std::numeric_limits<double>::infinity() : seg.h - tp;
      // The first bracket is the linear estimate |M| / |dc/dt|, not T: T is a length, the
      // parameter step is T / |dP/dt|, and with a parameter that is not chord length (Bézier
      // segments run over [0, 1]) a bracket of T could span the whole segment, past a turning
      // point of the coordinate, and take a step that stays in the segment for an overrun.
      // With the paper's chord-length parameter |dP/dt| is about 1 and nothing changes.
      const double dt_linear = std::fabs(lin) > 0.0 ? m_abs / std::fabs(lin) : T;
      double lo = 0.0, hi = std::min(std::isfinite(dt_linear) && dt_linear > 0.0 ? dt_linear : T, rem);
      bool overshoot = false;
      if (T > 0.0) {
        for (int doublings = 0; g11(hi) < 0.0; ++doublings) {
          if (hi == rem) {
            overshoot = true;
            break;
          }
          // The extended cubic turns back in this coordinate before it covers the step (its
          // value never reaches |M|): before the segment's end, the step goes past it as past any
          // data point (the carry below, then on along the extension); after it, the walk
          // cannot go on.
          if (last && (doublings > 2100 || !std::isfinite(2.0 * hi))) {
            if (tp < seg.h) {
              overshoot = true;
              break;
            }
            throw Error(ErrorCode::computation_failed,
                        "the paper's method cannot go on past P_n at sample " + std::to_string(k + 1) +
                            ": the last cubic, extrapolated, turns back in " + (in_x ? "x" : "y") +
                            " before it covers the step of eq. (11); use an additional point (--extra reflect) or "
                            "--method exact");
          }
          lo = hi;
          hi = std::min(2.0 * hi, rem);
        }
      }
      if (!overshoot) {
        // Bisection (the paper's choice) to 1e-15 of the segment's parameter length.
        for (int it = 0; it < 200 && hi - lo > 1e-15 * seg.h; ++it) {
          const double mid = 0.5 * (lo + hi);
          if (g11(mid) < 0.0) lo = mid;
          else hi = mid;
        }
        tp += T > 0.0 ? 0.5 * (lo + hi) : 0.0;
        if (tp > seg.h) ++st.extrapolated;
        ++st.steps;
        ++(in_x ? st.x_steps : st.y_steps);
        raw[k] = {i, tp};
        break;
      }
      // The target lies beyond P_{i+1}: carry the remaining distance (paper-notes §5.8), to the
      // next segment or, past the last one, onto its cubic extrapolated.
      const double carried = opt.carry == Carry::euclid ? norm(spline.points()[i + 1] - p)
                                                        : std::fabs(seg.position(seg.h)[c] - p[c]) * stretch;
      T -= carried;
      ++st.carries;
      if (i == last_segment) {
        tp = seg.h;
      } else {
        ++i;
        tp = 0.0;
      }
      if (T <= 0.0) {
        raw[k] = {i, tp};
        ++st.on_data_point;
        break;
      }
    }
  }

  // End correction in parameter space (paper-notes §5.11).
  const auto knots = spline.knots();
  const double tau_star = spline.path_end();
  const double tau_m = knots[raw.back().segment] + raw.back().t;
  out.raw_end_tau = tau_m;
  const double exact_length = table.path_length();
  out.raw_end_overshoot = (arc_length_at(table, tau_m) - exact_length) / exact_length;
  out.samples.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    double tau = knots[raw[k].segment] + raw[k].t;
    switch (opt.correction) {
      case Correction::param: tau = tau_m > 0 ? tau * (tau_star / tau_m) : tau; break;
      case Correction::index:
        tau += (tau_star - tau_m) * (static_cast<double>(k) / static_cast<double>(count - 1));
        break;
      case Correction::none: break;
    }
    const bool end = k + 1 == count && opt.correction != Correction::none;
    if (end) tau = tau_star;
    const SegmentParam at = end ? SegmentParam{spline.path_segment_count() - 1,
                                               segs[spline.path_segment_count() - 1].h}
                                : locate_extended(spline, tau);
    const Vec2 point = k == 0 ? spline.points()[0] : end ? spline.path_end_point() : segs[at.segment].position(at.t);
    out.samples.push_back({at.segment, at.t, tau, point, end ? exact_length : arc_length_at(table, tau), targets[k]});
  }
  return out;
}

PaperAccuracy paper_accuracy(const ArcLengthTable<2>& table, std::span<const double> relative,
                             const PaperResult& result) {
  const std::vector<double> exact_targets = map_to_targets(relative, table.path_length());
  const std::vector<Sample<2>> exact = place_exact(table, exact_targets);
  PaperAccuracy acc;
  double sum_sq = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k + 1 < exact_targets.size(); ++k) {
    const double ideal = exact_targets[k + 1] - exact_targets[k];
    if (!(ideal > 0)) continue;
    const double err = std::fabs((result.samples[k + 1].s - result.samples[k].s) / ideal - 1.0);
    acc.max_rel_spacing_error = std::max(acc.max_rel_spacing_error, err);
    sum_sq += err * err;
    ++n;
  }
  acc.rms_rel_spacing_error = n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
  for (std::size_t k = 0; k < exact.size(); ++k)
    acc.max_distance_to_exact = std::max(acc.max_distance_to_exact, norm(result.samples[k].point - exact[k].point));
  return acc;
}

}  // namespace splinepace
