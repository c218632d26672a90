// The `auto` length settings are multiples of each agent's covering radius,
// and the solvers plan in units of the largest one with every input rounded to
// a grid (highlevel/src/planning_frame.hpp), so a scenario scaled as a whole
// by any factor is planned alike: the same plan scaled, and the same number of
// schedule points.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/pp_solver.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;

namespace {

Body scaled(const Body& b, double f) {
  if (b.kind() == Body::Kind::Disk) return Body::disk(b.radius() * f);
  std::vector<Vec2> v = b.vertices();
  for (Vec2& p : v) p *= f;
  return Body::polygon(std::move(v));
}

// Every length times f; speeds too, so times (and the time-valued margins) stay.
Scenario scaled(Scenario s, double f) {
  s.map.bounds = Rect{s.map.bounds.min * f, s.map.bounds.max * f};
  for (Obstacle& o : s.map.obstacles)
    o = o.mapped([&](const Vec2& p) { return Vec2(p * f); }, [&](double x) { return x * f; });
  for (Agent& a : s.agents) {
    a.start *= f;
    a.goal *= f;
    a.body = scaled(a.body, f);
    a.speed *= f;
  }
  return s;
}

}  // namespace

// Factors across [1e-3, 1e4], most of them not powers of two: the solvers plan
// in units of the scenario's own radius and speed, rounded to a grid
// (highlevel/src/planning_frame.hpp), so the rounding of the scaled inputs
// does not reach the planner's decisions.
TEST_CASE("scale invariance: a scenario scaled by any factor gets the same plan scaled", "[scale]") {
  for (const std::string name : {"room4x4_3", "corridor", "swap_gap", "boxes_crossing", "star3", "pillars"}) {
    const Scenario base = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
    SolverSettings settings = settings_from_scenario(base);
    settings.high.time_limit_s = 60.0;
    const test::TracedResult ref = test::traced_cecbs(base, settings);
    REQUIRE(ref.solution.status == Status::Solved);
    for (const double f : {1e-3, 1.0 / 1024.0, 0.37, 3.0, 1024.0, 1e3, 1e4}) {
      INFO(name << " scaled by " << f);
      const Scenario s = scaled(base, f);
      const test::TracedResult r = test::traced_cecbs(s, settings);
      REQUIRE(r.solution.status == Status::Solved);
      CHECK(validate_plan(s, r.solution).valid());
      CHECK(r.length_unit == Approx(ref.length_unit * f).epsilon(1e-12));  // planned in the frame
      // Times are unchanged (speeds scale too), lengths scale by f.
      CHECK(r.solution.sum_of_costs.value() == Approx(ref.solution.sum_of_costs.value()).epsilon(1e-6));
      REQUIRE(r.solution.agents.size() == ref.solution.agents.size());
      for (std::size_t k = 0; k < ref.solution.agents.size(); ++k) {
        const Trajectory& a = ref.solution.agents[k].trajectory;
        const Trajectory& b = r.solution.agents[k].trajectory;
        CHECK(a.size() == b.size());
        CHECK(b.length() == Approx(a.length() * f).epsilon(1e-6));
      }
    }
  }
}

// The same frame serves prioritized planning and the no-wait model (costs in
// lengths, which scale by f).
TEST_CASE("scale invariance: prioritized planning and waiting: never", "[scale]") {
  for (const std::string name : {"room4x4_3", "star3", "pillars"}) {
    const Scenario base = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
    SolverSettings settings = settings_from_scenario(base);
    settings.high.time_limit_s = 60.0;
    SolverSettings never = settings;
    never.low.waiting = Waiting::Never;
    const SolveResult pp_ref = solve_pp(base, settings);
    const SolveResult never_ref = solve_cecbs(base, never);
    REQUIRE(pp_ref.solution.status == Status::Solved);
    REQUIRE(never_ref.solution.status == Status::Solved);
    for (const double f : {1e-3, 3.0, 1e4}) {
      INFO(name << " scaled by " << f);
      const Scenario s = scaled(base, f);
      const SolveResult pp = solve_pp(s, settings);
      const SolveResult nw = solve_cecbs(s, never);
      REQUIRE(pp.solution.status == Status::Solved);
      REQUIRE(nw.solution.status == Status::Solved);
      CHECK(validate_plan(s, pp.solution).valid());
      CHECK(validate_plan(s, nw.solution).valid());
      CHECK(pp.solution.sum_of_costs.value() == Approx(pp_ref.solution.sum_of_costs.value()).epsilon(1e-6));
      CHECK(nw.solution.sum_of_costs.value() ==
            Approx(never_ref.solution.sum_of_costs.value() * f).epsilon(1e-6));
      for (std::size_t k = 0; k < base.agents.size(); ++k) {
        CHECK(pp.solution.agents[k].trajectory.size() == pp_ref.solution.agents[k].trajectory.size());
        CHECK(nw.solution.agents[k].trajectory.size() == never_ref.solution.agents[k].trajectory.size());
      }
    }
  }
}

// A scenario whose margin is too thin for the frame's rounding is planned in
// its own units, and still validly.
TEST_CASE("scale invariance: no frame without a margin for its rounding", "[scale]") {
  const Scenario base = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml");
  SolverSettings settings = settings_from_scenario(base);
  settings.low.safety_margin = 0.0;
  const test::TracedResult r = test::traced_cecbs(base, settings);
  REQUIRE(r.solution.status == Status::Solved);
  CHECK(r.length_unit == 1.0);
  CHECK(r.time_unit == 1.0);
  CHECK(validate_plan(base, r.solution).valid());
  settings.low.safety_margin = 1e-3;
  CHECK(test::traced_cecbs(base, settings).length_unit == base.agents[0].body.bounding_radius());
}
