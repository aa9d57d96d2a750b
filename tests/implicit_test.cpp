#include "splinepace/implicit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reference.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

Segment<2> random_segment(std::mt19937_64& rng, double offset = 0.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Segment<2> s;
  for (auto& c : s.a) c = Vec2{{u(rng), u(rng)}};
  s.a[0] += Vec2{{offset, offset}};
  s.h = 1.0;
  return s;
}

/// det of the numeric Sylvester matrix by Gaussian elimination in long double.
long double numeric_det(std::array<std::array<double, 6>, 6> m) {
  std::array<std::array<long double, 6>, 6> a;
  for (std::size_t r = 0; r < 6; ++r)
    for (std::size_t c = 0; c < 6; ++c) a[r][c] = m[r][c];
  long double det = 1;
  for (std::size_t c = 0; c < 6; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < 6; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
    if (a[p][c] == 0) return 0;
    if (p != c) std::swap(a[p], a[c]), det = -det;
    det *= a[c][c];
    for (std::size_t r = c + 1; r < 6; ++r) {
      const long double f = a[r][c] / a[c][c];
      for (std::size_t k = c; k < 6; ++k) a[r][k] -= f * a[c][k];
    }
  }
  return det;
}

}  // namespace

TEST(ImplicitCubic, TermCountsMatchTable1) {
  // [HN] Table 1: 1, 1, 1, 1, 7, 7, 8, 21, 21, 34 terms; 102 in all.
  const auto n = implicit_term_counts();
  EXPECT_EQ(n, (std::array<std::size_t, 10>{1, 1, 1, 1, 7, 7, 8, 21, 21, 34}));
  std::size_t total = 0;
  for (auto k : n) total += k;
  EXPECT_EQ(total, 102u);
  // Segment start at the origin: paper-notes.md §1.
  EXPECT_EQ(implicit_term_counts(true), (std::array<std::size_t, 10>{1, 1, 1, 1, 5, 5, 6, 7, 7, 0}));
}

TEST(ImplicitCubic, CoefficientsMatchThePrintedExpansion) {
  // A..G as printed in paper-notes.md §1 (typed from the notes: an independent expansion).
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Segment<2> s = random_segment(rng);
    const double a0 = s.a[0][0], a1 = s.a[1][0], a2 = s.a[2][0], a3 = s.a[3][0];
    const double b0 = s.a[0][1], b1 = s.a[1][1], b2 = s.a[2][1], b3 = s.a[3][1];
    const ImplicitCubic f = implicitize(s);
    const double want[7] = {
        b3 * b3 * b3, -a3 * a3 * a3, -3 * a3 * b3 * b3, 3 * a3 * a3 * b3,
        -3 * a0 * b3 * b3 * b3 + a1 * b2 * b3 * b3 + 2 * a2 * b1 * b3 * b3 - a2 * b2 * b2 * b3 + 3 * a3 * b0 * b3 * b3 -
            3 * a3 * b1 * b2 * b3 + a3 * b2 * b2 * b2,
        -3 * a0 * a3 * a3 * b3 + 3 * a1 * a2 * a3 * b3 - 2 * a1 * a3 * a3 * b2 - a2 * a2 * a2 * b3 +
            a2 * a2 * a3 * b2 - a2 * a3 * a3 * b1 + 3 * a3 * a3 * a3 * b0,
        6 * a0 * a3 * b3 * b3 - 3 * a1 * a2 * b3 * b3 + a1 * a3 * b2 * b3 + 2 * a2 * a2 * b2 * b3 -
            a2 * a3 * b1 * b3 - 2 * a2 * a3 * b2 * b2 - 6 * a3 * a3 * b0 * b3 + 3 * a3 * a3 * b1 * b2};
    for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(f.coeff[k], want[k], 1e-12 * std::max(1.0, std::fabs(want[k])));
  }
}

