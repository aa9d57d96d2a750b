// The hot loops, compiled once per target by kernels_<target>.cpp, each of which includes the
// headers first (so that their inline functions keep the default target: the linker keeps one
// copy of each, and it must run anywhere), then opens the target's pragma and includes this file
// in namespace splinepace::kernels. Every function here has internal linkage, so no two targets'
// code can be mixed up by the linker; the table SPLINEPACE_KERNEL_TABLE (named
// SPLINEPACE_KERNEL_NAME) is what the target exports. SPLINEPACE_KERNEL_AVX512 takes the square
// roots from the processor's estimate.

namespace {

// ---- inverse square roots of a block --------------------------------------------------------

#ifdef SPLINEPACE_KERNEL_AVX512
/// 1/sqrt(x[i]) for x in [1e-290, 1e290] (other values give garbage the callers reject): the
/// 14-bit estimate and two Newton steps (a few ulps), at a fraction of the divider's cost.
void rsqrt_block(double* x, double* out, std::size_t n) {  // (x not const: GCC 12 takes a const pointer to unset storage for a read)
  const __m512d half = _mm512_set1_pd(0.5), three_halves = _mm512_set1_pd(1.5);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m512d v = _mm512_loadu_pd(x + i);
    const __m512d hv = _mm512_mul_pd(half, v);
    __m512d y = _mm512_maskz_rsqrt14_pd(0xff, v);  // (unmasked, GCC 12 warns of an undefined operand)
    y = _mm512_mul_pd(y, _mm512_fnmadd_pd(hv, _mm512_mul_pd(y, y), three_halves));
    y = _mm512_mul_pd(y, _mm512_fnmadd_pd(hv, _mm512_mul_pd(y, y), three_halves));
    _mm512_storeu_pd(out + i, y);
  }
  for (; i < n; ++i) out[i] = 1.0 / std::sqrt(x[i]);
}
#else
void rsqrt_block(double* x, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) out[i] = 1.0 / std::sqrt(x[i]);
}
#endif

/// Segment::position, here so that it is compiled for this target and inlined.
template <int D>
inline __attribute__((always_inline)) Vec<D> position(const Segment<D>& seg, double t) {
  Vec<D> p;
  for (std::size_t c = 0; c < D; ++c) p[c] = ((seg.a[3][c] * t + seg.a[2][c]) * t + seg.a[1][c]) * t + seg.a[0][c];
  return p;
}

// ---- the exact method's batch for one panel (placement.hpp, place_exact_sorted) ------------

/// The lanes of the widest vectors (AVX-512 doubles); the batch's loops run over multiples.
constexpr std::size_t lanes = 8;
static_assert(max_panel_block % lanes == 0);

/// The batch form for one panel: targets [0, count) all lie strictly inside panel p. Marks
/// in `redo` the samples it cannot vouch for, which the caller places with ExactPlacer.
///
/// Seeds: a quintic Hermite interpolant of t(u), u = s - s(a), from t, dt/ds = 1/v and
/// d2t/ds2 = -v'/v^3 at both panel ends (1e-3..1e-6 of the panel width on the benchmark's
/// walk). Arc length at the seeds: each seed's 4-point rule from the previous seed, a sum of
/// short independent integrals, so no sample waits for the one before (the serial march
/// does: its next prediction needs the last result). From the seed, one step solves the
/// fourth-order Taylor model of f(t) = s(t) - L (v = |P'| and its first three derivatives
/// are exact, as P has degree 3), leaving an error of fifth order in the seed's; the step is
/// accepted when that predicted error is below rounding, as ExactPlacer accepts its steps.
/// The passes below are loops without branches over the block, so that they vectorize (rare
/// cases are flagged and redone after a pass); the square roots of a pass are taken together.
/// What one panel's batch needs, for all the panels of a block at once (a loop over the panels
/// that vectorizes, divisions and square roots included: per panel they cost as much as its
/// samples). Where a panel ends at a stop (speed near zero: a cusp, or a 1D path turning back)
/// it has no usable Hermite seed (dt/ds is infinite there), and coordinates near the 1e+-150
/// limits need the march's tests in units of the width: `ok` is 0 and the march takes them.
struct Setups {
  static constexpr std::size_t size = 256;  // panels set up at once (a block's are done in turns)
  std::size_t count = 0;
  alignas(64) std::array<std::size_t, size> panel, begin, end;
  alignas(64) std::array<double, size> a, b, s_a, ell, inv_ell, inv_width, floor, m0, q2h, q3, q4, q5;
  alignas(64) std::array<unsigned, size> ok;
};

