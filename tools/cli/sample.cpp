// options -> spec -> run -> writer: what a run does is the job layer's (splinepace::job).
#include "sample.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include <unistd.h>

#include "frames_plot.hpp"
#include "plots.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/job/many.hpp"
#include "splinepace/job/run.hpp"

namespace splinepace::cli {
namespace {

/// Most samples a plot (--svg, --animate) takes: beyond this an SVG is too big to be useful.
constexpr std::size_t max_plot_samples = 100000;

/// Passes the samples on and keeps a copy for the plots.
class PlotSink final : public job::SampleSink {
 public:
  explicit PlotSink(job::SampleSink& next) : next_(next) {}
  void start(const job::SampleLayout& layout) override {
    next_.start(layout);
    kept_.start(layout);
  }
  void prepare(const job::SampleChunk& c, unsigned part) override { next_.prepare(c, part); }
  void consume(const job::SampleChunk& c) override {
    next_.consume(c);
    if (c[job::Column::z]) kept3_.consume(c);
    else kept_.consume(c);
    if (const double* w = c[job::Column::qw])
      for (std::size_t i = 0; i < c.size; ++i)
        quaternions_.push_back({w[i], c[job::Column::qx][i], c[job::Column::qy][i], c[job::Column::qz][i]});
    if (const double *v = c[job::Column::speed], *lim = c[job::Column::v_limit]; v && lim) {
      trace_.speed.insert(trace_.speed.end(), v, v + c.size);
      trace_.limit.insert(trace_.limit.end(), lim, lim + c.size);
    }
  }
  const std::vector<Sample<2>>& samples() const { return kept_.samples(); }
  const std::vector<Sample<3>>& samples3() const { return kept3_.samples(); }
  const std::vector<Quaternion>& quaternions() const { return quaternions_; }
  const SpeedTrace& trace() const { return trace_; }

 private:
  job::SampleSink& next_;
  job::SampleCollector<2> kept_;
  job::SampleCollector<3> kept3_;
  std::vector<Quaternion> quaternions_;
  SpeedTrace trace_;
};

/// v turned by the unit quaternion q.
Vec3 rotated(const Quaternion& q, const Vec3& v) {
  const Vec3 u{{q.x, q.y, q.z}};
  return v + cross(u, cross(u, v) + v * q.w) * 2.0;
}

/// Passes the samples on and, on a terminal, shows how far a long run is: one line on stderr,
/// rewritten at most four times a second from the first second on, erased at the end. Never in
/// a pipe, a file or CI (stderr is then not a terminal).
class ProgressSink final : public job::SampleSink {
 public:
  explicit ProgressSink(job::SampleSink& next) : next_(next), shown_(isatty(STDERR_FILENO) == 1) {}
  ~ProgressSink() override { clear(); }
  void start(const job::SampleLayout& layout) override { next_.start(layout); }
  bool wants_samples() const override { return next_.wants_samples(); }
  void prepare(const job::SampleChunk& c, unsigned part) override { next_.prepare(c, part); }
  void consume(const job::SampleChunk& c) override { next_.consume(c); }
  void progress(std::size_t done, std::size_t total, const char* unit) override {
    next_.progress(done, total, unit);
    if (!shown_ || done >= total) return;
    const auto now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    std::fprintf(stderr, "\rsplinepace: %zu of %zu %s (%.0f %%)", done, total, unit,
                 100.0 * static_cast<double>(done) / static_cast<double>(total));
    std::fflush(stderr);
    written_ = true;
  }
  void clear() {
    if (written_) std::fprintf(stderr, "\r\033[K");
    written_ = false;
  }

 private:
  job::SampleSink& next_;
  const bool shown_;
  bool written_ = false;
  const Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

/// Where a run's samples go: the --out file (CSV, JSON or .npy, written completely or not at
/// all) or, with --summary-only, nowhere; finish() ends the file and commits it, or prints the
/// summary, after the warnings.
class RunOutput {
 public:
  RunOutput(const OutputArgs& a, io::OutputFormat format, const PathSet* paths = nullptr) {
    if (a.summary_only) return;
    out_.emplace(a.out);
    file_.emplace(*out_, format, paths);
  }
  job::SampleSink& sink() { return file_ ? static_cast<job::SampleSink&>(*file_) : discard_; }
  void finish(nlohmann::json& summary, double t_read) {
    summary["timings_ms"]["read"] = t_read;
    for (const std::string& w : job::warnings(summary)) std::cerr << "splinepace: warning: " << w << "\n";
    if (file_) {
      file_->finish(summary);
      out_->commit();
    } else {
      std::cout << summary.dump(2) << "\n";
    }
  }

