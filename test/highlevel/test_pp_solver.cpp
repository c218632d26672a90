// Prioritized planning (pp_solver.hpp): restarts repair a bad order, plans are
// valid, the same seed gives the same plan, shapes are kept apart.
#include <catch2/catch.hpp>

#include <string>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/highlevel/pp_solver.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

// A corridor 18 wide (two bodies of radius 5 cannot pass each other) with a
// pocket above it. a0 starts in the pocket and parks at x = 85 in the
// corridor; a1 runs the corridor from x = 10 to x = 110, past a0's goal:
//
//   50 +##########+----+##########+
//      |##########| a0 |##########|   pocket x in [40, 60]
//   18 |##########+    +##########|
//      | a1 S          a0 G  a1 G |   corridor y in [0, 18]
//    0 +--------------------------+
//      0         40    60        120
// Planned first, a0 parks on a1's only path for ever: a1 cannot be planned
// after it. With a1 first, a0 waits in the pocket until a1 has passed.
Scenario pocket_corridor() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(120, 50)};
  s.map.obstacles = {{Vec2(0, 18), Vec2(40, 50)}, {Vec2(60, 18), Vec2(120, 50)}};
  s.agents = {make_agent("a0", {50, 38}, {85, 9}), make_agent("a1", {10, 9}, {110, 9})};
  return s;
}

SolverSettings pocket_settings(std::uint64_t seed) {
  SolverSettings s = quick_settings(seed);
  // A failing call gives up soon.
  s.low.max_replans = 2;
  return s;
}

SolverSettings scenario_order(SolverSettings s) {
  s.pp.order = PriorityOrder::Scenario;
  return s;
}

void require_valid(const Scenario& s, const SolveResult& r) {
  REQUIRE(r.solution.status == Status::Solved);
  const ValidationReport report = validate_plan(s, r.solution, AtGoal::Park);
  for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
  CHECK(report.valid());
  bool disks = true;
  for (const Agent& a : s.agents) disks = disks && a.body.is_disk();
  if (disks) CHECK(plan_problems(s, r.solution, AtGoal::Park).empty());
}

}  // namespace

TEST_CASE("pp: the order that parks a0 on a1's path fails, and a restart repairs it", "[pp]") {
  const Scenario s = pocket_corridor();
  SolverSettings one_order = pocket_settings(1);
  one_order.high.node_limit = 1;  // the scenario's order only
  const SolveResult stuck = solve_pp(s, scenario_order(one_order));
  CHECK(stuck.solution.status == Status::NodeLimit);
  CHECK(stuck.solution.agents.empty());
  CHECK(stuck.solution.counter("pp_failed_calls").value_or(0) == 1);

  for (const PriorityRestart rule : {PriorityRestart::FailedFirst, PriorityRestart::Random}) {
    SolverSettings settings = scenario_order(pocket_settings(1));
    settings.pp.restart = rule;
    const SolveResult r = solve_pp(s, settings);
    require_valid(s, r);
    CHECK(r.solution.counter("pp_restarts").value_or(0) >= 1);
    // a0 parks at x = 85 only once a1 is past it.
    const Trajectory& a0 = r.solution.agents[0].trajectory;
    CHECK(r.solution.agents[1].trajectory.position_at(a0.end_time()).x() >= 95.0);
  }
}

TEST_CASE("pp: a failed agent is lifted over its blockers, and the others keep their plans", "[pp]") {
  // The pocket corridor with an open strip above the pocket, where a2 crosses
  // from x = 10 to x = 110 far from a0 and a1. Order a0, a2, a1: a1 fails, a0
  // is its only blocker, so a1 and a0 are planned again and a2 keeps its plan
  // (5 calls); moving a1 to the front would plan all three again (6).
  Scenario s = pocket_corridor();
  s.map.bounds = {Vec2(0, 0), Vec2(120, 80)};
  s.agents.push_back(make_agent("a2", {10, 70}, {110, 70}));
  std::swap(s.agents[1], s.agents[2]);  // scenario order a0, a2, a1
  const SolveResult r = solve_pp(s, scenario_order(pocket_settings(1)));
  INFO(r.solution.message);
  require_valid(s, r);
  CHECK(r.solution.counter("pp_restarts").value_or(0) == 1);
  CHECK(r.solution.counter("pp_failed_calls").value_or(0) == 1);
  CHECK(r.solution.counter("low_level_calls").value_or(0) == 5);
  const Trajectory& a0 = r.solution.agents[0].trajectory;
  CHECK(r.solution.agents[2].trajectory.position_at(a0.end_time()).x() >= 95.0);
}

