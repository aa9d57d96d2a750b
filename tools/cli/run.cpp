// One run of the `splinepace` command line: parse arguments -> read input -> core -> write
// output. The command (main.cpp) and the web page (web/src) both call it.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "run.hpp"
#include "splinepace/error.hpp"
#include "splinepace/version.hpp"

namespace {

/// CLI11 reads "--end-tangent -1,0" as two options; join such values to the option
/// ("--end-tangent=-1,0") first, so negative vectors parse with or without '='.
std::vector<std::string> join_negative_values(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool takes_vector = a == "--start-tangent" || a == "--end-tangent";
    if (takes_vector && i + 1 < args.size() && args[i + 1].size() > 1 && args[i + 1][0] == '-' &&
        (std::isdigit(static_cast<unsigned char>(args[i + 1][1])) || args[i + 1][1] == '.')) {
      out.push_back(a + "=" + args[i + 1]);
      ++i;
    } else {
      out.push_back(a);
    }
  }
  return out;
}

}  // namespace

int splinepace::cli::run_command_line(const std::vector<std::string>& arguments) {
  CLI::App app{"splinepace: place sample points on cubic spline curves so that their spacing follows a rule",
               "splinepace"};
  app.set_version_flag("--version", std::string("splinepace ") + splinepace::version_string);
  app.require_subcommand(1);
  splinepace::cli::Commands commands(app);

  std::vector<std::string> args = join_negative_values(arguments);
  if (!args.empty() && !args[0].empty() && args[0][0] != '-') {
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->check_name(args[0]);
    if (!known) {
      std::cerr << "splinepace: error: unknown subcommand '" << args[0]
                << "'; expected sample, measure, implicit, figures or demo (see --help)\n";
      return 2;
    }
  }
  std::reverse(args.begin(), args.end());  // CLI11 consumes a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "splinepace: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    return commands.run();
  } catch (const splinepace::Error& e) {
    std::cerr << "splinepace: error: " << e.what() << "\n";
    return e.code() == splinepace::ErrorCode::invalid_argument ? 2 : 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "splinepace: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "splinepace: error: " << e.what() << "\n";
    return 1;
  }
}
