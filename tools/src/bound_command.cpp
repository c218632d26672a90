// `cecbs bound SCENARIO [--yaml]`: the lower bound of free_space/lower_bound.hpp,
// per agent and summed, on the objective the scenario's planner block solves
// for (flowtime with waits, the sum of lengths without), the other beside it. Exit status: 0 computed (also
// when an agent is unreachable: its bound is inf), 2 unreadable or unusable input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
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

// The bound in the terms of the objective a solve of this scenario minimises
// (its planner block's `waiting`: flowtime when waits are allowed, the sum of
// lengths when they are not), with the other one beside it.
struct Bounds {
  Objective objective = Objective::Flowtime;
  std::vector<double> times;  // per agent: its earliest arrival
  double flowtime = 0.0;
  double sum_of_lengths = 0.0;
  double in_force() const { return objective == Objective::Flowtime ? flowtime : sum_of_lengths; }
};

Bounds bounds_of(const Scenario& s, const LowerBound& b, Objective objective) {
  Bounds out;
  out.objective = objective;
  for (std::size_t i = 0; i < b.agents.size(); ++i)
    out.times.push_back(agent_objective_bound(s, b, i, Objective::Flowtime));
  out.flowtime = objective_bound(s, b, Objective::Flowtime);
  out.sum_of_lengths = objective_bound(s, b, Objective::SumOfLengths);
  return out;
}

const char* objective_name(Objective o) {
  return o == Objective::Flowtime ? "flowtime" : "sum_of_lengths";
}

void print_yaml(const Scenario& s, const LowerBound& b, const Bounds& in) {
  const bool all =
      std::all_of(b.agents.begin(), b.agents.end(), [](const AgentBound& a) { return a.reachable; });
  auto n = [](double v) { return shortest_number(v, NonFinite::Yaml); };
  std::cout << "objective: " << objective_name(in.objective) << "\n"
            << "lower_bound: " << n(in.in_force()) << "\n"
            << "flowtime: " << n(in.flowtime) << "\n"
            << "sum_of_lengths: " << n(in.sum_of_lengths) << "\n"
            << "all_reachable: " << (all ? "true" : "false") << "\n"
            << "agents:\n";
  for (std::size_t i = 0; i < b.agents.size(); ++i) {
    const double own = in.objective == Objective::Flowtime ? in.times[i] : b.agents[i].length;
    std::cout << "  - {name: " << yaml_quoted(s.agents[i].name) << ", lower_bound: " << n(own)
              << ", arrival_time: " << n(in.times[i]) << ", length: " << n(b.agents[i].length)
              << ", reachable: " << (b.agents[i].reachable ? "true" : "false") << "}\n";
  }
}

std::string fixed3(double v) {
  if (!std::isfinite(v)) return shortest_number(v);
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << v;
  return out.str();
}

// The objective's column first, the other beside it.
void print_table(const Scenario& s, const LowerBound& b, const Bounds& in) {
  const bool by_time = in.objective == Objective::Flowtime;
  std::cout << (by_time ? "objective: flowtime, the sum of arrival times (waiting: allowed); "
                          "beside it the sum of lengths (waiting: never)\n"
                        : "objective: sum_of_lengths, the sum of path lengths (waiting: never); "
                          "beside it the sum of arrival times (waiting: allowed)\n");
  std::size_t width = 5;  // "agent"
  for (const Agent& a : s.agents) width = std::max(width, a.name.size());
  const std::string first = by_time ? "arrival time" : "length", second = by_time ? "length" : "arrival time";
  std::vector<std::string> firsts, seconds;
  for (std::size_t i = 0; i < b.agents.size(); ++i) {
    firsts.push_back(fixed3(by_time ? in.times[i] : b.agents[i].length));
    seconds.push_back(fixed3(by_time ? b.agents[i].length : in.times[i]));
  }
  firsts.push_back(fixed3(in.in_force()));
  seconds.push_back(fixed3(by_time ? in.sum_of_lengths : in.flowtime));
  std::size_t w1 = first.size(), w2 = second.size();
  for (std::size_t k = 0; k < firsts.size(); ++k) {
    w1 = std::max(w1, firsts[k].size());
    w2 = std::max(w2, seconds[k].size());
  }
  auto row = [&](const std::string& name, const std::string& a, const std::string& c,
                 const std::string& tail) {
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << name << std::right
              << std::setw(static_cast<int>(w1)) << a << "  " << std::setw(static_cast<int>(w2)) << c << tail
              << "\n";
  };
  row("agent", first, second, "");
  for (std::size_t i = 0; i < b.agents.size(); ++i)
    row(s.agents[i].name, firsts[i], seconds[i], b.agents[i].reachable ? "" : "  (unreachable)");
  row("sum", firsts.back(), seconds.back(), "");
}

int run_bound(const BoundOptions& opt) {
  try {
    const Scenario scenario = load_scenario(opt.scenario);
    const Objective objective = objective_of(settings_from_scenario(scenario).low.waiting);
    const LowerBound bound = lower_bound(scenario);
    const Bounds in_force = bounds_of(scenario, bound, objective);
    if (opt.yaml)
      print_yaml(scenario, bound, in_force);
    else
      print_table(scenario, bound, in_force);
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
      "bound",
      "Lower bound on the sum of costs: each agent's exact shortest path, other agents ignored, as the sum "
      "of arrival times (waiting: allowed) and of lengths (waiting: never)");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_flag("--yaml", opt->yaml,
                "Print YAML (objective, lower_bound, flowtime, sum_of_lengths, all_reachable, agents) "
                "instead of a table");
  return [sub, opt]() -> int { return sub->parsed() ? run_bound(*opt) : -1; };
}

}  // namespace cecbs::tools
