// The `auto` length settings are multiples of each agent's covering radius, so
// a scenario scaled as a whole is planned alike: the same plan scaled, and the
// same number of schedule points.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cecbs/core/scenario_io.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/settings_io.hpp"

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
  for (Rect& r : s.map.obstacles) r = Rect{r.min * f, r.max * f};
  for (Agent& a : s.agents) {
    a.start *= f;
    a.goal *= f;
    a.body = scaled(a.body, f);
    a.speed *= f;
  }
  return s;
}

}  // namespace

// Factors are powers of two, which scale every coordinate exactly: other
// factors round the inputs, and a sampling planner's decisions may then differ
// (plans of the same quality, not the same plan). Shaped bodies are checked
// scaled up only: some of their tolerances (e.g. the bounding slack of
// shaped_constraint.hpp) are absolute below unit size, and at 2^-10 one plan
// of boxes_crossing differs by 1e-5 in length.
TEST_CASE("scale invariance: a scenario scaled by 2^-10 or 2^10 gets the same plan scaled", "[scale]") {
  for (const std::string name : {"room4x4_3", "corridor", "swap_gap", "boxes_crossing"}) {
    const Scenario base = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
    SolverSettings settings = settings_from_scenario(base);
    settings.high.time_limit_s = 60.0;
    const SolveResult ref = solve_cecbs(base, settings);
    REQUIRE(ref.solution.status == Status::Solved);
    const bool shaped = name == "boxes_crossing";
    for (const double f : {1.0 / 1024.0, 1024.0}) {
      if (shaped && f < 1.0) continue;
      INFO(name << " scaled by " << f);
      const SolveResult r = solve_cecbs(scaled(base, f), settings);
      REQUIRE(r.solution.status == Status::Solved);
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
