// CE-CBS with shaped agents (issue 6): conflicts between real shapes are found
// and resolved by the high level.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "../support/shape_separation.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

Agent box(const std::string& name, Vec2 start, Vec2 goal) {
  Agent a = make_agent(name, start, goal);
  a.body = Body::box(12.0, 4.0);
  a.heading = HeadingMode::Tangent;
  return a;
}

// Two boxes (12 x 4) cross an empty room at right angles; both reach the
// centre at t = 40 on their straight lines:
//
//          a1 G (50, 90)
//               |
//   a0 S -------+-------> a0 G
//   (10, 50)    |        (90, 50)
//          a1 S (50, 10)
Scenario crossing_boxes() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  s.agents = {box("a0", {10, 50}, {90, 50}), box("a1", {50, 10}, {50, 90})};
  return s;
}

// The smallest separation of the two bodies over the times of both schedules
// and ten samples between consecutive ones (outlines only: no FCL).
double closest_sampled(const Scenario& s, const Solution& sol) {
  std::set<double> times;
  for (const AgentPlan& p : sol.agents)
    for (const TimedPoint& q : p.trajectory.points()) times.insert(q.t);
  double best = 1e300;
  double prev = *times.begin();
  for (const double t : times) {
    for (int k = 0; k <= 10; ++k) {
      const double ts = prev + (t - prev) * k / 10.0;
      const Trajectory& a = sol.agents[0].trajectory;
      const Trajectory& b = sol.agents[1].trajectory;
      best = std::min(best, separation(s.agents[0].body, a.position_at(ts), a.heading_at(ts),
                                       s.agents[1].body, b.position_at(ts), b.heading_at(ts)));
    }
    prev = t;
  }
  return best;
}

}  // namespace

TEST_CASE("shapes: two box robots crossing at right angles are kept apart", "[solver][shapes]") {
  const Scenario s = crossing_boxes();
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO("seed " << seed);
    const SolveResult r = solve_cecbs(s, quick_settings(seed));
    REQUIRE(r.solution.status == Status::Solved);
    const ValidationReport report = validate_plan(s, r.solution, AtGoal::Park);
    for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
    CHECK(report.valid());
    CHECK(closest_sampled(s, r.solution) > 0.0);
    // The straight lines collide at the centre, so the root had a conflict.
    CHECK(r.stats.expanded >= 1);
    for (const AgentPlan& p : r.solution.agents) CHECK(p.has_heading);
  }
}
