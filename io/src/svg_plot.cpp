#include "splinepace/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace splinepace::io {
namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

/// A tick label: the shortest of %g forms that shows the tick, without "-0".
std::string tick_label(double v, double step) {
  if (std::fabs(v) < 1e-9 * step) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Margins {
  double left, right, top, bottom;
};

Margins margins_of(const Panel& p) {
  if (!p.axes.ticks) return {6, 6, p.axes.title.empty() ? 6.0 : 18.0, 6};
  return {p.axes.ylabel.empty() ? 48.0 : 62.0, 14, p.axes.title.empty() ? 12.0 : 28.0,
          p.axes.xlabel.empty() ? 28.0 : 44.0};
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void finish(double pad) {
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi == lo) {
      const double d = lo == 0 ? 1.0 : std::fabs(lo) * 0.1;
      lo -= d, hi += d;
    }
    const double d = (hi - lo) * pad;
    lo -= d, hi += d;
  }
};

void marker_svg(std::string& out, Marker m, double x, double y, double s, const std::string& color,
                const std::string& cls, double width) {
  const std::string c = cls.empty() ? "" : " class=\"" + xml_escape(cls) + "\"";
  const std::string stroke = " stroke=\"" + color + "\" stroke-width=\"" + fmt(width) + "\"";
  switch (m) {
    case Marker::plus:
      out += "<path" + c + stroke + " fill=\"none\" d=\"M" + fmt(x - s) + " " + fmt(y) + "H" + fmt(x + s) + "M" +
             fmt(x) + " " + fmt(y - s) + "V" + fmt(y + s) + "\"/>\n";
      break;
    case Marker::cross:
      out += "<path" + c + stroke + " fill=\"none\" d=\"M" + fmt(x - s) + " " + fmt(y - s) + "L" + fmt(x + s) + " " +
             fmt(y + s) + "M" + fmt(x - s) + " " + fmt(y + s) + "L" + fmt(x + s) + " " + fmt(y - s) + "\"/>\n";
      break;
    case Marker::circle:
      out += "<circle" + c + stroke + " fill=\"none\" cx=\"" + fmt(x) + "\" cy=\"" + fmt(y) + "\" r=\"" + fmt(s) +
             "\"/>\n";
      break;
    case Marker::dot:
      out += "<circle" + c + " fill=\"" + color + "\" stroke=\"none\" cx=\"" + fmt(x) + "\" cy=\"" + fmt(y) +
             "\" r=\"" + fmt(s) + "\"/>\n";
      break;
    case Marker::none:
      break;
  }
}

