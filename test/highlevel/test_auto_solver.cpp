// The default algorithm (auto_solver.hpp): CE-CBS's plan when it finds one in
// its share, prioritized planning's when it runs out, and proofs kept.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/highlevel/auto_solver.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

TEST_CASE("auto: CE-CBS's plan when it finds one within its share", "[auto]") {
  const Scenario s = four_crossing();
  const SolverSettings settings = quick_settings(2);
  const SolveResult a = solve_auto(s, settings);
  const SolveResult c = solve_cecbs(s, settings);
  REQUIRE(a.solution.status == Status::Solved);
  CHECK(solved_by(a.solution) == "cecbs");
  CHECK(setting(a.solution, "algorithm") == "auto");
  CHECK(same_plans(a.solution, c.solution));
  CHECK(a.solution.counter("auto_cecbs_time_s") == Approx(0.25 * settings.high.time_limit_s));
  CHECK(validate_plan(s, a.solution, AtGoal::Park).valid());
}

TEST_CASE("auto: prioritized planning when the constraint tree runs out, then LNS", "[auto]") {
  const Scenario s = four_crossing();
  SolverSettings settings = quick_settings(2);
  settings.high.node_limit = 1;  // the tree gives up after its root
  settings.lns.iterations = 4;   // the LNS stage ends long before the limit
  const SolveResult r = solve_auto(s, settings);
  REQUIRE(r.solution.status == Status::Solved);
  CHECK(solved_by(r.solution) == "pp");
  CHECK(setting(r.solution, "algorithm") == "auto");
  CHECK(r.solution.counter("cecbs_expanded").value_or(-1) == 1);
  CHECK(r.solution.counter("lns_iterations_done").value_or(0) == 4);
  CHECK(r.solution.runtime_s < settings.high.time_limit_s);
  const ValidationReport report = validate_plan(s, r.solution, AtGoal::Park);
  for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
  CHECK(report.valid());
  // The cost curve counts from the start of the whole solve, never down.
  REQUIRE(!r.solution.cost_curve.empty());
  for (std::size_t k = 1; k < r.solution.cost_curve.size(); ++k)
    CHECK(r.solution.cost_curve[k].sum_of_costs < r.solution.cost_curve[k - 1].sum_of_costs);
}

TEST_CASE("auto: a proof from CE-CBS ends the solve; a bad share is refused", "[auto]") {
  Scenario s = four_crossing();
  // a0's goal walled in.
  s.map.obstacles = {{Vec2(60, 0), Vec2(140, 10)},
                     {Vec2(60, 10), Vec2(80, 45)},
                     {Vec2(120, 10), Vec2(140, 45)},
                     {Vec2(80, 35), Vec2(120, 45)}};
  const SolveResult r = solve_auto(s, quick_settings(1));
  CHECK(r.solution.status == Status::Infeasible);
  CHECK(solved_by(r.solution) == "cecbs");
  SolverSettings bad = quick_settings(1);
  bad.automatic.cecbs_share = 0.0;
  CHECK_THROWS_WITH(solve_auto(four_crossing(), bad), "auto setting 'cecbs_share' must be in (0, 1] (got 0)");
}
