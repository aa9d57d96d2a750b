#include "figures.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "plots.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/svg_path.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/job/run.hpp"

namespace splinepace::cli {
namespace {

constexpr const char* kPaperColor = "#d62728";
constexpr const char* kExactColor = "#1f77b4";

using Fitted2 = job::Fitted<2>;

/// The planar spline and table of a path made from 2D points.
const Fitted2& fitted2(const job::Path& path) {
  const Fitted2* out = nullptr;
  path.visit([&](const auto& f) {
    if constexpr (std::decay_t<decltype(f.spline)>::dimension == 2) out = &f;
  });
  if (!out) throw Error(ErrorCode::invalid_argument, "figures: a planar path was expected");
  return *out;
}

/// One rule on the figure-eight, by the paper's method and the exact one.
struct Comparison {
  std::string name;  // fig4, fig5, fig6
  std::string rule;
  std::vector<Sample<2>> paper, exact;
  PaperAccuracy accuracy;
  double exact_max_error = 0, exact_rms_error = 0;  // |ds / dL - 1| of the exact samples
};

/// Spacing error of realized samples against their targets: max and RMS of |ds/dL - 1|, with
/// s measured again from the table at each sample's parameter (not the placer's own value).
std::pair<double, double> spacing_error(const ArcLengthTable<2>& table, const std::vector<Sample<2>>& s) {
  double mx = 0, sum = 0;
  std::size_t n = 0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double want = s[k].target - s[k - 1].target;
    if (!(want > 0)) continue;
    const double got = table.length_at(SegmentParam{s[k].segment, s[k].t}) -
                       table.length_at(SegmentParam{s[k - 1].segment, s[k - 1].t});
    const double e = std::fabs(got / want - 1.0);
    mx = std::max(mx, e);
    sum += e * e;
    ++n;
  }
  return {mx, n ? std::sqrt(sum / static_cast<double>(n)) : 0.0};
}

/// The rule on the figure-eight by the paper's method and the exact one, through the job layer
/// (the paper's accuracy is its summary's).
Comparison compare(const job::Path& path, const std::string& name, const std::string& rule, const job::Rule& spec_rule,
                   std::optional<std::size_t> count) {
  Comparison c{name, rule, {}, {}, {}, 0, 0};
  job::SampleSpec spec;
  spec.rule = spec_rule;
  spec.count = count;
  spec.threads = 1;
  spec.method.method = job::Method::paper;
  job::SampleCollector<2> paper, exact;
  const nlohmann::json summary = job::run_sample(spec, path, paper);
  c.paper = paper.take();
  const auto& acc = summary["paper"];
  c.accuracy = {acc["max_rel_spacing_error"].get<double>(), acc["rms_rel_spacing_error"].get<double>(),
                acc["max_distance_to_exact"].get<double>()};
  spec.method.method = job::Method::exact;
  (void)job::run_sample(spec, path, exact);
  c.exact = exact.take();
  path.visit([&](const auto& f) {
    if constexpr (std::decay_t<decltype(f.spline)>::dimension == 2)
      std::tie(c.exact_max_error, c.exact_rms_error) = spacing_error(f.table, c.exact);
  });
  return c;
}

std::string num(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  io::OutputFile out(path.string());
  out.write(text);
  out.commit();
}

/// fig4-fig6: the curve, data points, both methods' samples, and a zoom on the crossing.
std::string samples_figure(const CubicSpline<2>& spline, const Comparison& c, const std::string& title) {
  io::Panel main = curve_plot(spline, title, 600, 340);
  const std::size_t mid = c.paper.size() / 2;
  char paper_label[96], exact_label[96];
  std::snprintf(exact_label, sizeof exact_label, "exact method (o): #%zu off the crossing by %.2g", mid + 1,
                norm(c.exact[mid].point));
  std::snprintf(paper_label, sizeof paper_label, "paper's method (+): #%zu off by %.3g", mid + 1,
                norm(c.paper[mid].point));
  main.axes.series.push_back(sample_series(c.exact, exact_label, io::Marker::circle, kExactColor, "sample exact"));
  main.axes.series.push_back(sample_series(c.paper, paper_label, io::Marker::plus, kPaperColor, "sample paper"));
  main.axes.legend_at = std::array<double, 2>{8, 372};
  // The zoom: a square around the crossing that holds both middle samples.
  const double reach = std::max({norm(c.paper[mid].point), norm(c.exact[mid].point), 1.0});
  const double half = std::ceil(1.6 * reach);
  io::Panel zoom;
  zoom.x = 300;
  zoom.y = 340;
  zoom.width = 296;
  zoom.height = 180;
  zoom.axes.title = "zoom at the crossing";
  zoom.axes.equal_aspect = true;
  zoom.axes.legend = false;
  zoom.axes.limits = std::array<double, 4>{-half, half, -half, half};
  zoom.axes.series = curve_series(spline);
  zoom.axes.series.push_back(sample_series(c.exact, "", io::Marker::circle, kExactColor, "zoom exact"));
  zoom.axes.series.push_back(sample_series(c.paper, "", io::Marker::plus, kPaperColor, "zoom paper"));
  return io::render_svg(figure_of({main, zoom}, 520));
}

std::string samples_csv(const Comparison& c) {
  std::string out = "k,paper_x,paper_y,paper_s,exact_x,exact_y,exact_s\n";
  for (std::size_t k = 0; k < c.paper.size(); ++k)
    out += std::to_string(k + 1) + "," + num(c.paper[k].point[0]) + "," + num(c.paper[k].point[1]) + "," +
           num(c.paper[k].s) + "," + num(c.exact[k].point[0]) + "," + num(c.exact[k].point[1]) + "," +
           num(c.exact[k].s) + "\n";
  return out;
}

std::string long_csv(const std::vector<io::Series>& series, const char* xname, const char* yname) {
  std::string out = std::string("series,") + xname + "," + yname + "\n";
  for (const io::Series& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) out += io::csv_field(s.label) + "," + num(s.x[i]) + "," + num(s.y[i]) + "\n";
  return out;
}

}  // namespace