void panel_svg(std::string& out, const Panel& p, int id) {
  const Axes& a = p.axes;
  const PlotFrame f = plot_frame(p);
  if (p.framed_background)
    out += "<rect x=\"" + fmt(p.x) + "\" y=\"" + fmt(p.y) + "\" width=\"" + fmt(p.width) + "\" height=\"" +
           fmt(p.height) + "\" fill=\"#ffffff\" stroke=\"#555555\" stroke-width=\"0.8\"/>\n";
  // Ticks, numbers and grid.
  if (a.ticks) {
    const std::vector<double> xt = nice_ticks(f.xmin, f.xmax);
    const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
    for (double t : xt) {
      const double X = f.px(t);
      out += "<line x1=\"" + fmt(X) + "\" y1=\"" + fmt(f.top + f.height) + "\" x2=\"" + fmt(X) + "\" y2=\"" +
             fmt(f.top + f.height + 4) + "\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
      out += "<line x1=\"" + fmt(X) + "\" y1=\"" + fmt(f.top) + "\" x2=\"" + fmt(X) + "\" y2=\"" +
             fmt(f.top + f.height) + "\" stroke=\"#e4e4e4\" stroke-width=\"0.6\"/>\n";
      out += "<text x=\"" + fmt(X) + "\" y=\"" + fmt(f.top + f.height + 15) + "\" text-anchor=\"middle\">" +
             tick_label(t, xstep) + "</text>\n";
    }
    if (f.log_y) {
      const double decades = f.ymax - f.ymin;
      const int every = decades > 20 ? 3 : decades > 10 ? 2 : 1;  // label density
      for (double e = std::ceil(f.ymin - 1e-9); e <= f.ymax + 1e-9; e += 1.0) {
        const bool labelled = static_cast<long long>(std::llround(e)) % every == 0;
        const double Y = f.top + (f.ymax - e) / (f.ymax - f.ymin) * f.height;
        out += "<line x1=\"" + fmt(f.left - 4) + "\" y1=\"" + fmt(Y) + "\" x2=\"" + fmt(f.left) + "\" y2=\"" + fmt(Y) +
               "\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
        out += "<line x1=\"" + fmt(f.left) + "\" y1=\"" + fmt(Y) + "\" x2=\"" + fmt(f.left + f.width) + "\" y2=\"" +
               fmt(Y) + "\" stroke=\"#e4e4e4\" stroke-width=\"0.6\"/>\n";
        if (!labelled) continue;
        char ex[16];
        std::snprintf(ex, sizeof ex, "%d", static_cast<int>(e));
        out += "<text x=\"" + fmt(f.left - 7) + "\" y=\"" + fmt(Y + 4) + "\" text-anchor=\"end\">10<tspan dy=\"-5\" "
               "font-size=\"8\">" + std::string(ex) + "</tspan></text>\n";
      }
    } else {
      const std::vector<double> yt = nice_ticks(f.ymin, f.ymax);
      const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
      for (double t : yt) {
        const double Y = f.py(t);
        out += "<line x1=\"" + fmt(f.left - 4) + "\" y1=\"" + fmt(Y) + "\" x2=\"" + fmt(f.left) + "\" y2=\"" + fmt(Y) +
               "\" stroke=\"#000000\" stroke-width=\"0.8\"/>\n";
        out += "<line x1=\"" + fmt(f.left) + "\" y1=\"" + fmt(Y) + "\" x2=\"" + fmt(f.left + f.width) + "\" y2=\"" +
               fmt(Y) + "\" stroke=\"#e4e4e4\" stroke-width=\"0.6\"/>\n";
        out += "<text x=\"" + fmt(f.left - 7) + "\" y=\"" + fmt(Y + 4) + "\" text-anchor=\"end\">" +
               tick_label(t, ystep) + "</text>\n";
      }
    }
  }
  // Series, clipped to the plot area.
  const std::string clip = "clip" + std::to_string(id);
  out += "<clipPath id=\"" + clip + "\"><rect x=\"" + fmt(f.left) + "\" y=\"" + fmt(f.top) + "\" width=\"" +
         fmt(f.width) + "\" height=\"" + fmt(f.height) + "\"/></clipPath>\n<g clip-path=\"url(#" + clip + ")\">\n";
  for (const Series& s : a.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.line) {
      std::string pts;
      const auto flush = [&] {
        if (!pts.empty())
          out += "<polyline fill=\"none\" stroke=\"" + s.color + "\" stroke-width=\"" + fmt(s.width) + "\"" +
                 (s.dashed ? " stroke-dasharray=\"5,3\"" : "") + " points=\"" + pts + "\"/>\n";
        pts.clear();
      };
      for (std::size_t i = 0; i < n; ++i) {
        const double y = a.log_y ? (s.y[i] > 0 ? std::log10(s.y[i]) : NAN) : s.y[i];
        if (!std::isfinite(s.x[i]) || !std::isfinite(y)) {
          flush();
          continue;
        }
        pts += fmt(f.px(s.x[i])) + "," + fmt(f.top + (f.ymax - y) / (f.ymax - f.ymin) * f.height) + " ";
      }
      flush();
    }
    if (s.marker != Marker::none)
      for (std::size_t i = 0; i < n; ++i) {
        const double y = a.log_y ? (s.y[i] > 0 ? std::log10(s.y[i]) : NAN) : s.y[i];
        if (!std::isfinite(s.x[i]) || !std::isfinite(y)) continue;
        const std::string& color = i < s.point_colors.size() ? s.point_colors[i] : s.color;
        marker_svg(out, s.marker, f.px(s.x[i]), f.top + (f.ymax - y) / (f.ymax - f.ymin) * f.height, s.size, color,
                   s.css_class, s.width);
      }
  }
  out += "</g>\n";
  // Frame, labels, title.
  out += "<rect x=\"" + fmt(f.left) + "\" y=\"" + fmt(f.top) + "\" width=\"" + fmt(f.width) + "\" height=\"" +
         fmt(f.height) + "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.9\"/>\n";
  if (!a.title.empty())
    out += "<text x=\"" + fmt(f.left + f.width / 2) + "\" y=\"" + fmt(p.y + (a.ticks ? 18.0 : 13.0)) +
           "\" text-anchor=\"middle\" font-size=\"" + (a.ticks ? "13" : "10") + "\" font-weight=\"bold\">" +
           xml_escape(a.title) + "</text>\n";
  if (!a.xlabel.empty())
    out += "<text x=\"" + fmt(f.left + f.width / 2) + "\" y=\"" + fmt(f.top + f.height + 34) +
           "\" text-anchor=\"middle\">" + xml_escape(a.xlabel) + "</text>\n";
  if (!a.ylabel.empty()) {
    const double X = p.x + 14, Y = f.top + f.height / 2;
    out += "<text x=\"" + fmt(X) + "\" y=\"" + fmt(Y) + "\" text-anchor=\"middle\" transform=\"rotate(-90 " + fmt(X) +
           " " + fmt(Y) + ")\">" + xml_escape(a.ylabel) + "</text>\n";
  }
  // Legend, top right inside the plot area.
  std::vector<const Series*> entries;
  for (const Series& s : a.series)
    if (!s.label.empty()) entries.push_back(&s);
  if (a.legend && !entries.empty()) {
    std::vector<double> widths;
    for (const Series* s : entries) widths.push_back(6.3 * static_cast<double>(s->label.size()) + 34);
    double w = 0, h = 0;
    if (a.legend_row) {
      for (double x : widths) w += x;
      h = 22;
    } else {
      w = *std::max_element(widths.begin(), widths.end());
      h = 16.0 * static_cast<double>(entries.size()) + 6;
    }
    const double x0 = a.legend_at ? (*a.legend_at)[0] : f.left + f.width - w - 6;
    const double y0 = a.legend_at ? (*a.legend_at)[1] : f.top + 6;
    out += "<rect x=\"" + fmt(x0) + "\" y=\"" + fmt(y0) + "\" width=\"" + fmt(w) + "\" height=\"" + fmt(h) +
           "\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#888888\" stroke-width=\"0.6\"/>\n";
    double ex = x0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Series& s = *entries[i];
      const double yy = a.legend_row ? y0 + 15 : y0 + 12 + 16.0 * static_cast<double>(i);
      const double xx = a.legend_row ? ex : x0;
      ex += widths[i];
      if (s.line)
        out += "<line x1=\"" + fmt(xx + 5) + "\" y1=\"" + fmt(yy - 4) + "\" x2=\"" + fmt(xx + 25) + "\" y2=\"" +
               fmt(yy - 4) + "\" stroke=\"" + s.color + "\" stroke-width=\"" + fmt(s.width) + "\"" +
               (s.dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>\n";
      if (s.marker != Marker::none) marker_svg(out, s.marker, xx + 15, yy - 4, s.size, s.color, "", s.width);
      out += "<text x=\"" + fmt(xx + 30) + "\" y=\"" + fmt(yy) + "\">" + xml_escape(s.label) + "</text>\n";
    }
  }
}

}  // namespace

