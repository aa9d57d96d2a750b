#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace splinepace::cli {
namespace {

constexpr const char* kCurveColor = "#8c8c8c";

std::string fmt2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::vector<io::Series> curve_series(const CubicSpline<2>& spline, int per_segment) {
  io::Series path, runout;
  path.label = "spline";
  path.line = true;
  path.color = kCurveColor;
  runout = path;
  runout.label = spline.segments().size() > spline.path_segment_count() ? "run-out (additional point)" : "";
  runout.dashed = true;
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    io::Series& s = i < spline.path_segment_count() ? path : runout;
    const Segment<2>& seg = spline.segments()[i];
    for (int j = 0; j <= per_segment; ++j) {
      if (j == 0 && !s.x.empty()) continue;  // shared knot
      const Vec2 p = seg.position(seg.h * j / per_segment);
      s.x.push_back(p[0]);
      s.y.push_back(p[1]);
    }
  }
  std::vector<io::Series> out{path};
  if (!runout.x.empty()) {
    // Start the run-out at P_n so the dashes join the curve.
    runout.x.insert(runout.x.begin(), path.x.back());
    runout.y.insert(runout.y.begin(), path.y.back());
    out.push_back(runout);
  }
  return out;
}

io::Series data_series(const CubicSpline<2>& spline) {
  io::Series d;
  d.label = "data points";
  d.marker = io::Marker::cross;
  d.color = "#444444";
  d.css_class = "data";
  d.size = 3.5;
  const auto pts = spline.points();
  // A closed curve repeats the seam at the end: mark it once.
  const std::size_t n = spline.closed() ? pts.size() - 1 : pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    d.x.push_back(pts[i][0]);
    d.y.push_back(pts[i][1]);
  }
  return d;
}

io::Series sample_series(const std::vector<Sample<2>>& samples, const std::string& label, io::Marker marker,
                         const std::string& color, const std::string& css_class) {
  io::Series s;
  s.label = label;
  s.marker = marker;
  s.color = color;
  s.css_class = css_class;
  for (const Sample<2>& x : samples) {
    s.x.push_back(x.point[0]);
    s.y.push_back(x.point[1]);
  }
  return s;
}

io::Panel titled_panel(const std::string& title, const std::string& xlabel, const std::string& ylabel, double width,
                       double height) {
  io::Panel p;
  p.width = width;
  p.height = height;
  p.axes.title = title;
  p.axes.xlabel = xlabel;
  p.axes.ylabel = ylabel;
  return p;
}

io::Panel curve_plot(const CubicSpline<2>& spline, const std::string& title, double width, double height, bool data) {
  io::Panel p = titled_panel(title, "x", "y", width, height);
  p.axes.equal_aspect = true;
  p.axes.series = curve_series(spline);
  if (data) p.axes.series.push_back(data_series(spline));
  return p;
}

io::Figure figure_of(std::vector<io::Panel> panels, double height) {
  io::Figure fig;
  fig.width = 600;
  fig.height = height;
  fig.panels = std::move(panels);
  return fig;
}

std::vector<double> relative_speed(const std::vector<Sample<2>>& samples) {
  const std::size_t n = samples.size();
  std::vector<double> v(n, 1.0);
  if (n < 2) return v;
  const double mean = (samples.back().s - samples.front().s) / static_cast<double>(n - 1);
  if (!(std::fabs(mean) > 0.0)) return v;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
    v[k] = (samples[b].s - samples[a].s) / static_cast<double>(b - a) / mean;
  }
  return v;
}