/// The block's panels from target k on, up to Setups::size of them: each run of targets inside
/// one panel gets a setup; the ends (the data points themselves) and targets at a panel's start
/// are marked for the march. A panel with few targets has long intervals between its seeds: those
/// take the 8-point rule (place_run). Returns the target after the last run.
template <int D>
std::size_t find_panels(const ArcLengthTable<D>& tab, const double* targets, std::size_t k, std::size_t n, bool* redo,
                        Setups& s) {
  const double total = tab.path_length();
  std::size_t p = tab.panel_of_length(targets[k]);
  s.count = 0;
  while (k < n && s.count < Setups::size) {
    const double L = targets[k];
    if (L == 0.0 || L == total) {
      redo[k++] = true;
      continue;
    }
    while (tab.panel_end_length(p) <= L && p + 1 < tab.panel_count()) ++p;
    const double end = std::min(tab.panel_end_length(p), total);
    // From k up to the first target at or past the panel's end, by galloping (a panel holds a
    // few dozen on a dense run); one at the panel's start (L = s(a) exactly) is the march's.
    std::size_t e = k;
    if (L > tab.panel_length(p)) {
      std::size_t step = 1;
      while (k + step < n && targets[k + step] < end) step *= 2;
      e = static_cast<std::size_t>(std::lower_bound(targets + k + step / 2, targets + std::min(n, k + step), end) - targets);
    }
    if (e == k) {
      redo[k++] = true;
      continue;
    }
    s.panel[s.count] = p;
    s.begin[s.count] = k;
    s.end[s.count] = e;
    ++s.count;
    k = e;
  }
  // The panels' data, then the setups in a loop over the panels.
  alignas(64) std::array<double, Setups::size * 3 * D> coeff;  // a1, a2, a3 per coordinate
  for (std::size_t r = 0; r < s.count; ++r) {
    const std::size_t pr = s.panel[r];
    s.a[r] = tab.panel_start(pr);
    s.b[r] = tab.panel_end(pr);
    s.s_a[r] = tab.panel_length(pr);
    s.ell[r] = tab.panel_end_length(pr) - s.s_a[r];
    const Segment<D>& seg = tab.spline().segments()[tab.panel_segment(pr)];
    for (std::size_t c = 0; c < D; ++c) {
      coeff[(3 * c + 0) * Setups::size + r] = seg.a[1][c];
      coeff[(3 * c + 1) * Setups::size + r] = seg.a[2][c];
      coeff[(3 * c + 2) * Setups::size + r] = seg.a[3][c];
    }
  }
  // Products of up to five factors of the width and the length appear in the steps (the second
  // derivative dotted with the third is length^2 / width^5): with both within 1e+-40 none
  // of them under- or overflows.
  const auto moderate = [](double x) { return static_cast<unsigned>(x > 1e-40) & static_cast<unsigned>(x < 1e40); };
  for (std::size_t r = 0; r < s.count; ++r) {
    const double a = s.a[r], b = s.b[r], width = b - a, ell = s.ell[r];
    // v = |P'| and v' = P'.P''/v at both ends.
    double sqa = 0.0, sqb = 0.0, da = 0.0, db = 0.0;
    for (std::size_t c = 0; c < D; ++c) {
      const double a1 = coeff[(3 * c + 0) * Setups::size + r], a2 = coeff[(3 * c + 1) * Setups::size + r],
                   a3 = coeff[(3 * c + 2) * Setups::size + r];
      const double pa = a1 + a * (2.0 * a2 + a * 3.0 * a3), pb = a1 + b * (2.0 * a2 + b * 3.0 * a3);
      const double ppa = 2.0 * a2 + 6.0 * a3 * a, ppb = 2.0 * a2 + 6.0 * a3 * b;
      sqa += pa * pa;
      sqb += pb * pb;
      da += pa * ppa;
      db += pb * ppb;
    }
    const double va = std::sqrt(sqa), vb = std::sqrt(sqb);
    const double dva = da / va, dvb = db / vb;
    // Quintic Hermite in x = u / ell on [0, 1] for y = (t - a) / width: y(0) = 0, y(1) = 1,
    // y' = ell / (width v), y'' = -ell^2 v' / (width v^3) at each end.
    const double m0 = ell / (width * va), m1 = ell / (width * vb);
    const double c0 = -ell * ell * dva / (width * va * va * va), c1 = -ell * ell * dvb / (width * vb * vb * vb);
    // y(x) = m0 x + c0/2 x^2 + q3 x^3 + q4 x^4 + q5 x^5 with the three conditions at x = 1.
    const double r0 = 1.0 - m0 - 0.5 * c0, r1 = m1 - m0 - c0, r2 = c1 - c0;
    s.m0[r] = m0;
    s.q2h[r] = 0.5 * c0;
    s.q3[r] = 10.0 * r0 - 4.0 * r1 + 0.5 * r2;
    s.q4[r] = -15.0 * r0 + 7.0 * r1 - r2;
    s.q5[r] = 6.0 * r0 - 3.0 * r1 + 0.5 * r2;
    s.inv_ell[r] = 1.0 / ell;
    s.inv_width[r] = 1.0 / width;
    // The rounding floor of a step, in units of the width (as in ExactPlacer::place).
    s.floor[r] = DBL_EPSILON * std::max(std::fabs(b), width) / width;
    const double mean_speed = ell / width;
    const auto finite = [](double x) { return static_cast<unsigned>(std::fabs(x) <= DBL_MAX); };
    s.ok[r] = moderate(width) & moderate(ell) & static_cast<unsigned>(sqa > 1e-290) & static_cast<unsigned>(sqa < 1e290) &
              static_cast<unsigned>(sqb > 1e-290) & static_cast<unsigned>(sqb < 1e290) &
              static_cast<unsigned>(va > 1e-3 * mean_speed) & static_cast<unsigned>(vb > 1e-3 * mean_speed) &
              finite(s.q3[r]) & finite(s.q4[r]) & finite(s.q5[r]) & finite(c0) & finite(c1);
  }
  return k;
}

