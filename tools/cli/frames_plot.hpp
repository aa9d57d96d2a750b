// The plot of a 3D run (--svg, --animate on a 3D path): the path in an orthographic view, the
// data points, the samples and, with --frame, the frames' axes (tangent red, up green, side blue)
// at evenly spaced samples. --animate adds a script: drag to turn the view, and an object whose
// axes follow the frames moves through the samples at --fps.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "splinepace/splinepace.hpp"

namespace splinepace::cli {

struct Plot3 {
  std::vector<Sample<3>> samples;
  std::vector<Frame> frames;  // one per sample with --frame, else empty
};

std::string frames_plot_svg(const CubicSpline<3>& spline, const Plot3& plot, const std::string& title,
                            std::optional<double> animate_fps);

}  // namespace splinepace::cli
