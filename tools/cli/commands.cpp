#include "commands.hpp"

#include <iostream>

#include "common.hpp"
#include "figures.hpp"
#include "sample.hpp"
#include "splinepace/io/input.hpp"
#include "splinepace/job/reports.hpp"

namespace splinepace::cli {

void JobOptions::add(CLI::App& cmd, const std::vector<job::OptionInfo>& table) {
  for (const job::OptionInfo& o : table) {
    std::string& value = values_.emplace_back();
    const std::string name = std::string("--") + o.name;
    CLI::Option* opt = *o.value ? cmd.add_option(name, value, o.help)->type_name(o.value)
                                : cmd.add_flag(name, o.help);
    opt->group(o.group);
    options_.emplace_back(o.name, opt);
  }
}

job::OptionList JobOptions::given() const {
  job::OptionList out;
  for (std::size_t i = 0; i < options_.size(); ++i) {
    const CLI::Option* opt = options_[i].second;
    if (opt->count() == 0) continue;
    out.emplace_back(options_[i].first, opt->get_expected() == 0 ? std::string("true") : values_[i]);
  }
  return out;
}

namespace {

/// measure and implicit: the job layer's report of the curve, as JSON.
template <class Parse, class Report>
int write_report(const JobOptions& options, const std::string& out, Parse parse, Report report) {
  const auto spec = parse(options.given());
  const PointData data = io::read_input(spec.input);
  refuse_overwriting_input(spec.input.in, out);
  write_json(out, report(spec, data));
  return 0;
}

}  // namespace

Commands::Commands(CLI::App& app) {
  sample_ = app.add_subcommand("sample", "place samples on the spline by a rule");
  sample_options_.add(*sample_, job::sample_options());
  add_output_options(*sample_, output_);

  measure_ = app.add_subcommand("measure", "print the spline's exact and polyline lengths as JSON");
  measure_options_.add(*measure_, job::measure_options());
  measure_->add_option("--out", measure_out_, "output JSON file or - for stdout (default)")->group(job::group_output);

  implicit_ = app.add_subcommand("implicit", "print each segment's coefficients and the implicit form A..J of "
                                             "[HN] eq. (2) as JSON (2D only)");
  implicit_options_.add(*implicit_, job::implicit_options());
  implicit_->add_option("--out", implicit_out_, "output JSON file or - for stdout (default)")->group(job::group_output);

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
                << "figures written to " << dir
                << ": fig1 fig3 fig4 fig5 fig6 errors curves bezier (.svg + .csv), anim.svg\n\n"
                << table;
    }
    return 0;
  }
  if (sample_->parsed()) return run_sample(sample_options_.given(), output_);
  if (measure_->parsed()) return write_report(measure_options_, measure_out_, job::parse_measure_options, job::measure_report);
  if (implicit_->parsed())
    return write_report(implicit_options_, implicit_out_, job::parse_implicit_options, job::implicit_report);
  return 2;
}

}  // namespace splinepace::cli