/// The batch for targets [0, count) of setup r, all strictly inside its panel; marks in `redo`
/// the samples it cannot vouch for.
template <int D>
void place_run(const ArcLengthTable<D>& tab, const Setups& setup, std::size_t r, const double* targets, std::size_t count,
               Sample<D>* out, bool* redo) {
  const CubicSpline<D>& spline = tab.spline();
  const std::size_t seg_index = tab.panel_segment(setup.panel[r]);
  const Segment<D>& seg = spline.segments()[seg_index];
  const double a = setup.a[r], b = setup.b[r], width = b - a;
  const double s_a = setup.s_a[r];
  const double knot = spline.knots()[seg_index];
  const double m0 = setup.m0[r], q2h = setup.q2h[r], q3 = setup.q3[r], q4 = setup.q4[r], q5 = setup.q5[r];
  const double inv_ell = setup.inv_ell[r], inv_width = setup.inv_width[r], floor = setup.floor[r];
  // P' = p1 + t (p2 + t p3), P'' = q1 + t q2 and the constant third derivative q2, per
  // coordinate, on plain numbers so that the loops below stay short.
  std::array<double, D> p1, p2, p3, q1, q2;
  for (int c = 0; c < D; ++c) {
    p1[c] = seg.a[1][c];
    p2[c] = 2.0 * seg.a[2][c];
    p3[c] = 3.0 * seg.a[3][c];
    q1[c] = 2.0 * seg.a[2][c];
    q2[c] = 6.0 * seg.a[3][c];
  }

  const auto in_range = [](double sq) { return static_cast<unsigned>(sq > 1e-290) & static_cast<unsigned>(sq < 1e290); };
  // `knots[i + 1]` is sample i's seed, knots[0] the panel start.
  alignas(64) std::array<double, max_panel_block + lanes> knots;
  alignas(64) std::array<double, max_panel_block> local, param, residual;
  alignas(64) std::array<unsigned, max_panel_block> accepted;
  // The loops run over whole vectors (`padded`, a multiple of 8 lanes, the last target
  // repeated): a panel holds a few dozen targets, and scalar remainders would cost as much as
  // the vectors.
  const std::size_t padded = (count + lanes - 1) / lanes * lanes;
  alignas(64) std::array<double, max_panel_block> target;
  std::copy(targets, targets + count, target.begin());
  std::fill(target.begin() + static_cast<std::ptrdiff_t>(count), target.begin() + static_cast<std::ptrdiff_t>(padded),
            targets[count - 1]);
  knots[0] = a;
  for (std::size_t i = 0; i < padded; ++i) {  // seeds
    const double x = (target[i] - s_a) * inv_ell;
    const double y = x * (m0 + x * (q2h + x * (q3 + x * (q4 + x * q5))));
    knots[i + 1] = std::min(std::max(a + width * y, a), b);
  }
  // v = |P'| and its first four derivatives at every node (the run's start and the seeds), from
  // g = |P'|^2: g' = 2 P'.P'', g'' = 2 (|P''|^2 + P'.P'''), g''' = 6 P''.P''', g'''' = 6 |P'''|^2
  // (P is cubic): the steps need
  // them, and so does the arc length between neighbouring nodes below.
  // Whole vectors here too: the nodes 0..padded and the last repeated to a multiple of 8.
  const std::size_t nodes = padded + lanes;
  std::fill(knots.begin() + static_cast<std::ptrdiff_t>(padded) + 1, knots.begin() + static_cast<std::ptrdiff_t>(nodes),
            knots[padded]);
  alignas(64) std::array<double, max_panel_block + lanes> sq, inv_v, v0, v1, v2, v3, v4;
  double p3_sq = 0.0;  // |P'''|^2, constant on the segment
  for (int c = 0; c < D; ++c) p3_sq += q2[c] * q2[c];
  unsigned out_of_range = 0;
  for (std::size_t i = 0; i < nodes; ++i) {
    const double t = knots[i];
    double g = 0.0, d12 = 0.0, d22 = 0.0, d13 = 0.0, d23 = 0.0;
    for (int c = 0; c < D; ++c) {
      const double d1 = p1[c] + t * (p2[c] + t * p3[c]), d2 = q1[c] + t * q2[c];
      g += d1 * d1;
      d12 += d1 * d2;
      d22 += d2 * d2;
      d13 += d1 * q2[c];
      d23 += d2 * q2[c];
    }
    sq[i] = g;
    v1[i] = d12;  // the dot products until the inverse speed is known
    v2[i] = d22 + d13;
    v3[i] = d23;
    out_of_range |= in_range(g) ^ 1u;
  }
  if (out_of_range) {  // coordinates beyond ~1e145: ExactPlacer, which then uses norm()
    std::fill(redo, redo + count, true);
    return;
  }
  rsqrt_block(sq.data(), inv_v.data(), nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const double iv = inv_v[i];
    v0[i] = sq[i] * iv;
    v1[i] *= iv;
    v2[i] = (v2[i] - v1[i] * v1[i]) * iv;
    v3[i] = 3.0 * (v3[i] - v1[i] * v2[i]) * iv;
    v4[i] = (3.0 * p3_sq - 4.0 * v1[i] * v3[i] - 3.0 * v2[i] * v2[i]) * iv;  // 2 v v'''' = g'''' - 8 v' v''' - 6 v''^2
  }
  // The arc length from each node to the next (a signed length where seeds are out of order):
  // the two-point Hermite rule on v and its derivatives up to the fourth at both ends, exact for
  // degree 9 with no square root beyond the nodes' own:
  //   int_0^h v = h/2 (v(0) + v(h)) + h^2/9 (v'(0) - v'(h)) + h^3/72 (v''(0) + v''(h))
  //               + h^4/1008 (v'''(0) - v'''(h)) + h^5/30240 (v''''(0) + v''''(h)).
  // On gaps up to 1/8 of a panel the 8-point rule accepts it errs no more than the 4-point
  // Gauss rule does there (arc_length.hpp): checked on the speed sqrt((t - x0)^2 + y0^2) of a
  // near cusp, singularities on either side and at either end of the widest accepted panel,
  // both rules within 1.3e-14 of the gap's length, Hermite's within 1.3e-15. Longer gaps (few
  // targets in the panel) take the 8-point rule.
  unsigned wide = 0;  // (a flag, not the widest gap: a maximum of doubles keeps the loop scalar)
  for (std::size_t i = 0; i < padded; ++i) {
    const double h = knots[i + 1] - knots[i];
    wide |= static_cast<unsigned>(std::fabs(h) > 0.125 * width);
    local[i] = h * (0.5 * (v0[i] + v0[i + 1]) +
                    h * ((1.0 / 9.0) * (v1[i] - v1[i + 1]) +
                         h * ((1.0 / 72.0) * (v2[i] + v2[i + 1]) +
                              h * ((1.0 / 1008.0) * (v3[i] - v3[i + 1]) + h * (1.0 / 30240.0) * (v4[i] + v4[i + 1])))));
  }
  if (wide)
    for (std::size_t i = 0; i < count; ++i)
      if (std::fabs(knots[i + 1] - knots[i]) > 0.125 * width) local[i] = gauss_arc_length(seg, knots[i], knots[i + 1]);
  for (std::size_t i = 1; i < count; ++i) local[i] += local[i - 1];  // arc length from the panel start
  // One step from (t0, f0 = s(t0) - L) with v and its derivatives at t0: solves the fourth-order
  // Taylor model of f by series reversion; `ok` when the step is short and its predicted error
  // below rounding.
  const auto step = [&](double t0, double f0, double v, double dv1, double dv2, double dv3, double iv, double& t,
                        double& res) __attribute__((always_inline)) {
    // f0 + v e + v1 e^2/2 + v2 e^3/6 + v3 e^4/24 = 0 by series reversion in z = -f0/v:
    // e = z + c2 z^2 + c3 z^3 + c4 z^4 + O(z^5).
    const double a2 = 0.5 * dv1 * iv, a3 = dv2 * iv * (1.0 / 6.0), a4 = dv3 * iv * (1.0 / 24.0);
    const double c2 = -a2, c3 = 2.0 * a2 * a2 - a3, c4 = 5.0 * a2 * (a3 - a2 * a2) - a4;
    const double z = -f0 * iv;
    const double e = z * (1.0 + z * (c2 + z * (c3 + z * c4)));
    // Predicted error: the first neglected term, estimated as the last one times
    // |z| (|c2| + 1/width) (the ratio of consecutive terms). And the step must be short:
    // within 1e-3 of the width the Taylor series converges fast on a panel the 8-point rule
    // resolves (its nearest singularity is several widths away), and a model whose higher
    // coefficients happen to vanish at t0 (P'' = 0 at a natural end) cannot pass a far seed
    // off as converged.
    const double next = std::fabs(c4 * z * z * z * z) * std::fabs(z) * (std::fabs(c2) + inv_width);
    t = t0 + e;
    res = f0 + e * (v + e * (0.5 * dv1 + e * (dv2 * (1.0 / 6.0) + e * (dv3 * (1.0 / 24.0)))));
    return static_cast<unsigned>(std::fabs(z) <= 1e-3 * width) & static_cast<unsigned>(next * inv_width <= floor) &
           static_cast<unsigned>(t >= a) & static_cast<unsigned>(t <= b);
  };
  unsigned all_accepted = 1;
  for (std::size_t i = 0; i < padded; ++i) {  // a step to the root, checked (the padding lanes always pass)
    const std::size_t n = i + 1;                // the seed's node
    accepted[i] = step(knots[n], local[i] - (target[i] - s_a), v0[n], v1[n], v2[n], v3[n], inv_v[n], param[i], residual[i]);
    all_accepted &= accepted[i] | static_cast<unsigned>(i >= count);
  }
  if (!all_accepted)
    for (std::size_t i = 0; i < count; ++i) {
      const double t1 = param[i], seed = knots[i + 1];
      if (accepted[i] || !(t1 > a && t1 < b && std::fabs(t1 - seed) <= 0.125 * width)) continue;
      // A seed too far for one step (a few per cent of them): the arc length at the first
      // step's result by a 4-point rule from the seed, then a step from there.
      double g = 0.0, d12 = 0.0, d22 = 0.0, d13 = 0.0, d23 = 0.0;
      for (int c = 0; c < D; ++c) {
        const double d1 = p1[c] + t1 * (p2[c] + t1 * p3[c]), d2 = q1[c] + t1 * q2[c];
        g += d1 * d1, d12 += d1 * d2, d22 += d2 * d2, d13 += d1 * q2[c], d23 += d2 * q2[c];
      }
      if (!in_range(g)) continue;
      const double iv = 1.0 / std::sqrt(g), w1 = d12 * iv, w2 = (d22 + d13 - w1 * w1) * iv;
      accepted[i] = step(t1, local[i] + gauss4_arc_length(seg, seed, t1) - (targets[i] - s_a), g * iv, w1, w2,
                         3.0 * (d23 - w1 * w2) * iv, iv, param[i], residual[i]);
    }
  // The positions and arc lengths in a loop that vectorizes, then the samples' stores.
  alignas(64) std::array<double, max_panel_block> length;
  alignas(64) std::array<std::array<double, max_panel_block>, D> point;
  for (std::size_t i = 0; i < padded; ++i) {
    const double t = param[i];
    for (std::size_t c = 0; c < D; ++c)
      point[c][i] = ((seg.a[3][c] * t + seg.a[2][c]) * t + seg.a[1][c]) * t + seg.a[0][c];  // position(seg, t)
    length[i] = s_a + ((target[i] - s_a) + residual[i]);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const double t = param[i];
    redo[i] = !accepted[i];
    Vec<D> p;
    for (std::size_t c = 0; c < D; ++c) p[c] = point[c][i];
    out[i] = {seg_index, t, knot + t, p, length[i], target[i]};
  }
}

