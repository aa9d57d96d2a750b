// Plots as SVG 1.1 that look like a paper's: axes with "nice" ticks and numbers, axis labels,
// a legend, a title, equal aspect for curves, log scales, insets. No script, no external
// resources, so a browser and rsvg-convert render them alike.
//
// A Figure is a list of panels (each an Axes in a pixel rectangle); an inset is just a panel
// drawn over another one. Every marker of a series carries the series' CSS class, so tests
// and users can find them (class="sample paper", class="data", ...).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace splinepace::io {

enum class Marker { none, plus, circle, cross, dot };

struct Series {
  std::string label;  ///< legend entry ("" = none)
  std::vector<double> x, y;
  bool line = false;  ///< connect the points
  Marker marker = Marker::none;
  std::string color = "#000000";
  std::vector<std::string> point_colors;  ///< per-marker colours (overrides color), optional
  std::string css_class;                  ///< class attribute of every marker
  double width = 1.2;                     ///< line width in px
  double size = 4.0;                      ///< marker half-size in px
  bool dashed = false;
};

struct Axes {
  std::string title, xlabel, ylabel;
  bool equal_aspect = false;
  bool log_y = false;
  std::optional<std::array<double, 4>> limits;  ///< xmin, xmax, ymin, ymax (else from the data)
  std::vector<Series> series;
  bool legend = true;
  /// Where the legend goes, in figure pixels (top left); default: inside the plot, top right.
  std::optional<std::array<double, 2>> legend_at;
  bool legend_row = false;  ///< entries side by side instead of stacked
  bool ticks = true;  ///< numbers on the axes (insets may leave them out)
};

struct Panel {
  Axes axes;
  double x = 0, y = 0, width = 600, height = 450;  ///< pixel rectangle in the figure
  bool framed_background = false;                   ///< a white box with a border (insets)
};

struct Figure {
  double width = 600, height = 450;
  std::vector<Panel> panels;
  std::string extra_svg;  ///< appended inside the svg element (animations)
};

/// The SVG document.
std::string render_svg(const Figure& figure);

/// The pixel transform of a panel's plot area, for drawing extras over it.
struct PlotFrame {
  double left, top, width, height;  ///< plot area in pixels
  double xmin, xmax, ymin, ymax;    ///< data limits (log10 values for a log axis)
  bool log_y = false;
  double px(double x) const { return left + (x - xmin) / (xmax - xmin) * width; }
  double py(double y) const;
};
PlotFrame plot_frame(const Panel& panel);

/// "Nice" tick positions covering [lo, hi] (1, 2, 5 times a power of ten), about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// A colour from blue (0) through green to red (1), for speed colouring.
std::string ramp_color(double fraction);

/// Text escaped for XML.
std::string xml_escape(const std::string& text);

}  // namespace splinepace::io
