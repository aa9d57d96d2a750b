// The `splinepace` command: parse arguments -> read input -> core -> write output.
// The only code in the project that prints or exits. Exit status: 0 success, 1 bad input
// or a failed computation, 2 bad usage.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "splinepace/error.hpp"
#include "splinepace/version.hpp"

namespace {

/// CLI11 reads "--end-tangent -1,0" as two options; join such values to the option
/// ("--end-tangent=-1,0") first, so negative vectors parse with or without '='.
std::vector<std::string> join_negative_values(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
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

int main(int argc, char** argv) {
  CLI::App app{"splinepace: place sample points on cubic spline curves so that their spacing follows a rule"};
  app.set_version_flag("--version", std::string("splinepace ") + splinepace::version_string);
  app.require_subcommand(1);
  splinepace::cli::Commands commands(app);

  std::vector<std::string> args = join_negative_values(argc, argv);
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