/// The exact method's batch for a block of targets (at most max_block, increasing, inside the
/// path): the panels' setups, then each panel's run; marks in `redo` what the march must place.
template <int D>
void place_block(const ArcLengthTable<D>& tab, const double* targets, std::size_t n, Sample<D>* out, bool* redo) {
  std::fill(redo, redo + n, false);
  if (n == 0) return;
  Setups setup;
  for (std::size_t k = 0; k < n;) {
    k = find_panels(tab, targets, k, n, redo, setup);
    for (std::size_t r = 0; r < setup.count; ++r) {
      const std::size_t begin = setup.begin[r], end = setup.end[r];
      if (!setup.ok[r]) {
        std::fill(redo + begin, redo + end, true);
        continue;
      }
      for (std::size_t j = begin; j < end; j += max_panel_block) {
        const std::size_t m = std::min(max_panel_block, end - j);
        place_run(tab, setup, r, targets + j, m, out + j, redo + j);
      }
    }
  }
}

// ---- the fast method's placement in one piece (fast_placement.hpp, place_sorted) ---------------

/// The parameters first, in blocks, in a loop that vectorizes (one polynomial per lane); then
/// the samples.
template <int D>
inline __attribute__((always_inline)) double fast_param(const FastPiece<D>& piece, double target) {
  const double* c = piece.coeff;
  const double u = (target - piece.mid) * piece.inv_half;
  double t = c[fast_inverse_terms - 1];
  for (std::size_t i = fast_inverse_terms - 1; i-- > 0;) t = t * u + c[i];
  return std::min(std::max(t, piece.lo), piece.hi);
}

template <int D>
void fast_piece(const FastPiece<D>& piece, const double* targets, std::size_t count, Sample<D>* out) {
  constexpr std::size_t block = 64;
  for (std::size_t first = 0; first < count; first += block) {
    const std::size_t n = std::min(block, count - first);
    alignas(64) std::array<double, block> param;
    for (std::size_t j = 0; j < n; ++j) param[j] = fast_param(piece, targets[first + j]);
    for (std::size_t j = 0; j < n; ++j) {
      const double t = param[j], target = targets[first + j];
      out[first + j] = {piece.segment_index, t, piece.knot + t, position(*piece.segment, t), target, target};
    }
  }
}

template <int D>
Sample<D> fast_one(const FastPiece<D>& piece, double target) {
  const double t = fast_param(piece, target);
  return {piece.segment_index, t, piece.knot + t, position(*piece.segment, t), target, target};
}

}  // namespace

const Table SPLINEPACE_KERNEL_TABLE{SPLINEPACE_KERNEL_NAME, &place_block<2>, &place_block<3>, &fast_piece<2>,
                                    &fast_piece<3>, &fast_one<2>, &fast_one<3>};
