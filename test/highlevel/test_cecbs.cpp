// The umbrella header alone is enough to build a problem in code, solve it, read
// the plan at any time and check it (what tools/examples/consumer does against
// the installed package). Nothing but cecbs/cecbs.hpp is included from cecbs.
#include <catch2/catch.hpp>

#include <string>
#include "cecbs/cecbs.hpp"

using namespace cecbs;

namespace {

// Two disks swap sides past a pillar:
//
//   60 +-----------------+
//      |      +---+      |
//      | a>   |   |   <b |   a: (10, 30) -> (90, 30), b: (90, 30) -> (10, 30)
//      |      +---+      |   pillar [45, 55] x [20, 40]
//    0 +-----------------+
//      0                100
Scenario swap_past_pillar() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(100, 60)};
  s.map.obstacles = {{Vec2(45, 20), Vec2(55, 40)}};
  s.agents = {{.name = "a", .start = {10, 30}, .goal = {90, 30}, .body = Body::disk(4), .speed = 1.0},
              {.name = "b", .start = {90, 30}, .goal = {10, 30}, .body = Body::disk(3), .speed = 2.0}};
  return s;
}

}  // namespace

TEST_CASE("cecbs.hpp: a scenario built in code is solved, read at any time and validated", "[cecbs]") {
  const Scenario scenario = swap_past_pillar();
  REQUIRE(find_scenario_problems(scenario).empty());
  SolverSettings settings;
  settings.high.seed = 3;
  const SolveResult result = solve_cecbs(scenario, settings, TerminationCondition::time_limit(60.0));
  const Solution& plan = result.solution;
  REQUIRE(plan.status == Status::Solved);
  REQUIRE(plan.agents.size() == 2);

  const ValidationReport report = validate_plan(scenario, plan, settings.high.at_goal);
  for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
  CHECK(report.valid());
  CHECK(plan.sum_of_costs >= objective_bound(scenario, lower_bound(scenario), Objective::Flowtime));

  for (std::size_t k = 0; k < plan.agents.size(); ++k) {
    const Agent& agent = scenario.agents[k];
    const Trajectory& trajectory = plan.agents[plan.find_agent(agent.name)].trajectory;
    CHECK((trajectory.position_at(0.0) - agent.start).norm() < 1e-9);
    CHECK((trajectory.position_at(plan.makespan.value() + 1.0) - agent.goal).norm() < 1e-9);
    // At its speed the agent never gets further from its start than speed * t.
    const double t_mid = 0.5 * trajectory.end_time();
    CHECK((trajectory.position_at(t_mid) - agent.start).norm() <= agent.speed * t_mid + 1e-9);
  }
}

TEST_CASE("cecbs.hpp: a scenario built in code with a bad agent is refused, naming the field", "[cecbs]") {
  Scenario scenario = swap_past_pillar();
  scenario.agents[1].speed = -1.0;
  const auto problems = find_scenario_problems(scenario);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].field == "agents[1].speed");
  CHECK_THROWS_WITH(solve_cecbs(scenario, SolverSettings{}), Catch::Contains("agents[1].speed"));
}
