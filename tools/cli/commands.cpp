#include "commands.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "common.hpp"
#include "figures.hpp"
#include "sample.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/splinepace.hpp"

namespace splinepace::cli {
namespace {

template <int D>
int run_measure(const io::PointData& data, const SplineArgs& sa, const MeasureArgs& a) {
  refuse_overwriting_input(sa.in, a.out);
  const CubicSpline<D> spline = fit_from<D>(data, sa);
  const ArcLengthTable<D> table(spline);
  nlohmann::json j = spline_summary(data, sa, spline);
  j["length"] = table.path_length();
  j["m1"] = a.m1;
  j["polyline_length"] = method1_length(spline, a.m1);
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    nlohmann::json s{{"segment", i + 1}, {"t_length", spline.segments()[i].h}, {"length", table.segment_length(i)}};
    if (i >= spline.path_segment_count()) s["runout"] = true;
    segs.push_back(std::move(s));
  }
  j["segments"] = std::move(segs);
  write_json(a.out, j);
  return 0;
}

int run_implicit(const io::PointData& data, const SplineArgs& sa, const ImplicitArgs& a) {
  refuse_overwriting_input(sa.in, a.out);
  require_planar(data, "the implicit form of [HN] eq. (2)");
  const CubicSpline<2> spline = fit_from<2>(data, sa);
  static constexpr const char* names[] = {"A", "B", "C", "D", "E", "F", "G", "H", "I", "J"};
  nlohmann::json segs = nlohmann::json::array();
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    const Segment<2>& seg = spline.segments()[i];
    const ImplicitCubic f = a.local ? implicitize_local(seg) : implicitize(seg);
    nlohmann::json j{{"segment", i + 1},
                     {"t_length", seg.h},
                     {"a", {seg.a[0][0], seg.a[1][0], seg.a[2][0], seg.a[3][0]}},
                     {"b", {seg.a[0][1], seg.a[1][1], seg.a[2][1], seg.a[3][1]}}};
    for (std::size_t k = 0; k < 10; ++k) j[names[k]] = f.coeff[k];
    if (a.local) j["origin"] = {f.origin[0], f.origin[1]};
    if (i >= spline.path_segment_count()) j["runout"] = true;
    segs.push_back(std::move(j));
  }
  write_json(a.out, {{"form", a.local ? "local" : "global"}, {"segments", std::move(segs)}});
  return 0;
}

}  // namespace

Commands::Commands(CLI::App& app) {
  sample_ = app.add_subcommand("sample", "place samples on the spline by a rule");
  add_spline_options(*sample_, spline_);
  add_sample_options(*sample_, sample_args_);

  measure_ = app.add_subcommand("measure", "print the spline's exact and polyline lengths as JSON");
  add_spline_options(*measure_, spline_);
  measure_->add_option("--m1", measure_args_.m1, "sample method 1 density: points per segment (default 9)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  measure_->add_option("--out", measure_args_.out, "output JSON file or - for stdout (default)");

  implicit_ = app.add_subcommand("implicit", "print each segment's coefficients and the implicit form A..J of "
                                             "[HN] eq. (2) as JSON (2D only)");
  add_spline_options(*implicit_, spline_);
  implicit_->add_flag("--local", implicit_args_.local,
                      "segment start moved to the origin: F is then evaluated at (x - a0, y - b0)");
  implicit_->add_option("--out", implicit_args_.out, "output JSON file or - for stdout (default)");

  figures_ = app.add_subcommand("figures", "write the paper's figures (SVG and CSV) from the bundled figure-eight");
  figures_->add_option("--out", figures_args_.out, "output directory (created if missing)")->required();
  figures_->add_option("--fps", figures_args_.fps, "frame rate of anim.svg (default 10)")->check(CLI::Range(0.1, 1000.0));
  demo_ = app.add_subcommand("demo", "the figures, the animation and a summary table of the paper's example");
  demo_->add_option("--out", figures_args_.out, "output directory (default ./splinepace-demo)");
  demo_->add_option("--fps", figures_args_.fps, "frame rate of anim.svg (default 10)")->check(CLI::Range(0.1, 1000.0));
}

int Commands::run() {
  if (figures_->parsed() || demo_->parsed()) {
    const std::string dir = figures_args_.out.empty() ? "splinepace-demo" : figures_args_.out;
    const std::string table = write_figures(dir, figures_args_.fps);
    if (demo_->parsed()) {
      std::cout << "splinepace demo: the paper's figure-eight (19 points + the additional 20th), --extra last\n"
                << "figures written to " << dir << ": fig1 fig3 fig4 fig5 fig6 errors (.svg + .csv), anim.svg\n\n"
                << table;
    }
    return 0;
  }
  const auto t_start = Clock::now();
  const io::PointData data = read_input(spline_);
  const bool three = data.dimension == 3;
  if (sample_->parsed()) return run_sample(data, spline_, sample_args_, t_start);
  if (measure_->parsed())
    return three ? run_measure<3>(data, spline_, measure_args_) : run_measure<2>(data, spline_, measure_args_);
  if (implicit_->parsed()) return run_implicit(data, spline_, implicit_args_);
  return 2;
}

}  // namespace splinepace::cli