TEST(ImplicitCubic, ValueEqualsTheNumericDeterminant) {
  // Every coefficient, H, I, J included, against the 6x6 determinant at arbitrary points.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Segment<2> s = random_segment(rng);
    const ImplicitCubic g = implicitize(s), l = implicitize_local(s);
    for (int k = 0; k < 10; ++k) {
      const Vec2 p{{u(rng), u(rng)}};
      const double want = static_cast<double>(numeric_det(sylvester_matrix(s, p)));
      // Terms are products of 6 entries of size <= ~3: their sum cancels to rounding of ~1e2.
      EXPECT_NEAR(g.value(p), want, 1e-12 * 100);
      EXPECT_NEAR(l.value(p), want, 1e-12 * 100);
    }
  }
}

TEST(ImplicitCubic, CoefficientsAgreeWithALeastSquaresFitOfTheDeterminant) {
  // An expansion found without algebra: fit the 10 monomials to determinants at 40 points.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    const Segment<2> s = random_segment(rng);
    std::vector<std::vector<long double>> ata(10, std::vector<long double>(10, 0));
    std::vector<long double> atb(10, 0);
    for (int k = 0; k < 40; ++k) {
      const long double x = u(rng), y = u(rng);
      const long double mono[10] = {x * x * x, y * y * y, x * x * y, x * y * y, x * x, y * y, x * y, x, y, 1};
      const long double d = numeric_det(sylvester_matrix(s, Vec2{{static_cast<double>(x), static_cast<double>(y)}}));
      for (int i = 0; i < 10; ++i) {
        for (int j = 0; j < 10; ++j) ata[i][j] += mono[i] * mono[j];
        atb[i] += mono[i] * d;
      }
    }
    const auto fit = reference::solve_dense(ata, atb);
    const ImplicitCubic f = implicitize(s);
    double big = 0;
    for (double c : f.coeff) big = std::max(big, std::fabs(c));
    for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(f.coeff[k], static_cast<double>(fit[k]), 1e-12 * big) << k;
  }
}

TEST(ImplicitCubic, VanishesOnTheSegmentWithGradientAlongTheNormal) {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  const auto spline = fit_cubic_spline<2>(test::figure8(), o);
  for (const auto& seg : spline.segments()) {
    for (bool local : {false, true}) {
      const ImplicitCubic f = local ? implicitize_local(seg) : implicitize(seg);
      for (int j = 0; j <= 8; ++j) {
        const double t = seg.h * j / 8.0;
        const Vec2 p = seg.position(t), d = seg.first_derivative(t);
        const Vec2 g = f.gradient(p);
        // F(P(t)) = 0: relative to |grad F| times the coordinate scale (100), with the
        // rounding of a sum of terms ~|grad F| * scale.
        EXPECT_LE(std::fabs(f.value(p)), 1e-9 * norm(g) * 100) << "t = " << t;
        // grad F parallel to (y', -x'): the 2D cross product vanishes.
        const double cross = g[0] * (-d[0]) - g[1] * d[1];
        EXPECT_LE(std::fabs(cross), 1e-9 * norm(g) * norm(d));
      }
    }
  }
}

TEST(ImplicitCubic, LocalFormIsBetterConditionedFarFromTheOrigin) {
  std::mt19937_64 rng(4);
  const Segment<2> s = random_segment(rng, 1e6);
  const ImplicitCubic g = implicitize(s), l = implicitize_local(s);
  const Vec2 p = s.position(0.4), d = s.first_derivative(0.4);
  auto slope_error = [&](const ImplicitCubic& f) {
    const Vec2 grad = f.gradient(p);
    return std::fabs(grad[0] * (-d[0]) - grad[1] * d[1]) / (norm(grad) * norm(d));
  };
  // p itself carries 1e6 * 2.2e-16 ~ 2e-10 of rounding on a unit-size segment: that is the
  // local form's floor. The global form adds cancellation among powers of a0 ~ 1e6.
  EXPECT_LT(slope_error(l), 1e-9);
  EXPECT_GT(slope_error(g), 100 * slope_error(l));
}

TEST(ImplicitCubic, ParabolaOrLineIsIdenticallyZero) {
  Segment<2> s;
  s.a = {Vec2{{1, 2}}, Vec2{{1, 0.5}}, Vec2{{0.3, -0.2}}, Vec2{{0, 0}}};
  s.h = 1;
  for (double c : implicitize(s).coeff) EXPECT_EQ(c, 0.0);
  for (double c : implicitize_local(s).coeff) EXPECT_EQ(c, 0.0);
}
