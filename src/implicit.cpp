// [HN] eq. (2) expanded symbolically by the library itself, and evaluated per segment.
#include "splinepace/implicit.hpp"

#include <cstdint>
#include <map>
#include <vector>

namespace splinepace {
namespace {

// Variables of the symbolic expansion: a0..a3, b0..b3, x, y.
constexpr std::size_t kVars = 10;
constexpr std::size_t kX = 8, kY = 9;
using Monomial = std::array<std::uint8_t, kVars>;
using Poly = std::map<Monomial, long long>;

Poly variable(std::size_t v) {
  Monomial m{};
  m[v] = 1;
  return {{m, 1}};
}

void add_to(Poly& acc, const Poly& p, long long sign) {
  for (const auto& [m, c] : p) {
    auto& slot = acc[m];
    slot += sign * c;
    if (slot == 0) acc.erase(m);
  }
}

Poly multiply(const Poly& p, const Poly& q) {
  Poly out;
  for (const auto& [mp, cp] : p)
    for (const auto& [mq, cq] : q) {
      Monomial m;
      for (std::size_t v = 0; v < kVars; ++v) m[v] = static_cast<std::uint8_t>(mp[v] + mq[v]);
      auto& slot = out[m];
      slot += cp * cq;
      if (slot == 0) out.erase(m);
    }
  return out;
}

/// The Sylvester matrix of eq. (2) over polynomials, x-rows first.
std::array<std::array<Poly, 6>, 6> symbolic_sylvester() {
  std::array<std::array<Poly, 6>, 6> m{};
  for (std::size_t block = 0; block < 2; ++block) {
    const std::size_t base = block * 4;  // a0 or b0
    Poly shifted = variable(base);       // a0 - x  (or b0 - y)
    add_to(shifted, variable(block == 0 ? kX : kY), -1);
    const Poly row[4] = {variable(base + 3), variable(base + 2), variable(base + 1), shifted};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t k = 0; k < 4; ++k) m[block * 3 + r][r + k] = row[k];
  }
  return m;
}

/// det by Laplace expansion along rows, memoized on the set of columns still free.
Poly determinant(const std::array<std::array<Poly, 6>, 6>& m) {
  std::map<unsigned, Poly> memo;  // key: mask of used columns; row = popcount
  auto minor = [&](auto&& self, unsigned used) -> Poly {
    const std::size_t row = static_cast<std::size_t>(__builtin_popcount(used));
    if (row == 6) return {{Monomial{}, 1}};
    if (auto it = memo.find(used); it != memo.end()) return it->second;
    Poly acc;
    long long sign = 1;
    for (std::size_t c = 0; c < 6; ++c) {
      if (used & (1u << c)) continue;
      if (!m[row][c].empty()) add_to(acc, multiply(m[row][c], self(self, used | (1u << c))), sign);
      sign = -sign;
    }
    memo[used] = acc;
    return acc;
  };
  return minor(minor, 0u);
}

struct Term {
  long long coeff;
  std::array<std::uint8_t, 8> power;  // of a0..a3, b0..b3
};

/// A..J as lists of terms, from the one expansion of eq. (2).
struct Expansion {
  std::array<std::vector<Term>, 10> global, local;
};

std::size_t coefficient_index(int px, int py) {
  // A x^3, B y^3, C x^2 y, D x y^2, E x^2, F y^2, G x y, H x, I y, J.
  static constexpr int table[4][4] = {{9, 8, 5, 1}, {7, 6, 3, -1}, {4, 2, -1, -1}, {0, -1, -1, -1}};
  return static_cast<std::size_t>(table[px][py]);
}

const Expansion& expansion() {
  static const Expansion e = [] {
    Expansion out;
    const Poly det = determinant(symbolic_sylvester());
    for (const auto& [m, c] : det) {
      Term t{c, {}};
      for (std::size_t v = 0; v < 8; ++v) t.power[v] = m[v];
      const std::size_t k = coefficient_index(m[kX], m[kY]);
      out.global[k].push_back(t);
      if (m[0] == 0 && m[4] == 0) out.local[k].push_back(t);
    }
    return out;
  }();
  return e;
}

ImplicitCubic evaluate(const std::array<std::vector<Term>, 10>& terms, const Segment<2>& seg, bool local) {
  // Powers 0..3 of a0..a3, b0..b3 (each variable appears at most cubed).
  double pw[8][4];
  for (std::size_t v = 0; v < 8; ++v) {
    const double value = (local && v % 4 == 0) ? 0.0 : seg.a[v % 4][v / 4];
    pw[v][0] = 1.0;
    for (std::size_t e = 1; e < 4; ++e) pw[v][e] = pw[v][e - 1] * value;
  }
  ImplicitCubic f;
  for (std::size_t k = 0; k < 10; ++k) {
    double sum = 0.0;
    for (const Term& t : terms[k]) {
      double term = static_cast<double>(t.coeff);
      for (std::size_t v = 0; v < 8; ++v) term *= pw[v][t.power[v]];
      sum += term;
    }
    f.coeff[k] = sum;
  }
  f.origin = local ? seg.a[0] : Vec2{};
  return f;
}

}  // namespace

double ImplicitCubic::value(const Vec2& p) const {
  const double x = p[0] - origin[0], y = p[1] - origin[1];
  return ((A() * x + C() * y + E()) * x + G() * y + H()) * x + ((B() * y + D() * x + F()) * y + I()) * y + J();
}

Vec2 ImplicitCubic::gradient(const Vec2& p) const {
  const double x = p[0] - origin[0], y = p[1] - origin[1];
  // [HN] eq. (9).
  const double fx = 3 * A() * x * x + 2 * C() * x * y + D() * y * y + 2 * E() * x + G() * y + H();
  const double fy = 3 * B() * y * y + C() * x * x + 2 * D() * x * y + 2 * F() * y + G() * x + I();
  return {{fx, fy}};
}

ImplicitCubic implicitize(const Segment<2>& segment) { return evaluate(expansion().global, segment, false); }

ImplicitCubic implicitize_local(const Segment<2>& segment) { return evaluate(expansion().local, segment, true); }

std::array<std::size_t, 10> implicit_term_counts(bool local) {
  std::array<std::size_t, 10> n{};
  const auto& terms = local ? expansion().local : expansion().global;
  for (std::size_t k = 0; k < 10; ++k) n[k] = terms[k].size();
  return n;
}

std::array<std::array<double, 6>, 6> sylvester_matrix(const Segment<2>& s, const Vec2& p) {
  std::array<std::array<double, 6>, 6> m{};
  for (std::size_t block = 0; block < 2; ++block) {
    const double row[4] = {s.a[3][block], s.a[2][block], s.a[1][block], s.a[0][block] - p[block]};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t k = 0; k < 4; ++k) m[block * 3 + r][r + k] = row[k];
  }
  return m;
}

}  // namespace splinepace
