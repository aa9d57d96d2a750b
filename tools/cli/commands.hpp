// The subcommands of `splinepace`: their options (registered on a CLI11 app, the job layer's
// table for the run's own options) and their runs.
#pragma once

#include <CLI/CLI.hpp>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "splinepace/job/options.hpp"

namespace splinepace::cli {

/// The job layer's options of one subcommand, registered as text; given() hands the ones on
/// the command line to the job layer, which parses and checks them.
class JobOptions {
 public:
  void add(CLI::App& cmd, const std::vector<job::OptionInfo>& table);
  job::OptionList given() const;

 private:
  std::vector<std::pair<std::string, CLI::Option*>> options_;
  std::deque<std::string> values_;  // stable addresses for CLI11
};

/// The command's own output options of `sample`.
struct OutputArgs {
  std::string out = "-";
  std::string format;
  bool summary_only = false;
  std::string svg;
  std::string animate;
};

struct FiguresArgs {
  std::string out;
  double fps = 10;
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
  JobOptions sample_options_, measure_options_, implicit_options_;
  OutputArgs output_;
  std::string measure_out_ = "-", implicit_out_ = "-";
  FiguresArgs figures_args_;
};

}  // namespace splinepace::cli