std::string write_figures(const std::string& dir_name, double fps) {
  const std::filesystem::path dir(dir_name);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw Error(ErrorCode::io_error, dir_name + ": cannot create the directory");

  job::FitSpec fit;
  fit.extra = ExtraPoint::last;
  const job::Path path(io::parse_points_csv(figure8_csv, "figure8.csv"), fit);
  const Fitted2& fitted = fitted2(path);
  const CubicSpline<2>& spline = fitted.spline;
  const ArcLengthTable<2>& table = fitted.table;

  // Fig. 1: K (eq. 5) against arc length, the method-1 points on the polyline axis, |kappa|.
  {
    io::Series k, kappa, poly;
    k.label = "K (eq. 5), exact length";
    k.line = true;
    k.color = kExactColor;
    kappa.label = "|curvature|";
    kappa.line = true;
    kappa.dashed = true;
    kappa.color = "#2ca02c";
    poly.label = "K at method-1 points (polyline axis)";
    poly.marker = io::Marker::dot;
    poly.size = 1.6;
    poly.color = "#ff7f0e";
    const double L = table.path_length();
    for (int i = 0; i <= 1200; ++i) {
      const double s = L * i / 1200.0;
      const SegmentParam at = table.param_at(s);
      k.x.push_back(s);
      k.y.push_back(practical_curvature(spline, at));
      kappa.x.push_back(s);
      kappa.y.push_back(curvature(spline, at));
    }
    for (const auto& v : method1_polyline(spline, 9)) {
      poly.x.push_back(v.length);
      poly.y.push_back(practical_curvature(spline, v.at));
    }
    io::Panel p = titled_panel("Fig. 1: K against length along the spline", "length from P1", "K, |curvature|", 600, 330);
    p.axes.legend_at = std::array<double, 2>{40, 330};
    p.axes.legend_row = true;
    p.axes.series = {k, kappa, poly};
    write_text(dir / "fig1.svg", io::render_svg(figure_of({p}, 356)));
    write_text(dir / "fig1.csv", long_csv(p.axes.series, "length", "value"));
  }
  // Fig. 3: the spline and the data points.
  {
    io::Panel p = curve_plot(spline, "Fig. 3: natural cubic spline through the 20 data points", 600, 340);
    p.axes.legend_at = std::array<double, 2>{100, 344};
    p.axes.legend_row = true;
    write_text(dir / "fig3.svg", io::render_svg(figure_of({p}, 372)));
    write_text(dir / "fig3.csv", long_csv(p.axes.series, "x", "y"));
  }
  // Figs. 4-6.
  NumberColumn d{"|cos(pi i/21)|", {}, {}};
  for (int i = 1; i <= 42; ++i) d.values.push_back(std::fabs(std::cos(std::acos(-1.0) * i / 21.0)));
  const std::vector<Comparison> runs{
      compare(path, "fig4", "uniform", job::UniformRule{}, 41), compare(path, "fig5", "curvature", job::CurvatureRule{}, 41),
      compare(path, "fig6", "increments |cos(pi i/21)|", job::IncrementsRule{d, ""}, std::nullopt)};
  const char* titles[] = {"Fig. 4: 41 samples at constant speed", "Fig. 5: 41 samples by the curvature rule",
                          "Fig. 6: 43 samples with increments |cos(pi i/21)|"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    write_text(dir / (runs[i].name + ".svg"), samples_figure(spline, runs[i], titles[i]));
    write_text(dir / (runs[i].name + ".csv"), samples_csv(runs[i]));
  }
  // Spacing errors of fig. 4, log scale.
  {
    const Comparison& c = runs[0];
    const double step = table.path_length() / static_cast<double>(c.paper.size() - 1);
    io::Series paper, exact;
    paper.label = "paper's method";
    paper.line = true;
    paper.marker = io::Marker::plus;
    paper.color = kPaperColor;
    exact.label = "exact method";
    exact.line = true;
    exact.marker = io::Marker::circle;
    exact.size = 3;
    exact.color = kExactColor;
    for (std::size_t k = 1; k < c.paper.size(); ++k) {
      paper.x.push_back(static_cast<double>(k + 1));
      paper.y.push_back(std::fabs((c.paper[k].s - c.paper[k - 1].s) / step - 1.0));
      exact.x.push_back(static_cast<double>(k + 1));
      // Errors at rounding can be exactly 0: shown at 1e-17, the floor of the plot.
      exact.y.push_back(std::max(1e-17, std::fabs((c.exact[k].s - c.exact[k - 1].s) / step - 1.0)));
    }
    io::Panel p = titled_panel("Relative spacing error of the 41 samples of Fig. 4", "sample k (the step from k - 1)",
                               "|ds / (L/40) - 1|", 600, 330);
    p.axes.log_y = true;
    p.axes.legend_at = std::array<double, 2>{440, 120};
    p.axes.series = {paper, exact};
    write_text(dir / "errors.svg", io::render_svg(figure_of({p}, 330)));
    write_text(dir / "errors.csv", long_csv(p.axes.series, "k", "relative_error"));
  }
  // The other interpolants through the same points, and a Bézier path from SVG path data.
  {
    const std::vector<Vec2> p{{{0, 0}}, {{1, 3}}, {{2.2, 3.1}}, {{3, 0.5}}, {{5, 0}}, {{5.5, 2.5}}, {{7, 3}}};
    io::Panel panel = titled_panel("The interpolants through the same 7 points", "x", "y", 600, 360);
    panel.axes.equal_aspect = true;
    const auto add = [&](const CubicSpline<2>& c, const std::string& label, const std::string& color, bool dashed) {
      io::Series line = curve_series(c).front();
      line.label = label;
      line.color = color;
      line.dashed = dashed;
      panel.axes.series.push_back(line);
    };
    add(fit_cubic_spline<2>(p), "natural spline (the paper's)", "#555555", false);
    add(fit_catmull_rom<2>(p, 0.0), "Catmull-Rom, uniform", "#1f77b4", true);
    add(fit_catmull_rom<2>(p, 0.5), "Catmull-Rom, centripetal", "#2ca02c", false);
    add(fit_catmull_rom<2>(p, 1.0), "Catmull-Rom, chordal", "#ff7f0e", true);
    add(fit_kochanek_bartels<2>(p, std::vector<Tcb>(p.size(), Tcb{0.5, 0, 0}), 0.5), "Kochanek-Bartels, tension 0.5",
        "#9467bd", false);
    io::Series pts = data_series(fit_cubic_spline<2>(p));
    panel.axes.series.push_back(pts);
    panel.axes.limits = std::array<double, 4>{-0.3, 7.3, -3.4, 3.6};
    panel.axes.legend_at = std::array<double, 2>{70, 212};
    write_text(dir / "curves.svg", io::render_svg(figure_of({panel}, 360)));
    write_text(dir / "curves.csv", long_csv(panel.axes.series, "x", "y"));

    const std::string heart_path = "M 10 40 C 10 60, 40 60, 40 40 C 40 60, 70 60, 70 40 Q 70 20 40 0 Q 10 20 10 40 Z";
    job::InputSpec heart_input;
    heart_input.svg_path = heart_path;
    const job::Path heart_path_fit(io::read_input(heart_input), job::FitSpec{});
    const CubicSpline<2>& heart = fitted2(heart_path_fit).spline;
    job::SampleSpec uniform40;
    uniform40.count = 40;
    uniform40.threads = 1;
    job::SampleCollector<2> heart_samples;
    (void)job::run_sample(uniform40, heart_path_fit, heart_samples);
    const std::vector<Sample<2>>& samples = heart_samples.samples();
    io::Panel bp = curve_plot(heart, "40 samples at constant speed on an SVG path (C, Q, Z)", 600, 420, false);
    bp.axes.series.push_back(sample_series(samples, "exact method (o)", io::Marker::circle, kExactColor, "sample exact"));
    write_text(dir / "bezier.svg", io::render_svg(figure_of({bp}, 420)));
    io::Series sx = sample_series(samples, "samples", io::Marker::none, "", "");
    write_text(dir / "bezier.csv", long_csv({sx}, "x", "y"));
  }
  // The animation: constant speed against the curvature rule, side by side.
  write_text(dir / "anim.svg",
             animation_svg({{curve_panel(spline, runs[0].exact, "constant speed (41 samples)", 0, 0, 400, 250),
                             runs[0].exact},
                            {curve_panel(spline, runs[1].exact, "curvature rule (41 samples)", 400, 0, 400, 250),
                             runs[1].exact}},
                           800, 250, fps));

  // Summary table.
  std::string out = "rule                        method  M   max spacing err  RMS spacing err  middle sample to crossing\n";
  for (const Comparison& c : runs) {
    const std::size_t mid = c.paper.size() / 2;
    char line[200];
    std::snprintf(line, sizeof line, "%-27s %-7s %-3zu %-16.4g %-16.4g #%zu: %.4g\n", c.rule.c_str(), "paper",
                  c.paper.size(), c.accuracy.max_rel_spacing_error, c.accuracy.rms_rel_spacing_error, mid + 1,
                  norm(c.paper[mid].point));
    out += line;
    std::snprintf(line, sizeof line, "%-27s %-7s %-3zu %-16.4g %-16.4g #%zu: %.4g\n", c.rule.c_str(), "exact",
                  c.exact.size(), c.exact_max_error, c.exact_rms_error, mid + 1, norm(c.exact[mid].point));
    out += line;
  }
  return out;
}

}  // namespace splinepace::cli
