#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "../support/same_plans.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "solver_checks.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

void require_valid(const Scenario& s, const TracedResult& r, AtGoal at_goal) {
  REQUIRE(r.solution.status == Status::Solved);
  const auto problems = plan_problems(s, r.solution, at_goal);
  for (const std::string& p : problems) UNSCOPED_INFO(p);
  CHECK(problems.empty());
  REQUIRE(r.final_node);
  CHECK(r.final_node->conflicts() == 0);
  // The node's cost is in the solver's units (SolveTrace::cost_unit).
  const double tree_cost = r.final_node->cost() * r.cost_unit;
  if (r.solution.counter("polish_replans")) {
    // The polish starts from the tree's plan and keeps it or a cheaper one;
    // its replans answer to the other agents' plans, not to the tree's
    // constraints (made against earlier plans).
    CHECK(r.solution.counter("first_sum_of_costs").value_or(-1) == Approx(tree_cost).epsilon(1e-12));
    CHECK(r.solution.sum_of_costs.value() <= tree_cost * (1.0 + 1e-12));
  } else {
    CHECK(violated_constraints(r, at_goal) == 0);
    CHECK(r.solution.sum_of_costs.value() == Approx(tree_cost).epsilon(1e-12));
  }
}

using test::same_plans;

}  // namespace

TEST_CASE("CE-CBS: plans for the small scenarios are valid, exactly", "[solver]") {
  const std::vector<std::pair<std::string, Scenario>> cases{{"swap through a gap", swap_through_gap()},
                                                            {"four crossing", four_crossing()},
                                                            {"corridor", corridor()}};
  for (const auto& [name, scenario] : cases) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO(name << ", seed " << seed);
      SolverSettings settings = quick_settings(seed);
      const TracedResult r = traced_cecbs(scenario, settings);
      require_valid(scenario, r, AtGoal::Park);
      CHECK(r.solution.makespan > 0.0);
      CHECK(r.solution.seed == seed);
      // The same tree without the polish: its plan exactly, and never cheaper.
      settings.lns.polish = false;
      const TracedResult unpolished = traced_cecbs(scenario, settings);
      require_valid(scenario, unpolished, AtGoal::Park);
      CHECK_FALSE(unpolished.solution.counter("polish_replans"));
      CHECK(unpolished.final_node->id() == r.final_node->id());
      CHECK(unpolished.solution.sum_of_costs.value() ==
            Approx(r.solution.counter("first_sum_of_costs").value_or(-1)).epsilon(1e-12));
      CHECK(r.solution.sum_of_costs.value() <= unpolished.solution.sum_of_costs.value());
    }
  }
}

TEST_CASE("CE-CBS: agents that vanish on arrival", "[solver]") {
  const Scenario s = four_crossing();
  SolverSettings settings = quick_settings(4);
  settings.high.at_goal = AtGoal::Vanish;
  const TracedResult r = traced_cecbs(s, settings);
  require_valid(s, r, AtGoal::Vanish);
}

TEST_CASE("CE-CBS: the same seed gives the same plan, with one thread or two", "[solver][determinism]") {
  const Scenario s = four_crossing();
  // Best-first (W = 1) and focal search (W > 1) alike.
  for (const double w : {1.0, 1.2}) {
    INFO("suboptimality " << w);
    SolverSettings one = quick_settings(9);
    one.high.suboptimality = w;
    SolverSettings two = one;
    two.high.threads = 2;
    const TracedResult a = traced_cecbs(s, one);
    const TracedResult b = traced_cecbs(s, one);
    const TracedResult c = traced_cecbs(s, two);
    REQUIRE(a.solution.status == Status::Solved);
    // The polish (on by default) takes part: it replans after the tree.
    CHECK(counter(a.solution, "polish_replans") >= 1);
    CHECK(same_plans(a.solution, b.solution));
    CHECK(same_plans(a.solution, c.solution));
    for (const TracedResult* r : {&b, &c}) {
      CHECK(r->stats.expanded == a.stats.expanded);
      CHECK(r->stats.generated == a.stats.generated);
      CHECK(r->stats.rrt_nodes == a.stats.rrt_nodes);
      CHECK(r->final_node->id() == a.final_node->id());
      CHECK(r->stats.focal_lower_bound == a.stats.focal_lower_bound);
    }
    // A different seed explores differently (the planner is not ignoring its seed).
    SolverSettings other = quick_settings(10);
    other.high.suboptimality = w;
    CHECK_FALSE(same_plans(a.solution, traced_cecbs(s, other).solution));
  }
}

TEST_CASE("CE-CBS: a corridor meeting needs both agents to step aside (relaxed constraints)", "[solver]") {
  // Neither agent can keep 2r from the other's centred path inside the corridor
  // (the free band for centres is 12.5 wide), so the body constraints fail and
  // the relaxed ones let each agent step half the way. (With waits one agent
  // simply waits: this is the paper's model, where nobody waits.)
  const Scenario s = corridor();
  std::uint64_t relaxed = 0;
  for (std::uint64_t seed = 4; seed <= 6; ++seed) {
    SolverSettings settings = quick_settings(seed);
    settings.low.waiting = Waiting::Never;
    const TracedResult r = traced_cecbs(s, settings);
    INFO("seed " << seed);
    require_valid(s, r, AtGoal::Park);
    relaxed += r.stats.relaxed_children;
  }
  CHECK(relaxed > 0);
}

