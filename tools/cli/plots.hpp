// Building blocks of the CLI's plots: the curve, data points and samples as plot series, the
// plot of one run (--svg), and SMIL animations (--animate, anim.svg).
#pragma once

#include <string>
#include <vector>

#include "splinepace/io/svg_plot.hpp"
#include "splinepace/splinepace.hpp"

namespace splinepace::cli {

/// The spline as a line: the sampled range, and the run-out of an additional point dashed.
std::vector<io::Series> curve_series(const CubicSpline<2>& spline, int per_segment = 48);
/// The data points the spline interpolates, marked x with class "data".
io::Series data_series(const CubicSpline<2>& spline);
/// Sample markers; `css_class` is put on every marker.
io::Series sample_series(const std::vector<Sample<2>>& samples, const std::string& label, io::Marker marker,
                         const std::string& color, const std::string& css_class);

/// A panel of `width` x `height` px with a title and axis labels.
io::Panel titled_panel(const std::string& title, const std::string& xlabel, const std::string& ylabel, double width,
                       double height);
/// A panel of a planar curve: x and y labels, equal aspect, the curve and (with `data`) its data points.
io::Panel curve_plot(const CubicSpline<2>& spline, const std::string& title, double width, double height,
                     bool data = true);
/// A 600 px wide figure of the given height holding `panels`.
io::Figure figure_of(std::vector<io::Panel> panels, double height);

/// Relative speed at each sample: the local spacing over the mean spacing (central
/// differences of s, one-sided at the ends).
std::vector<double> relative_speed(const std::vector<Sample<2>>& samples);

/// A run's speed at each sample (the `speed` column) and, for the limits rule, its limit curve
/// there (`v_limit`); empty where the run has none.
struct SpeedTrace {
  std::vector<double> speed, limit;
};

/// One run: the curve, the data points, the samples coloured by speed, and a panel of the speed
/// along the path: relative (the local spacing over the mean) or, for the limits rule, the
/// speed under the limit curve, in units per second.
std::string run_plot_svg(const CubicSpline<2>& spline, const std::vector<Sample<2>>& samples, const std::string& title,
                         const SpeedTrace& trace = {});

/// A marker that moves through `samples`, one per frame at `fps`, in every panel of `panels`
/// (each with its own samples), as SMIL <animate> elements with calcMode="discrete".
struct AnimatedPanel {
  io::Panel panel;
  std::vector<Sample<2>> samples;
};
std::string animation_svg(const std::vector<AnimatedPanel>& panels, double width, double height, double fps);

/// The panel of a curve with its samples, for animations.
io::Panel curve_panel(const CubicSpline<2>& spline, const std::vector<Sample<2>>& samples, const std::string& title,
                      double x, double y, double width, double height);

}  // namespace splinepace::cli
