// Easing functions as CSS Easing Functions Level 2 defines them: an easing maps the time
// fraction theta in [0, 1] to the fraction of the motion done. Used by the ease rule
// (rules.hpp): sample k of M sits at the fraction easing(theta_k) of the path, theta_k =
// (k - 1)/(M - 1).
//
//   linear                          the identity
//   ease, ease-in, ease-out, ease-in-out
//                                   cubic-bezier(.25,.1,.25,1), (.42,0,1,1), (0,0,.58,1), (.42,0,.58,1)
//   cubic-bezier(x1, y1, x2, y2)    the Bézier curve (0,0), (x1,y1), (x2,y2), (1,1); x1, x2 in
//                                   [0, 1], y1, y2 any ("back" easings leave [0, 1])
//   steps(n[, jump-start | jump-end | jump-none | jump-both | start | end]), step-start, step-end
//   linear(stop, ...)               stops "y", "y p%" or "y p% q%" (two points), missing inputs
//                                   spread evenly, inputs made non-decreasing (the spec's
//                                   canonicalization), evaluated piecewise linearly
//
// cubic-bezier solves x(p) = theta by Newton from a good start with a bisection fallback, to
// a few ulps of p; y(p) is then as accurate as the curve's conditioning allows (1e-12
// absolute wherever dy/dtheta is moderate). slope() is dy/dtheta; at a vertical tangent of
// the curve it is the one-sided limit, and where that limit is unbounded it throws rather
// than return Inf.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace splinepace {

class Easing {
 public:
  /// Parses a CSS easing function.
  /// @throws Error (invalid_argument) naming the text and the position of the problem.
  static Easing parse(std::string_view text);
  static Easing cubic_bezier(double x1, double y1, double x2, double y2);
  static Easing linear() { return Easing(); }

  /// The output progress at input theta in [0, 1].
  double operator()(double theta) const;
  /// d output / d theta at theta (for steps, 0; at a corner of linear(), the right-hand slope).
  /// @throws Error (computation_failed) where the slope is unbounded (a vertical tangent).
  double slope(double theta) const;
  /// d^2 output / d theta^2 (0 for steps and linear()); finite: where the curvature of the
  /// cubic-bezier is unbounded, a one-sided difference of the slope over 1e-6.
  double slope_rate(double theta) const;

  const std::string& text() const { return text_; }

 private:
  enum class Kind { bezier, steps, points };
  Easing() = default;
  /// For the Bézier: the curve parameter p with x(p) = theta.
  double solve_x(double theta) const;

  Kind kind_ = Kind::points;
  std::string text_ = "linear";
  double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;   // Bézier control points
  int steps_ = 1, jumps_ = 1;                  // steps: intervals and jumps
  bool jump_at_start_ = false;
  std::vector<double> in_{0.0, 1.0}, out_{0.0, 1.0};  // linear(): canonical points
};

}  // namespace splinepace