std::string run_plot_svg(const CubicSpline<2>& spline, const std::vector<Sample<2>>& samples, const std::string& title,
                         const SpeedTrace& trace) {
  io::Panel main = curve_plot(spline, title, 600, 400);
  const bool limits = trace.limit.size() == samples.size() && trace.speed.size() == samples.size() && !samples.empty();
  const std::vector<double> v = limits ? trace.speed : relative_speed(samples);
  const double vmax = *std::max_element(v.begin(), v.end()), vmin = *std::min_element(v.begin(), v.end());
  // A spread below 1e-9 of the mean is rounding, not a change of speed: one colour, a flat panel
  // with its own limits (the axis would otherwise stretch the noise over the panel and label
  // every tick 1).
  const bool constant = !(vmax - vmin > 1e-9 * std::max(std::fabs(vmax), std::fabs(vmin)));
  io::Series dots = sample_series(samples, constant ? "samples (constant speed)" : "samples (colour: speed)",
                                  io::Marker::dot, "#1f77b4", "sample");
  for (double x : v) dots.point_colors.push_back(io::ramp_color(constant ? 0.5 : (x - vmin) / (vmax - vmin)));
  dots.size = 3.0;
  main.axes.series.push_back(dots);
  io::Panel speed;
  main.axes.legend_at = std::array<double, 2>{20, 402};
  main.axes.legend_row = true;
  speed.y = 430;
  speed.width = 600;
  speed.height = 160;
  speed.axes.xlabel = limits ? "arc length travelled" : "arc length s from P1";
  speed.axes.ylabel = limits ? "speed (units / s)" : constant ? "speed / mean (constant)" : "speed / mean";
  io::Series sv;
  sv.line = true;
  sv.marker = io::Marker::dot;
  sv.size = 1.8;
  sv.color = "#1f77b4";
  for (std::size_t k = 0; k < samples.size(); ++k) {
    sv.x.push_back(samples[k].s);
    sv.y.push_back(v[k]);
  }
  if (limits) {
    // The speed as a thick line, the limit curve thin on top of it (where a limit holds the
    // motion the two coincide), both labelled.
    sv.label = "speed";
    sv.marker = io::Marker::none;
    sv.width = 3.0;
    speed.axes.series.push_back(sv);
    io::Series lim;
    lim.line = true;
    lim.color = "#d62728";
    lim.width = 1.0;
    lim.label = "limit curve";
    for (std::size_t k = 0; k < samples.size(); ++k) {
      lim.x.push_back(samples[k].s);
      lim.y.push_back(trace.limit[k]);
    }
    speed.axes.series.push_back(lim);
    const double top = *std::max_element(trace.limit.begin(), trace.limit.end());
    speed.axes.limits = std::array<double, 4>{samples.front().s, samples.back().s, 0.0, 1.08 * top};
    speed.axes.legend_at = std::array<double, 2>{384, 402};  // beside the curve's legend
    speed.axes.legend_row = true;
  } else {
    speed.axes.series.push_back(sv);
  }
  speed.axes.legend = limits;
  if (constant && !samples.empty() && !limits)
    speed.axes.limits = std::array<double, 4>{samples.front().s, samples.back().s, 0.5, 1.5};
  return io::render_svg(figure_of({main, speed}, 590));
}

io::Panel curve_panel(const CubicSpline<2>& spline, const std::vector<Sample<2>>& samples, const std::string& title,
                      double x, double y, double width, double height) {
  io::Panel p;
  p.x = x;
  p.y = y;
  p.width = width;
  p.height = height;
  p.axes.title = title;
  p.axes.equal_aspect = true;
  p.axes.legend = false;
  p.axes.series = curve_series(spline);
  io::Series marks = sample_series(samples, "", io::Marker::dot, "#4a90c8", "");
  marks.size = 2.2;
  p.axes.series.push_back(marks);
  return p;
}

std::string animation_svg(const std::vector<AnimatedPanel>& panels, double width, double height, double fps) {
  io::Figure fig;
  fig.width = width;
  fig.height = height;
  std::string anim;
  for (const AnimatedPanel& a : panels) {
    fig.panels.push_back(a.panel);
    if (a.samples.empty()) continue;
    const io::PlotFrame f = io::plot_frame(a.panel);
    std::string xs, ys;
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      if (k) xs += ';', ys += ';';
      xs += fmt2(f.px(a.samples[k].point[0]));
      ys += fmt2(f.py(a.samples[k].point[1]));
    }
    // One sample per frame: discrete values, each held 1/fps seconds.
    const std::string dur = fmt2(static_cast<double>(a.samples.size()) / fps) + "s";
    anim += "<circle class=\"mover\" r=\"5\" fill=\"#d62728\" stroke=\"#000000\" stroke-width=\"0.6\" cx=\"" +
            fmt2(f.px(a.samples[0].point[0])) + "\" cy=\"" + fmt2(f.py(a.samples[0].point[1])) + "\">\n" +
            "<animate attributeName=\"cx\" calcMode=\"discrete\" dur=\"" + dur +
            "\" repeatCount=\"indefinite\" values=\"" + xs + "\"/>\n" +
            "<animate attributeName=\"cy\" calcMode=\"discrete\" dur=\"" + dur +
            "\" repeatCount=\"indefinite\" values=\"" + ys + "\"/>\n</circle>\n";
  }
  fig.extra_svg = anim;
  return io::render_svg(fig);
}

}  // namespace splinepace::cli
