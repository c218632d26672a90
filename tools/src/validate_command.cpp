#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/tools/commands.hpp"

namespace cecbs::tools {

namespace {
struct ValidateOptions {
  std::string scenario;
  std::string solution;
  std::string at_goal;  // "" = from the solution's settings, else park | vanish
  bool quiet = false;
};

AtGoal at_goal_mode(const ValidateOptions& opt, const Solution& sol) {
  if (opt.at_goal.empty()) return solution_at_goal(sol, opt.solution);
  return opt.at_goal == "vanish" ? AtGoal::Vanish : AtGoal::Park;
}

// The reported costs, or the measured ones for a plan that reports none (another
// planner's schedule): its objective is not known, so both sums are given.
std::string costs_text(const Solution& solution) {
  std::ostringstream out;
  if (solution.sum_of_costs && solution.makespan) {
    out << "sum_of_costs " << *solution.sum_of_costs << ", makespan " << *solution.makespan;
    return out.str();
  }
  Solution measured = solution;
  measured.update_costs(Objective::Flowtime);
  out << "flowtime " << *measured.flowtime << ", sum_of_lengths " << *measured.sum_of_lengths << ", makespan "
      << *measured.makespan << " (measured: the plan reports no costs)";
  return out.str();
}

// Exit 0 only for a solved plan without violations. A plan of another status
// fails whatever its schedule: solved_on_grid is still checked (its violations
// are the point of comparing it), the others carry no plan to check.
int run_validate(const ValidateOptions& opt) {
  Scenario scenario;
  Solution solution;
  AtGoal at_goal = AtGoal::Park;
  try {
    scenario = load_scenario(opt.scenario);
    solution = read_solution(opt.solution);
    at_goal = at_goal_mode(opt, solution);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  const std::string not_solved =
      "status '" + std::string(to_string(solution.status)) + "' is not a solved plan";
  if (!has_plan(solution.status)) {
    std::cout << "invalid: " << not_solved << " (nothing to check)\n";
    return 1;
  }
  const ValidationReport report = validate_plan(scenario, solution, at_goal);
  for (const Violation& v : report.violations) std::cout << "violation: " << v.message << '\n';
  if (solution.status != Status::Solved) {
    std::cout << "invalid: " << not_solved << " (" << report.violations.size() << " violation(s))\n";
    return 1;
  }
  if (report.valid()) {
    if (!opt.quiet)
      std::cout << "valid: " << scenario.agents.size() << " agents, " << costs_text(solution) << '\n';
    return 0;
  }
  std::cout << "invalid: " << report.violations.size() << " violation(s)\n";
  return 1;
}
}  // namespace

Command add_validate_command(CLI::App& app) {
  auto opt = std::make_shared<ValidateOptions>();
  CLI::App* sub =
      app.add_subcommand("validate", "Check a plan for a scenario exactly (independent of any planner)");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_option("solution", opt->solution, "Solution YAML file")->required();
  sub->add_option("--at-goal", opt->at_goal,
                  "park | vanish (default: the solution's at_goal setting, else park)")
      ->check(CLI::IsMember({"park", "vanish"}));
  sub->add_flag("-q,--quiet", opt->quiet, "Print only violations");
  return [sub, opt]() -> int { return sub->parsed() ? run_validate(*opt) : -1; };
}

}  // namespace cecbs::tools
