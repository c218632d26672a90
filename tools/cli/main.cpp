// The `cecbs` command-line program. Exit status: 0 success (solved / valid),
// 1 a well-formed outcome that is not success (not solved / not valid),
// 2 invalid input or usage.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <vector>

#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/user_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cecbs: multi-agent path finding in continuous environments (CE-CBS)"};
  app.require_subcommand(1);
  std::vector<cecbs::tools::Command> commands;
  commands.push_back(cecbs::tools::add_solve_command(app));
  commands.push_back(cecbs::tools::add_batch_command(app));
  commands.push_back(cecbs::tools::add_validate_command(app));
  commands.push_back(cecbs::tools::add_render_command(app));
  commands.push_back(cecbs::tools::add_bound_command(app));
  commands.push_back(cecbs::tools::add_generate_command(app));
  commands.push_back(cecbs::tools::add_import_command(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  try {
    for (auto& command : commands) {
      const int rc = command();
      if (rc >= 0) return rc;
    }
  } catch (const std::exception& e) {  // the commands name their inputs; this names what is left
    std::cerr << "error: " << cecbs::tools::user_error_message(e, "", "working") << '\n';
    return 2;
  }
  return 2;
}