TEST_CASE("pp: plans of generated scenes are valid and no cheaper than the lower bound", "[pp]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    INFO("seed " << seed);
    const Scenario s = generated_room(seed, 8);
    const SolveResult r = solve_pp(s, quick_settings(seed));
    require_valid(s, r);
    const double bound = objective_bound(s, lower_bound(s), Objective::Flowtime);
    CHECK(r.solution.sum_of_costs >= bound * (1.0 - 1e-9));
    REQUIRE(!r.solution.settings.empty());
    CHECK(r.solution.settings.front() == std::pair<std::string, std::string>{"algorithm", "pp"});
    CHECK(r.solution.counter("low_level_calls").value_or(0) >= 8);
  }
}

// Without the guide, so that every agent's plan is sampled (a clear guide is
// the same path whatever the seed, up to its shortcuts).
TEST_CASE("pp: the same seed gives the same plan, another seed another", "[pp]") {
  const Scenario s = generated_room(7, 6);
  const auto sampled = [](std::uint64_t seed) {
    SolverSettings settings = quick_settings(seed);
    settings.low.guide = false;
    return settings;
  };
  const SolveResult a = solve_pp(s, sampled(3));
  const SolveResult b = solve_pp(s, sampled(3));
  const SolveResult c = solve_pp(s, sampled(4));
  REQUIRE(a.solution.status == Status::Solved);
  REQUIRE(c.solution.status == Status::Solved);
  CHECK(same_plans(a.solution, b.solution));
  CHECK(a.solution.counters.size() == b.solution.counters.size());
  CHECK_FALSE(same_plans(a.solution, c.solution));
}

TEST_CASE("pp: a batch plans the same on one thread and two, and replans the agents that meet", "[pp]") {
  // Two disks whose straight paths cross at the centre at the same time: planned
  // blind to each other in one batch, they meet, and the second is planned again.
  Scenario cross;
  cross.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  cross.agents = {make_agent("a0", {10, 50}, {90, 50}), make_agent("a1", {50, 10}, {50, 90})};
  for (const int threads : {1, 2}) {
    INFO("threads " << threads);
    SolverSettings settings = scenario_order(quick_settings(1));
    settings.pp.batch = 2;
    settings.high.threads = threads;
    const SolveResult r = solve_pp(cross, settings);
    require_valid(cross, r);
    CHECK(r.solution.counter("pp_batch_replans").value_or(-1) == 1);
    CHECK(r.solution.counter("low_level_calls").value_or(-1) == 3);
  }
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO("seed " << seed);
    const Scenario s = generated_room(seed, 10);
    SolverSettings settings = quick_settings(seed);
    settings.low.guide = false;
    settings.pp.batch = 3;
    const SolveResult one = solve_pp(s, settings);
    settings.high.threads = 2;
    const SolveResult two = solve_pp(s, settings);
    require_valid(s, one);
    require_valid(s, two);
    CHECK(same_plans(one.solution, two.solution));
  }
}

TEST_CASE("pp: shaped agents are planned with their bodies and kept apart", "[pp][shapes]") {
  // Two 12 x 4 boxes that turn with their paths cross an empty room at right
  // angles (their straight lines meet at the centre), and a disk crosses too.
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  Agent a0 = make_agent("a0", {10, 50}, {90, 50});
  a0.body = Body::box(12.0, 4.0);
  a0.heading = HeadingMode::Tangent;
  Agent a1 = make_agent("a1", {50, 10}, {50, 90});
  a1.body = Body::box(12.0, 4.0);
  a1.heading = HeadingMode::Fixed;
  a1.theta = 0.5;
  s.agents = {a0, a1, make_agent("a2", {15, 15}, {85, 85})};
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO("seed " << seed);
    for (const std::uint64_t batch : {1, 3}) {
      INFO("batch " << batch);
      SolverSettings settings = quick_settings(seed);
      settings.pp.batch = batch;
      const SolveResult r = solve_pp(s, settings);
      require_valid(s, r);
      CHECK(r.solution.agents[0].has_heading);
      CHECK(r.solution.agents[1].has_heading);
    }
  }
}

TEST_CASE("pp: an unreachable goal is Infeasible before any planning", "[pp]") {
  Scenario s = pocket_corridor();
  s.map.obstacles.push_back({Vec2(95, 0), Vec2(100, 18)});  // closes the corridor before a1's goal
  const SolveResult r = solve_pp(s, pocket_settings(1));
  CHECK(r.solution.status == Status::Infeasible);
  CHECK_THAT(r.solution.message, Catch::Contains("'a1'"));
  CHECK(r.solution.counter("low_level_calls").value_or(-1) == 0);
}

TEST_CASE("pp: bad settings are refused with the field named", "[pp]") {
  SolverSettings bad = quick_settings(1);
  bad.low.eta_min = 0;
  CHECK_THROWS_WITH(solve_pp(pocket_corridor(), bad), Catch::Contains("eta_min"));
  SolverSettings no_batch = quick_settings(1);
  no_batch.pp.batch = 0;
  CHECK_THROWS_WITH(solve_pp(pocket_corridor(), no_batch), Catch::Contains("pp_batch"));
}