 private:
  std::optional<io::OutputFile> out_;
  std::optional<io::SampleFileSink> file_;
  job::DiscardingSink discard_;
};

/// Many paths (--group-by, NDJSON): the job layer's run_many; no plots.
int run_many_paths(const job::SampleSpec& spec, const OutputArgs& a, io::OutputFormat format,
                   Clock::time_point t_start) {
  if (!a.svg.empty() || !a.animate.empty()) usage_error("--svg and --animate plot one path; this input has many");
  if (!a.summary_only) refuse_overwriting_input(spec.input.in, a.out);
  const PathSet paths = io::read_many(spec.input);
  const double t_read = ms_since(t_start);
  RunOutput output(a, format, &paths);
  ProgressSink sink(output.sink());
  nlohmann::json summary = job::run_many(spec, paths, sink);
  sink.clear();
  output.finish(summary, t_read);
  return 0;
}

void write_plots(const OutputArgs& a, const job::SampleSpec& spec, const job::Path& path, const PlotSink& plot,
                 const nlohmann::json& summary) {
  const double fps = summary["time"].is_null() ? 24.0 : summary["time"]["fps"].get<double>();
  path.visit([&](const auto& f) {
    if constexpr (std::decay_t<decltype(f.spline)>::dimension == 3) {
      // The frames from the quaternions: the local axes taken to the tangent and the up.
      Plot3 p{plot.samples3(), {}};
      for (const Quaternion& q : plot.quaternions()) {
        const Vec3 t = rotated(q, spec.frame.forward_axis), u = rotated(q, spec.frame.up_axis);
        p.frames.push_back({t, u, cross(t, u)});
      }
      const std::string title = std::to_string(p.samples.size()) + " samples, rule " + job::rule_name(spec.rule) +
                                (spec.frame.mode ? ", frames " + summary["frame"]["mode"].get<std::string>() : "");
      for (const auto& [file, animated] : {std::pair{a.svg, false}, std::pair{a.animate, true}}) {
        if (file.empty()) continue;
        io::OutputFile out(file);
        out.write(frames_plot_svg(f.spline, p, title, animated ? std::optional<double>(fps) : std::nullopt));
        out.commit();
      }
    } else {
      const std::vector<Sample<2>>& samples = plot.samples();
      const std::string title = std::to_string(samples.size()) + " samples, rule " + job::rule_name(spec.rule) +
                                ", method " + job::method_name(spec.method.method);
      if (!a.svg.empty()) {
        io::OutputFile out(a.svg);
        out.write(run_plot_svg(f.spline, samples, title, plot.trace()));
        out.commit();
      }
      if (!a.animate.empty()) {
        io::OutputFile out(a.animate);
        out.write(animation_svg({{curve_panel(f.spline, samples, title, 0, 0, 600, 340), samples}}, 600, 340, fps));
        out.commit();
      }
    }
  });
}

}  // namespace

void add_output_options(CLI::App& cmd, OutputArgs& a) {
  const char* group = job::group_output;
  cmd.add_option("--out", a.out, "output FILE.csv, FILE.json, FILE.npy (NumPy) or - for stdout (default)")->group(group);
  cmd.add_option("--format", a.format, "csv, json or npy (default: from the --out extension, else csv)")->group(group);
  cmd.add_flag("--summary-only", a.summary_only, "do all the work, print only the JSON summary")->group(group);
  cmd.add_option("--svg", a.svg,
                 "also plot the run (2D): the curve, data points, samples coloured by speed, a speed panel")
      ->group(group);
  cmd.add_option("--animate", a.animate,
                 "also write an animated SVG (SMIL): a marker moving through the samples, one per frame at --fps "
                 "(default 24)")
      ->group(group);
}

int run_sample(const job::OptionList& options, const OutputArgs& a) {
  const auto t_start = Clock::now();
  const job::SampleSpec spec = job::parse_sample_options(options, io::file_readers());
  if (a.summary_only && (a.out != "-" || !a.format.empty()))
    usage_error("--summary-only prints the summary on stdout: it takes no --out or --format");
  const io::OutputFormat format = output_format(a.out, a.format);
  if (job::many_paths(spec.input)) return run_many_paths(spec, a, format, t_start);
  const PointData data = io::read_input(spec.input);
  job::validate(spec);
  const bool plots = !a.svg.empty() || !a.animate.empty();
  if (plots) {
    if (data.dimension != 2 && spec.frame.mode && !spec.columns.empty())
      usage_error("--svg and --animate draw a 3D run's frames from its quaternions: leave out --columns");
    for (const std::string& f : {a.svg, a.animate})
      if (!f.empty() && (f == a.out || io::same_file(f, a.out))) usage_error(f + " is also the --out file");
  }
  if (!a.summary_only) refuse_overwriting_input(spec.input.in, a.out);
  for (const std::string& f : {a.svg, a.animate})
    if (!f.empty()) refuse_overwriting_input(spec.input.in, f);
  const double t_read = ms_since(t_start);

  const job::Path path(data, spec.fit, spec.threads);
  if (plots) {
    const std::size_t count = job::sample_count(spec, path);
    if (count > max_plot_samples)
      usage_error("--svg and --animate plot at most " + std::to_string(max_plot_samples) + " samples; this run has " +
                  std::to_string(count));
  }
  RunOutput output(a, format);
  ProgressSink sink(output.sink());
  PlotSink plot(sink);
  nlohmann::json summary = job::run_sample(spec, path, plots ? static_cast<job::SampleSink&>(plot) : sink);
  sink.clear();
  output.finish(summary, t_read);
  if (plots) write_plots(a, spec, path, plot, summary);
  return 0;
}

}  // namespace splinepace::cli
