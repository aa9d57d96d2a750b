// A curve fitted for a run: the spline through the points, its arc-length table, and what the
// run's summary says about it (the input, the fit). Copies share the same curve.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>
#include <string>

#include <nlohmann/json.hpp>

#include "splinepace/arc_length.hpp"
#include "splinepace/cubic_spline.hpp"
#include "splinepace/input_data.hpp"
#include "splinepace/job/sample_spec.hpp"

namespace splinepace::job {

/// A spline and its arc-length table, kept together (the table points into the spline).
template <int D>
struct Fitted {
  Fitted(CubicSpline<D> s, unsigned threads, std::vector<double> roll = {})
      : spline(std::move(s)), table(spline, threads), knot_roll(std::move(roll)) {}
  Fitted(const Fitted&) = delete;
  Fitted& operator=(const Fitted&) = delete;
  const CubicSpline<D> spline;
  const ArcLengthTable<D> table;
  /// The input's roll column at each knot of the sampled range (degrees; empty: none).
  const std::vector<double> knot_roll;
};

class Path {
 public:
  /// Fits the curve of `fit` through `points` (any curve, an SVG path's control polygon) and
  /// builds its arc-length table on `threads` workers (the table does not depend on them).
  /// @throws Error (invalid_argument) for fit options that do not go together; the fit's
  ///         errors with the file and line of the offending point.
  Path(const PointData& points, const FitSpec& fit, unsigned threads = 1);

  int dimension() const { return d2_ ? 2 : 3; }
  const std::string& source() const { return source_; }
  std::size_t point_count() const { return point_count_; }
  const FitSpec& fit() const { return fit_; }
  double length() const;
  /// Milliseconds the fit and the table took.
  double fit_ms() const { return fit_ms_; }
  double table_ms() const { return table_ms_; }

  /// f(fitted) with the Fitted<2> or Fitted<3> of the path.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return d2_ ? f(*d2_) : f(*d3_);
  }

  /// input, dimension, points, segments, closed, curve, end, tau_end, extra, and param (the
  /// natural spline) or alpha (Catmull–Rom, Kochanek–Bartels).
  nlohmann::json summary() const;

 private:
  std::shared_ptr<const Fitted<2>> d2_;
  std::shared_ptr<const Fitted<3>> d3_;
  std::string source_;
  std::size_t point_count_ = 0;
  FitSpec fit_;
  double fit_ms_ = 0.0, table_ms_ = 0.0;
};

}  // namespace splinepace::job
