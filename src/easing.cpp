#include "splinepace/easing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"

namespace splinepace {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// A small cursor over the easing text, for error messages with positions.
class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}
  [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }
  [[noreturn]] void fail_at(std::size_t pos, const std::string& what) const {
    throw Error(ErrorCode::invalid_argument, "easing '" + std::string(text_) + "': " + what + " at position " +
                                                 std::to_string(pos + 1));
  }
  std::size_t here() {
    skip_space();
    return pos_;
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool at_end() {
    skip_space();
    return pos_ == text_.size();
  }
  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  bool accept(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  void expect(char c) {
    if (!accept(c)) fail(std::string("expected '") + c + "'");
  }
  std::string word() {
    skip_space();
    std::string w;
    while (pos_ < text_.size() && (std::isalpha(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '-'))
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(text_[pos_++])));
    return w;
  }
  /// A number if one starts here.
  std::optional<double> number() {
    skip_space();
    const char* first = text_.data() + pos_;
    const char* last = text_.data() + text_.size();
    if (first < last && *first == '+') ++first;  // CSS allows a leading '+'; from_chars does not
    double v = 0;
    const auto r = detail::from_chars(first, last, v);
    if (r.ec != std::errc() || first == last) return std::nullopt;
    if (!std::isfinite(v)) fail("number out of range");
    pos_ = static_cast<std::size_t>(r.ptr - text_.data());
    return v;
  }
  double required_number(const char* what) {
    const auto v = number();
    if (!v) fail(std::string("expected ") + what);
    return *v;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

double cubic(double a, double b, double c, double p) { return ((a * p + b) * p + c) * p; }

}  // namespace

Easing Easing::cubic_bezier(double x1, double y1, double x2, double y2) {
  if (!(x1 >= 0.0 && x1 <= 1.0 && x2 >= 0.0 && x2 <= 1.0))
    throw Error(ErrorCode::invalid_argument, "cubic-bezier: x1 and x2 must be in [0, 1]");
  if (!std::isfinite(y1) || !std::isfinite(y2))
    throw Error(ErrorCode::invalid_argument, "cubic-bezier: y1 and y2 must be finite");
  Easing e;
  e.kind_ = Kind::bezier;
  e.x1_ = x1;
  e.y1_ = y1;
  e.x2_ = x2;
  e.y2_ = y2;
  e.text_ = "cubic-bezier(" + std::to_string(x1) + ", " + std::to_string(y1) + ", " + std::to_string(x2) + ", " +
            std::to_string(y2) + ")";
  return e;
}

Easing Easing::parse(std::string_view text) {
  Reader in(text);
  const std::size_t name_at = in.here();
  const std::string name = in.word();
  Easing e;
  const auto keyword = [&](double x1, double y1, double x2, double y2) {
    e = cubic_bezier(x1, y1, x2, y2);
  };
  if (name.empty()) in.fail("expected an easing function name");
  if (name == "linear" && in.peek() != '(') {
    // the identity (the default points)
  } else if (name == "ease") {
    keyword(0.25, 0.1, 0.25, 1.0);
  } else if (name == "ease-in") {
    keyword(0.42, 0.0, 1.0, 1.0);
  } else if (name == "ease-out") {
    keyword(0.0, 0.0, 0.58, 1.0);
  } else if (name == "ease-in-out") {
    keyword(0.42, 0.0, 0.58, 1.0);
  } else if (name == "step-start" || name == "step-end") {
    e.kind_ = Kind::steps;
    e.jump_at_start_ = name == "step-start";
  } else if (name == "cubic-bezier") {
    in.expect('(');
    double v[4];
    for (int i = 0; i < 4; ++i) {
      if (i > 0) in.expect(',');
      v[i] = in.required_number("a number");
      if ((i == 0 || i == 2) && !(v[i] >= 0.0 && v[i] <= 1.0)) in.fail(i == 0 ? "x1 must be in [0, 1]" : "x2 must be in [0, 1]");
    }
    in.expect(')');
    keyword(v[0], v[1], v[2], v[3]);
  } else if (name == "steps") {
    in.expect('(');
    const double n = in.required_number("the number of steps");
    if (!(n >= 1.0 && n == std::floor(n) && n <= 1e9)) in.fail("the number of steps must be a whole number >= 1");
    std::string position = "jump-end";
    if (in.accept(',')) {
      const std::size_t at = in.here();
      position = in.word();
      if (position == "start") position = "jump-start";
      if (position == "end") position = "jump-end";
      if (position != "jump-start" && position != "jump-end" && position != "jump-none" && position != "jump-both")
        in.fail_at(at, "expected jump-start, jump-end, jump-none, jump-both, start or end");
    }
    in.expect(')');
    e.kind_ = Kind::steps;
    e.steps_ = static_cast<int>(n);
    e.jump_at_start_ = position == "jump-start" || position == "jump-both";
    // CSS: jump-none has n - 1 jumps, jump-both n + 1, the others n.
    e.jumps_ = position == "jump-none" ? e.steps_ - 1 : position == "jump-both" ? e.steps_ + 1 : e.steps_;
    if (e.jumps_ < 1) in.fail("steps(n, jump-none) needs n >= 2");
  } else if (name == "linear") {
    in.expect('(');
    // Stops: a number and up to two percentages, in any order ("<number> && <percentage>{0,2}").
    std::vector<double> out;
    std::vector<std::optional<double>> input;
    do {
      std::optional<double> y;
      std::vector<double> percents;
      while (in.peek() != ',' && in.peek() != ')' && in.peek() != '\0') {
        const double v = in.required_number("a number or a percentage");
        if (in.accept('%')) {
          if (percents.size() == 2) in.fail("a linear() stop has at most two percentages");
          percents.push_back(v / 100.0);
        } else {
          if (y) in.fail("a linear() stop has one output number");
          y = v;
        }
      }
      if (!y) in.fail("a linear() stop needs an output number");
      if (percents.empty()) {
        out.push_back(*y);
        input.emplace_back();
      }
      for (const double x : percents) {  // two percentages: two points with the same output
        out.push_back(*y);
        input.emplace_back(x);
      }
    } while (in.accept(','));
    in.expect(')');
    if (out.size() < 2) in.fail("linear() needs at least two stops");
    // The spec's canonicalization: ends default to 0 and 1, inputs never decrease, runs of
    // missing inputs are spread evenly between their neighbours.
    if (!input.front()) input.front() = 0.0;
    if (!input.back()) input.back() = 1.0;
    double largest = -std::numeric_limits<double>::infinity();
    for (auto& x : input)
      if (x) largest = std::max(largest, *x), x = largest;
    for (std::size_t i = 0; i < input.size();) {
      if (input[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (!input[j]) ++j;
      const double a = *input[i - 1], b = *input[j];
      for (std::size_t k = i; k < j; ++k)
        input[k] = a + (b - a) * static_cast<double>(k - i + 1) / static_cast<double>(j - i + 1);
      i = j;
    }
    e.in_.clear();
    for (const auto& x : input) e.in_.push_back(*x);
    e.out_ = out;
    e.kind_ = Kind::points;
  } else {
    in.fail_at(name_at, "unknown easing function '" + name + "'");
  }
  if (!in.at_end()) in.fail("unexpected text after the easing function");
  e.text_ = std::string(text);
  return e;
}

double Easing::solve_x(double theta) const {
  if (theta <= 0.0) return 0.0;
  if (theta >= 1.0) return 1.0;
  const double cx = 3.0 * x1_, bx = 3.0 * (x2_ - x1_) - cx, ax = 1.0 - cx - bx;
  // x(p) is non-decreasing on [0, 1] (x1, x2 in [0, 1]): bracket [0, 1], Newton from p = theta.
  double lo = 0.0, hi = 1.0, p = theta;
  for (int it = 0; it < 200; ++it) {
    const double f = cubic(ax, bx, cx, p) - theta;
    if (f == 0.0) return p;
    (f < 0.0 ? lo : hi) = p;
    const double d = (3.0 * ax * p + 2.0 * bx) * p + cx;
    double next = d > 0.0 ? p - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - p) <= 2.0 * eps * std::max(p, eps) || hi - lo <= 2.0 * eps * hi) return next;
    p = next;
  }
  return p;
}

double Easing::operator()(double theta) const {
  switch (kind_) {
    case Kind::bezier: {
      if (theta <= 0.0) return 0.0;
      if (theta >= 1.0) return 1.0;
      const double cy = 3.0 * y1_, by = 3.0 * (y2_ - y1_) - cy, ay = 1.0 - cy - by;
      return cubic(ay, by, cy, solve_x(theta));
    }
    case Kind::steps: {
      // CSS steps(): current step = floor(theta n) (+1 for a jump at the start), clamped to
      // [0, jumps], divided by the number of jumps.
      double step = std::floor(theta * steps_);
      if (jump_at_start_) step += 1.0;
      if (theta >= 0.0 && step < 0.0) step = 0.0;
      if (theta <= 1.0 && step > jumps_) step = jumps_;
      return step / jumps_;
    }
    case Kind::points: {
      // CSS linear(): the last point with input <= theta and the next one (the last two at
      // the end); equal inputs give the later output.
      const std::size_t n = in_.size();
      std::size_t a = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (in_[i] <= theta) a = i;
      if (a == n - 1) --a;
      if (in_[a] == in_[a + 1]) return out_[a + 1];
      return out_[a] + (theta - in_[a]) / (in_[a + 1] - in_[a]) * (out_[a + 1] - out_[a]);
    }
  }
  return theta;
}

double Easing::slope(double theta) const {
  if (kind_ == Kind::steps) return 0.0;
  if (kind_ == Kind::points) {
    const std::size_t n = in_.size();
    std::size_t a = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (in_[i] <= theta) a = i;
    if (a == n - 1) --a;
    while (a + 1 < n - 1 && in_[a] == in_[a + 1]) ++a;  // the right-hand piece at a jump
    if (in_[a] == in_[a + 1]) return 0.0;
    return (out_[a + 1] - out_[a]) / (in_[a + 1] - in_[a]);
  }
  const double p = solve_x(std::clamp(theta, 0.0, 1.0));
  const double cx = 3.0 * x1_, bx = 3.0 * (x2_ - x1_) - cx, ax = 1.0 - cx - bx;
  const double cy = 3.0 * y1_, by = 3.0 * (y2_ - y1_) - cy, ay = 1.0 - cy - by;
  // Derivatives of orders 1..3 of x(p) and y(p). Where x' vanishes (to rounding), the slope
  // is the ratio of the first derivatives that do not (l'Hôpital), if y's lower ones vanish too.
  const double dx[3] = {(3.0 * ax * p + 2.0 * bx) * p + cx, 6.0 * ax * p + 2.0 * bx, 6.0 * ax};
  const double dy[3] = {(3.0 * ay * p + 2.0 * by) * p + cy, 6.0 * ay * p + 2.0 * by, 6.0 * ay};
  const double tol_x = 8.0 * eps * (std::fabs(ax) + std::fabs(bx) + std::fabs(cx));
  const double tol_y = 8.0 * eps * (std::fabs(ay) + std::fabs(by) + std::fabs(cy));
  for (int order = 0; order < 3; ++order) {
    if (std::fabs(dx[order]) > tol_x) return dy[order] / dx[order];
    if (std::fabs(dy[order]) > tol_y)
      throw Error(ErrorCode::computation_failed, "easing '" + text_ + "' has a vertical tangent at time fraction " +
                                                     std::to_string(theta) + ": the speed there is unbounded");
  }
  return 0.0;
}

double Easing::slope_rate(double theta) const {
  if (kind_ != Kind::bezier) return 0.0;
  const double p = solve_x(std::clamp(theta, 0.0, 1.0));
  const double cx = 3.0 * x1_, bx = 3.0 * (x2_ - x1_) - cx, ax = 1.0 - cx - bx;
  const double cy = 3.0 * y1_, by = 3.0 * (y2_ - y1_) - cy, ay = 1.0 - cy - by;
  const double x1 = (3.0 * ax * p + 2.0 * bx) * p + cx, x2 = 6.0 * ax * p + 2.0 * bx;
  const double y1 = (3.0 * ay * p + 2.0 * by) * p + cy, y2 = 6.0 * ay * p + 2.0 * by;
  // d2y/dtheta2 = (y'' x' - y' x'') / x'^3.
  const double r = (y2 * x1 - y1 * x2) / (x1 * x1 * x1);
  if (std::isfinite(r) && std::fabs(x1) > 1e-6) return r;
  // Near a vertical tangent: a one-sided difference of the slope, away from the tangent point.
  const double h = 1e-6, dir = theta + 2.0 * h <= 1.0 ? 1.0 : -1.0;
  return dir * (slope(theta + 2.0 * dir * h) - slope(theta + dir * h)) / h;
}

}  // namespace splinepace