double PlotFrame::py(double y) const {
  const double v = log_y ? std::log10(y) : y;
  return top + (ymax - v) / (ymax - ymin) * height;
}

PlotFrame plot_frame(const Panel& p) {
  const Margins m = margins_of(p);
  PlotFrame f;
  f.left = p.x + m.left;
  f.top = p.y + m.top;
  f.width = std::max(10.0, p.width - m.left - m.right);
  f.height = std::max(10.0, p.height - m.top - m.bottom);
  f.log_y = p.axes.log_y;
  if (p.axes.limits) {
    const auto& l = *p.axes.limits;
    f.xmin = l[0], f.xmax = l[1];
    f.ymin = f.log_y ? std::log10(l[2]) : l[2];
    f.ymax = f.log_y ? std::log10(l[3]) : l[3];
  } else {
    Range rx, ry;
    for (const Series& s : p.axes.series)
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        if (f.log_y && !(s.y[i] > 0)) continue;
        rx.add(s.x[i]);
        ry.add(f.log_y ? std::log10(s.y[i]) : s.y[i]);
      }
    rx.finish(0.04);
    ry.finish(f.log_y ? 0.02 : 0.06);
    if (f.log_y) ry.lo = std::floor(ry.lo), ry.hi = std::ceil(ry.hi);  // whole decades
    f.xmin = rx.lo, f.xmax = rx.hi, f.ymin = ry.lo, f.ymax = ry.hi;
  }
  if (p.axes.equal_aspect && !f.log_y) {
    // One data unit is the same number of pixels on both axes: widen the tighter range.
    const double sx = (f.xmax - f.xmin) / f.width, sy = (f.ymax - f.ymin) / f.height;
    if (sx > sy) {
      const double c = 0.5 * (f.ymin + f.ymax), h = 0.5 * sx * f.height;
      f.ymin = c - h, f.ymax = c + h;
    } else {
      const double c = 0.5 * (f.xmin + f.xmax), h = 0.5 * sy * f.width;
      f.xmin = c - h, f.xmax = c + h;
    }
  }
  return f;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
  return t;
}

std::string ramp_color(double q) {
  q = std::clamp(std::isfinite(q) ? q : 0.0, 0.0, 1.0);
  // blue -> cyan -> green -> yellow -> red
  const double r = std::clamp(2.0 * q - 0.5, 0.0, 1.0) * 255, g = std::clamp(q < 0.5 ? 2.0 * q : 2.0 - 2.0 * q + 0.4, 0.0, 1.0) * 220,
               b = std::clamp(1.0 - 2.0 * q + 0.2, 0.0, 1.0) * 255;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(r), static_cast<int>(g), static_cast<int>(b));
  return buf;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
    }
  }
  return out;
}

std::string render_svg(const Figure& fig) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                    "version=\"1.1\" width=\"" + fmt(fig.width) + "\" height=\"" + fmt(fig.height) +
                    "\" viewBox=\"0 0 " + fmt(fig.width) + " " + fmt(fig.height) +
                    "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"11\">\n"
                    "<rect x=\"0\" y=\"0\" width=\"" + fmt(fig.width) + "\" height=\"" + fmt(fig.height) +
                    "\" fill=\"#ffffff\"/>\n";
  int id = 0;
  for (const Panel& p : fig.panels) panel_svg(out, p, id++);
  out += fig.extra_svg;
  out += "</svg>\n";
  return out;
}

}  // namespace splinepace::io