TEST_CASE("CE-CBS: conflicts are resolved by constraints on one agent per child", "[solver]") {
  // The corridor forces the two agents to meet at the root plans, so the tree grows.
  const Scenario s = corridor();
  SolverSettings settings = quick_settings(2);
  settings.lns.polish = false;  // its low-level calls are counted below
  const TracedResult r = traced_cecbs(s, settings);
  require_valid(s, r, AtGoal::Park);
  CHECK(r.stats.expanded >= 1);
  CHECK(r.stats.generated >= 3);
  std::size_t total = 0;
  for (int k = 0; k < 2; ++k) total += r.final_node->constraints(k).size();
  CHECK(total == r.final_node->depth());  // one constraint per level of the tree
  // The root's two calls, two per split, and one more per relaxed retry.
  CHECK(r.stats.low_level_calls == 2 + 2 * r.stats.expanded + r.stats.relaxed_children);
}

TEST_CASE("CE-CBS: nodes share the plans of the agents they did not replan", "[solver][memory]") {
  const Scenario s = four_crossing();
  const TracedResult r = traced_cecbs(s, quick_settings(3));
  REQUIRE(r.solution.status == Status::Solved);
  const CtNode* root = r.final_node.get();
  while (root->parent()) root = root->parent().get();
  for (int k = 0; k < 4; ++k) {
    bool changed = false;
    for (const CtNode* n = r.final_node.get(); n->parent(); n = n->parent().get())
      changed |= n->changed_agent() == k;
    if (!changed) CHECK(r.final_node->plan(k).get() == root->plan(k).get());
    // Once the search is over the only owner of a plan is the one node that made
    // it (or the root): no node copied it, and no detector outlived the search.
    CHECK(r.final_node->plan(k).use_count() == 1);
    CHECK(r.final_node->plan(k)->trajectory.use_count() == 1);
  }
}

TEST_CASE("CE-CBS: the solution carries its statistics and settings", "[solver]") {
  const Scenario s = swap_through_gap();
  SolverSettings settings = quick_settings(5);
  settings.low.keep_tree = true;
  const TracedResult r = traced_cecbs(s, settings);
  REQUIRE(r.solution.status == Status::Solved);
  CHECK(r.solution.settings == settings_in_force(settings, s.agents.size()));
  CHECK(counter(r.solution, "high_level_expanded") == static_cast<double>(r.stats.expanded));
  CHECK(counter(r.solution, "high_level_generated") == static_cast<double>(r.stats.generated));
  CHECK(counter(r.solution, "low_level_calls") == static_cast<double>(r.stats.low_level_calls));
  CHECK(counter(r.solution, "rrt_nodes") >= 2.0 * 2);
  CHECK(counter(r.solution, "replans") >= 0.0);
  CHECK(counter(r.solution, "smoothing_tries") >= 2.0);
  CHECK(counter(r.solution, "high_level_time_s") >= 0.0);
  CHECK(counter(r.solution, "low_level_time_s") > 0.0);
  CHECK(r.solution.runtime_s >= r.stats.low_level_time_s);
  REQUIRE(r.trees.size() == 2);
  CHECK_FALSE(r.trees[0].empty());
  // The schedule keeps only the points its curve needs, so it may have fewer
  // than the raw path (whose corner cuts add vertices); both join start and goal.
  for (const AgentPlan& p : r.solution.agents) {
    REQUIRE(p.raw_path.size() >= 2);
    REQUIRE(p.trajectory.size() >= 2);
    CHECK(p.raw_path.front() == p.trajectory.front().p);
    CHECK(p.raw_path.back() == p.trajectory.back().p);
  }
}

// Circles and convex polygons as obstacles (data/pillars.yaml) keep the
// determinism: the same seed gives the same plans, on one thread or two, and
// with prioritized planning too; every plan is valid.
TEST_CASE("CE-CBS and pp among circles and polygons: the same seed gives the same plan",
          "[solver][determinism]") {
  const Scenario s = bundled("pillars");
  SolverSettings one = quick_settings(3);
  SolverSettings two = one;
  two.high.threads = 2;
  const TracedResult a = traced_cecbs(s, one);
  const TracedResult c = traced_cecbs(s, two);
  REQUIRE(a.solution.status == Status::Solved);
  CHECK(validate_plan(s, a.solution).valid());
  CHECK(same_plans(a.solution, traced_cecbs(s, one).solution));
  CHECK(same_plans(a.solution, c.solution));
  const SolveResult p = solve_pp(s, one);
  REQUIRE(p.solution.status == Status::Solved);
  CHECK(validate_plan(s, p.solution).valid());
  CHECK(same_plans(p.solution, solve_pp(s, two).solution));
}

TEST_CASE("bundled scenes: the flowtime is the lengths at full speed, the waits and the slowdown",
          "[solver][property]") {
  // Each arrival is length / speed + time standing still + time lost moving
  // below full speed (a thinned chord keeps its arc's time), so the sums agree.
  for (const std::string name :
       {"boxes_crossing", "corridor", "pillars", "room4x4_2", "room4x4_3", "room4x4_4", "room4x4_obstacle_2",
        "room4x4_obstacle_3", "star3", "swap_gap"}) {
    INFO(name);
    const Scenario s = bundled(name);
    const Solution sol = solve(s, settings_from_scenario(s)).solution;
    REQUIRE(has_plan(sol.status));
    REQUIRE(sol.flowtime);
    REQUIRE(sol.total_wait);
    REQUIRE(sol.total_slowdown);
    double at_speed = 0.0;
    for (const AgentPlan& plan : sol.agents) {
      const Agent& agent = s.agents[static_cast<std::size_t>(s.find_agent(plan.name))];
      at_speed += plan.trajectory.length() / agent.speed;
    }
    const double parts = at_speed + *sol.total_wait + *sol.total_slowdown;
    CHECK(std::abs(*sol.flowtime - parts) <= 1e-9 * *sol.flowtime);
    CHECK(*sol.total_slowdown >= -1e-9 * *sol.flowtime);
  }
}
