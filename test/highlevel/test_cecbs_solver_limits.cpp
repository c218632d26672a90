#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "cecbs/free_space/reachability.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

// The wall leaves no gap at all for a1; a0 stays on its own side:
//
//   +-------#-------+
//   | a0 S  #  a1 G |
//   | a0 G  #       |
//   | a1 S  #       |
//   +-------#-------+
TEST_CASE("CE-CBS limits: an unreachable goal is infeasible before any search", "[solver][limits]") {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 100)};
  s.map.obstacles = {{Vec2(95, 0), Vec2(105, 100)}};
  s.agents = {make_agent("a0", {20, 80}, {50, 50}), make_agent("a1", {20, 20}, {180, 80})};
  const TracedResult r = traced_cecbs(s, quick_settings(1));
  CHECK(r.solution.status == Status::Infeasible);
  CHECK(r.solution.message ==
        "the goal of agent 'a1' cannot be reached from the start in the static map: obstacles and bounds "
        "leave no "
        "passage wide enough for the body");
  CHECK(r.stats.low_level_calls == 0);
  CHECK(r.solution.agents.empty());
  CHECK_FALSE(r.final_node);
}

// A gap of 9.9 < 2r = 10 is impassable, but too close to 2r for the reachability
// grid (cells of r/4 = 1.25; the two inflated walls overlap only on y in
// [30.55, 30.65], which no cell fits in): the low level's own failure decides.
//
//   60 +------##------+
//      |      ##      |
//      | S    ..    G |  gap y in [25.65, 35.55]
//      |      ##      |
//    0 +------##------+ 120
TEST_CASE("CE-CBS limits: a root plan that fails within the low level's budgets is failed, not infeasible",
          "[solver][limits]") {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(120, 60)};
  s.map.obstacles = {{Vec2(55, 0), Vec2(65, 25.65)}, {Vec2(55, 35.55), Vec2(65, 60)}};
  s.agents = {make_agent("a0", {15, 30}, {105, 30})};
  REQUIRE(unreachable_agents(s).empty());  // the premise: the grid cannot prove it
  SolverSettings settings = quick_settings(1);
  settings.low.eta_max = 400;
  settings.low.eta_min = 200;
  settings.low.max_replans = 2;
  const TracedResult r = traced_cecbs(s, settings);
  CHECK(r.solution.status == Status::Failed);
  CHECK(r.solution.message ==
        "agent 'a0' has no path on its own: the low level failed at eta_min = 200 after 2 replans");
  CHECK(r.stats.low_level_calls == 1);
}

// How soon a limit or a cancel takes effect is measured by bench_highlevel_limits, not asserted here.
TEST_CASE("CE-CBS limits: a short time limit stops the search with timeout", "[solver][limits]") {
  const Scenario s = crowded_room();
  SolverSettings settings = heavy_settings();
  settings.high.time_limit_s = 0.5;
  const TracedResult r = traced_cecbs(s, settings);
  CHECK(r.solution.status == Status::Timeout);
  CHECK_THAT(r.solution.message, Catch::Matchers::Matches("time limit reached after [0-9]+ expansions"));
  CHECK(r.solution.agents.empty());
}

TEST_CASE("CE-CBS limits: the node limit ends the search with node_limit", "[solver][limits]") {
  // The corridor's root plans always meet, so the first expansion cannot be the last.
  const Scenario s = corridor();
  SolverSettings settings = quick_settings(1);
  settings.high.node_limit = 1;
  const TracedResult r = traced_cecbs(s, settings);
  CHECK(r.solution.status == Status::NodeLimit);
  CHECK(r.solution.message == "node limit of 1 expansions reached");
  CHECK(r.stats.expanded == 1);
  // The root's two, both children of the one expansion, and their relaxed retries.
  CHECK(r.stats.low_level_calls == 4 + r.stats.relaxed_children);
  REQUIRE(r.final_node);
  CHECK(r.final_node->depth() == 1);
}

TEST_CASE("CE-CBS limits: the cancel flag stops the search with cancelled", "[solver][limits]") {
  const Scenario s = crowded_room();
  auto flag = std::make_shared<std::atomic<bool>>(false);
  const TerminationCondition stop = TerminationCondition::cancel_flag(flag);
  SECTION("raised before the call") {
    flag->store(true);
    const TracedResult r = traced_cecbs(s, heavy_settings(), stop);
    CHECK(r.solution.status == Status::Cancelled);
    CHECK(r.stats.low_level_calls == 0);
  }
  SECTION("raised from another thread while planning") {
    std::thread raiser([flag] {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      flag->store(true);
    });
    const TracedResult r = traced_cecbs(s, heavy_settings(), stop);
    raiser.join();
    CHECK(r.solution.status == Status::Cancelled);
    CHECK_THAT(r.solution.message, Catch::Matchers::Matches("cancelled after [0-9]+ expansions"));
  }
}

TEST_CASE("CE-CBS limits: misuse is reported with the bad value", "[solver][limits]") {
  SolverSettings settings = quick_settings(1);
  settings.high.threads = 4;
  CHECK_THROWS_WITH(traced_cecbs(swap_through_gap(), settings),
                    "high-level setting 'threads' must be 1 or 2 (got 4)");
  settings = quick_settings(1);
  settings.high.unsafe_margin = -1.0;
  CHECK_THROWS_WITH(traced_cecbs(swap_through_gap(), settings),
                    "high-level setting 'unsafe_margin' must be finite and >= 0 (or auto) (got -1)");
  Scenario bad = swap_through_gap();
  bad.agents[0].start = Vec2(2, 2);  // the body leaves the bounds
  CHECK_THROWS_AS(traced_cecbs(bad, quick_settings(1)), std::invalid_argument);
}
