// `cecbs bound SCENARIO [--yaml]`: the lower bound of highlevel/lower_bound.hpp,
// per agent and summed. Exit status: 0 computed (also when an agent is
// unreachable: its bound is inf), 2 unreadable or unusable input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/scenario_io.hpp"
#include "cecbs/highlevel/lower_bound.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/user_error.hpp"
#include "scenario_output.hpp"

namespace cecbs::tools {

namespace {

struct BoundOptions {
  std::string scenario;
  bool yaml = false;
};

// A double-quoted YAML string (names may be any scalar the scenario allowed).
std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void print_yaml(const Scenario& s, const LowerBound& b) {
  const bool all =
      std::all_of(b.agents.begin(), b.agents.end(), [](const AgentBound& a) { return a.reachable; });
  std::cout << "lower_bound: " << shortest_number(b.sum, true) << "\n"
            << "all_reachable: " << (all ? "true" : "false") << "\n"
            << "agents:\n";
  for (std::size_t i = 0; i < b.agents.size(); ++i)
    std::cout << "  - {name: " << yaml_quoted(s.agents[i].name)
              << ", lower_bound: " << shortest_number(b.agents[i].length, true)
              << ", reachable: " << (b.agents[i].reachable ? "true" : "false") << "}\n";
}

std::string fixed3(double v) {
  if (!std::isfinite(v)) return shortest_number(v);
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << v;
  return out.str();
}

void print_table(const Scenario& s, const LowerBound& b) {
  std::size_t width = 5;  // "agent"
  for (const Agent& a : s.agents) width = std::max(width, a.name.size());
  auto row = [&](const std::string& name, const std::string& value) {
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << name << value << "\n";
  };
  row("agent", "lower bound");
  for (std::size_t i = 0; i < b.agents.size(); ++i)
    row(s.agents[i].name, fixed3(b.agents[i].length) + (b.agents[i].reachable ? "" : "  (unreachable)"));
  row("sum", fixed3(b.sum));
}

int run_bound(const BoundOptions& opt) {
  try {
    const Scenario scenario = load_scenario(opt.scenario);
    const LowerBound bound = lower_bound(scenario);
    if (opt.yaml)
      print_yaml(scenario, bound);
    else
      print_table(scenario, bound);
  } catch (const std::exception& e) {  // InputError, or a map the bound cannot use
    std::cerr << "error: " << user_error_message(e, opt.scenario, "bounding") << '\n';
    return 2;
  }
  return 0;
}

}  // namespace

Command add_bound_command(CLI::App& app) {
  auto opt = std::make_shared<BoundOptions>();
  CLI::App* sub = app.add_subcommand(
      "bound", "Lower bound on the sum of costs: each agent's exact shortest path, other agents ignored");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_flag("--yaml", opt->yaml, "Print YAML (lower_bound, all_reachable, agents) instead of a table");
  return [sub, opt]() -> int { return sub->parsed() ? run_bound(*opt) : -1; };
}

}  // namespace cecbs::tools
