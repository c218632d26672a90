#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cecbs/core/solution.hpp"

using namespace cecbs;

TEST_CASE("Solution costs: the arrival is the length at speed, the wait and the slowdown", "[solution]") {
  //   (0,2) b . . . . . .      at speed 2: a -> c (length 2) in 1.5 s, 0.5 s
  //     |                      slower than full speed; a wait of 1 s at c;
  //   (0,0) a ------ c (2,0)   c -> b (length sqrt(8)) in sqrt(2) s, at speed.
  const double root2 = std::sqrt(2.0);
  AgentPlan plan;
  plan.name = "a0";
  plan.trajectory =
      Trajectory({{Vec2(0, 0), 0.0}, {Vec2(2, 0), 1.5}, {Vec2(2, 0), 2.5}, {Vec2(0, 2), 2.5 + root2}});
  CHECK(standing_time(plan.trajectory) == 1.0);
  CHECK(slowdown_time(plan.trajectory, 2.0) == Approx(0.5).margin(1e-12));
  Solution sol;
  sol.agents = {plan};
  sol.update_costs(Objective::Flowtime);
  CHECK_FALSE(sol.total_slowdown);  // no speeds: unknown, not 0
  sol.update_costs(Objective::Flowtime, {2.0});
  REQUIRE(sol.total_slowdown);
  CHECK(*sol.total_slowdown == Approx(0.5).margin(1e-12));
  CHECK(*sol.flowtime ==
        Approx(*sol.sum_of_lengths / 2.0 + *sol.total_wait + *sol.total_slowdown).epsilon(1e-12));
}
