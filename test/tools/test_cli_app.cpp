// The program's command set (cli_app.cpp): a mistyped command gets the nearest
// name, --help of solve and batch shows the defaults, batch has --seeds only,
// and the version comes from the build.
#include <catch2/catch.hpp>

#include <CLI/CLI.hpp>
#include <regex>
#include <string>

#include "../support/cecbs_run.hpp"
#include "cecbs/tools/commands.hpp"

using namespace cecbs;

TEST_CASE("cli: a misspelt command gets 'did you mean', an unknown one the list", "[cli]") {
  CLI::App app{"cecbs"};
  const auto commands = tools::add_all_commands(app);
  CHECK(commands.size() == 8);
  CHECK(tools::unknown_command_message(app, "slove") == "unknown command 'slove' (did you mean 'solve'?)");
  CHECK(tools::unknown_command_message(app, "valdiate") ==
        "unknown command 'valdiate' (did you mean 'validate'?)");
  CHECK(tools::unknown_command_message(app, "frobnicate") ==
        "unknown command 'frobnicate' (commands: solve, batch, validate, render, bound, generate, import, "
        "settings)");
  CHECK_FALSE(tools::unknown_command_message(app, "solve").has_value());
  CHECK_FALSE(tools::unknown_command_message(app, "--help").has_value());
  const test::CommandRun r = test::cecbs_run("imprt map.xml");
  CHECK(r.status == 2);
  CHECK(r.err == "error: unknown command 'imprt' (did you mean 'import'?)\n");
}

TEST_CASE("cli: solve and batch --help show the defaults; batch seeds with --seeds only", "[cli]") {
  CLI::App app{"cecbs"};
  const auto commands = tools::add_all_commands(app);
  const std::string solve = app.get_subcommand("solve")->help();
  CHECK(solve.find("RRT* node budget (overrides planner.eta_max) [default: 5000]") != std::string::npos);
  CHECK(solve.find("[default: allowed]") != std::string::npos);
  CHECK(solve.find("[default: cecbs]") != std::string::npos);
  CHECK(solve.find("Random seed (overrides planner.seed) [default: 1]") != std::string::npos);
  CLI::App* batch = app.get_subcommand("batch");
  const std::string batch_help = batch->help();
  CHECK(batch_help.find("[default: 60]") != std::string::npos);  // the time limit
  CHECK(batch_help.find("batch_out") != std::string::npos);      // -o's default
  CHECK(batch->get_option_no_throw("--seeds") != nullptr);
  CHECK(batch->get_option_no_throw("--seed") == nullptr);
  CHECK(batch->get_option_no_throw("--threads") == nullptr);  // one thread per run
  test::CommandRun r = test::cecbs_run("batch x.yaml --seed 3");
  CHECK(r.status == 2);
  CHECK(r.err == "error: unknown option '--seed' for batch (did you mean '--seeds'?)\n");
  r = test::cecbs_run("batch x.yaml --seed=3");
  CHECK(r.err == "error: unknown option '--seed' for batch (did you mean '--seeds'?)\n");
  r = test::cecbs_run("solve x.yaml --eta-mx 3");
  CHECK(r.status == 2);
  CHECK(r.err == "error: unknown option '--eta-mx' for solve (did you mean '--eta-max'?)\n");
  r = test::cecbs_run("render x.yaml --frobnicate");
  CHECK(r.status == 2);
  CHECK(r.err == "error: unknown option '--frobnicate' for render (cecbs render --help lists them)\n");
}

TEST_CASE("cli: the version is the project's", "[cli]") {
  CHECK(std::regex_match(std::string(tools::version()), std::regex("[0-9]+\\.[0-9]+(\\.[0-9]+)?")));
}
