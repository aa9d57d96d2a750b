// The subcommands of `splinepace`: their options (registered on a CLI11 app) and their runs.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>
#include <string>

namespace splinepace::cli {

/// Options that choose and fit the spline, shared by every subcommand that reads data.
struct SplineArgs {
  std::string in;
  std::string param = "chord";
  std::string end = "natural";
  std::string extra = "none";
  std::string start_tangent;
  std::string end_tangent;
  std::string curve = "natural";  // natural | catmull-rom | kochanek-bartels | bezier
  double alpha = 0.5;             // Catmull–Rom and Kochanek–Bartels knot exponent
  std::string svg_path;           // SVG path data (implies bezier)
  std::string path_id;            // the path of an SVG file
  std::optional<std::size_t> subpath;
};

struct SampleArgs {
  std::string out = "-";
  std::string format;
  std::string rule = "uniform";
  std::string count;
  std::string method = "exact";
  double tolerance = 1e-6;  // fast: bound on |s - L| relative to the ideal step
  unsigned threads = 0;     // exact: workers (0: one per core)
  bool summary_only = false;
  // Rule parameters.
  std::string increments;       // increments: d_1..d_{M-1}, one per line
  std::string increments_expr;  // increments: d_i as an expression in i
  std::string positions;        // positions: u_1..u_M, one per line
  std::optional<double> v0, v1; // accel
  std::string ease;             // ease: a CSS easing function
  std::string speed_expr;       // speed: v as an expression
  std::string features;         // speed: a CSV of features along the path
  std::string curv_measure;     // curvature: length (default) | dt
  std::string measure;          // curvature: K (default) | kappa
  std::optional<double> floor;  // curvature: density m / mean(m) + floor
  std::string axis;             // curvature: polyline | exact (default per method)
  // Time axis and loops.
  std::optional<double> duration, fps;
  std::optional<std::size_t> laps;
  // Plots of the run (2D).
  std::string svg;
  std::string animate;
  // The paper's method (paper-notes.md §5).
  std::size_t m1 = 9;
  std::string length = "poly";
  std::string carry = "euclid";
  std::string correction = "param";
  std::string grad = "implicit";
};

struct MeasureArgs {
  std::string out = "-";
  std::size_t m1 = 9;
};

struct FiguresArgs {
  std::string out;
  double fps = 10;
};

struct ImplicitArgs {
  std::string out = "-";
  bool local = false;
};

class Commands {
 public:
  explicit Commands(CLI::App& app);
  /// Runs the subcommand that was parsed; returns the exit status.
  /// @throws splinepace::Error for bad input (the caller prints it).
  int run();

 private:
  CLI::App* sample_ = nullptr;
  CLI::App* measure_ = nullptr;
  CLI::App* implicit_ = nullptr;
  CLI::App* figures_ = nullptr;
  CLI::App* demo_ = nullptr;
  FiguresArgs figures_args_;
  SplineArgs spline_;
  SampleArgs sample_args_;
  MeasureArgs measure_args_;
  ImplicitArgs implicit_args_;
};

}  // namespace splinepace::cli
