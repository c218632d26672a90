// Cars (kinematics.hpp) planned by prioritized planning and CE-CBS (the car low level,
// lowlevel/src/car_planner.hpp): every plan passes the independent validator,
// forward-only cars never reverse, the same seed gives the same plan on one
// thread and two, a scaled scene is planned alike, the dead-end bay needs
// reverse, a mixed fleet is planned, and grid CBS refuses cars.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/kinematics.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/solve.hpp"

using namespace cecbs;

namespace {

const char* const kBox = "{type: polygon, vertices: [[2, -1], [2, 1], [-1, 1], [-1, -1]]}";

// Eight cars on a 60 x 60 map with nine round pillars, crossing one another
// (each goal is another's start, turned), all lengths times `scale`.
Scenario crossing_cars(double scale, bool reverse) {
  const auto n = [scale](double v) { return std::to_string(v * scale); };
  std::string y = "map:\n  bounds: [[0, 0], [" + n(60) + ", " + n(60) + "]]\n  obstacles:\n";
  for (int i = 1; i <= 3; ++i)
    for (int j = 1; j <= 3; ++j)
      y += "    - {type: circle, center: [" + n(15.0 * i) + ", " + n(15.0 * j) + "], radius: " + n(1.5) +
           "}\n";
  y += "defaults:\n  shape: {type: polygon, vertices: [[" + n(2) + ", " + n(-1) + "], [" + n(2) + ", " +
       n(1) + "], [" + n(-1) + ", " + n(1) + "], [" + n(-1) + ", " + n(-1) + "]]}\n";
  y += "  kinematics: {type: car, turning_radius: " + n(3) + ", reverse: " + (reverse ? "true" : "false") +
       "}\n  speed: 1\nagents:\n";
  const double ends[8][3] = {{6, 7.5, 0},     {54, 7.5, 180},   {6, 52.5, 0},  {54, 52.5, 180},
                             {7.5, 22.5, 90}, {52.5, 22.5, 90}, {22.5, 6, 90}, {37.5, 54, -90}};
  for (int k = 0; k < 8; ++k) {
    const double* s = ends[k];
    const double* g = ends[(k + 3) % 8];
    y += "  - {name: c" + std::to_string(k) + ", start: [" + n(s[0]) + ", " + n(s[1]) + ", " +
         std::to_string(s[2]) + "], goal: [" + n(g[0]) + ", " + n(g[1]) + ", " + std::to_string(g[2] + 180) +
         "]}\n";
  }
  return parse_scenario(y, "crossing_cars");
}

SolverSettings car_settings(std::uint64_t seed) {
  SolverSettings s;
  s.algorithm = "pp";
  s.high.seed = seed;
  s.high.time_limit_s = 120;
  return s;
}

std::string all_violations(const Scenario& sc, const Solution& sol) {
  std::string out;
  for (const Violation& v : validate_plan(sc, sol).violations) out += v.message + "\n";
  return out;
}

}  // namespace

TEST_CASE("cars: every plan of the crossing scene passes the validator, with and without reverse", "[car]") {
  for (const bool reverse : {true, false}) {
    CAPTURE(reverse);
    const Scenario sc = crossing_cars(1.0, reverse);
    const SolveResult r = solve(sc, car_settings(3));
    REQUIRE(r.solution.status == Status::Solved);
    CHECK(all_violations(sc, r.solution).empty());
    int reversing = 0;
    for (const AgentPlan& p : r.solution.agents) {
      REQUIRE(p.trajectory.follows_arcs());
      for (std::size_t k = 0; k + 1 < p.trajectory.size(); ++k)
        if (arc_piece({p.trajectory[k].p, p.trajectory[k].theta},
                      {p.trajectory[k + 1].p, p.trajectory[k + 1].theta})
                .gear == Gear::Reverse)
          ++reversing;
    }
    if (!reverse) CHECK(reversing == 0);
  }
}

TEST_CASE("cars: the same seed gives the same plan, on one thread and two", "[car]") {
  const Scenario sc = crossing_cars(1.0, true);
  SolverSettings one = car_settings(5);
  SolverSettings two = one;
  two.high.threads = 2;
  two.pp.batch = 2;
  SolverSettings two_one = two;
  two_one.high.threads = 1;
  const SolveResult a = solve(sc, one);
  const SolveResult b = solve(sc, one);
  REQUIRE(a.solution.status == Status::Solved);
  CHECK(test::same_plans(a.solution, b.solution));
  const SolveResult c = solve(sc, two);
  const SolveResult d = solve(sc, two_one);
  REQUIRE(c.solution.status == Status::Solved);
  CHECK(all_violations(sc, c.solution).empty());
  CHECK(test::same_plans(c.solution, d.solution));
}

TEST_CASE("cars: a scene scaled by 10 (turning radius too) is planned alike", "[car]") {
  const Scenario small = crossing_cars(1.0, true);
  const Scenario large = crossing_cars(10.0, true);
  const SolveResult a = solve(small, car_settings(7));
  const SolveResult b = solve(large, car_settings(7));
  REQUIRE(a.solution.status == Status::Solved);
  REQUIRE(b.solution.status == Status::Solved);
  CHECK(all_violations(large, b.solution).empty());
  // Lengths scale by 10 and, at the same speed, so do times.
  CHECK(*b.solution.sum_of_costs == Approx(10.0 * *a.solution.sum_of_costs).epsilon(1e-6));
}

TEST_CASE("cars: the dead-end bay is solved with reverse and has no plan forward only", "[car]") {
  const Scenario with = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/cars_aisle.yaml");
  const SolveResult r = solve(with, car_settings(1));
  REQUIRE(r.solution.status == Status::Solved);
  CHECK(all_violations(with, r.solution).empty());
  Scenario forward = with;
  for (Agent& a : forward.agents) a.kinematics.reverse = false;
  const SolveResult f = solve(forward, car_settings(1));
  CHECK_FALSE(has_plan(f.solution.status));
  CHECK_THAT(f.solution.message,
             Catch::Contains("agent 'a' has no path on its own") && Catch::Contains("driving forward only"));
}

TEST_CASE("cars: CE-CBS plans them too, every plan valid", "[car]") {
  for (const Scenario& sc :
       {crossing_cars(1.0, true), load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/cars_aisle.yaml")}) {
    SolverSettings s = car_settings(2);
    s.algorithm = "cecbs";
    const SolveResult r = solve(sc, s);
    REQUIRE(r.solution.status == Status::Solved);
    CHECK(all_violations(sc, r.solution).empty());
    const SolveResult again = solve(sc, s);
    CHECK(test::same_plans(r.solution, again.solution));
  }
}

TEST_CASE("cars: a mixed fleet of cars, disks and turning boxes is planned, every plan valid", "[car]") {
  Scenario sc = crossing_cars(1.0, true);
  // c1 and c5 become holonomic boxes turning with their paths, c2 and c6 disks.
  for (const int k : {1, 2, 5, 6}) {
    Agent& a = sc.agents[static_cast<std::size_t>(k)];
    a.kinematics = Kinematics{};
    a.heading = HeadingMode::Tangent;
    a.goal_theta.reset();
    a.start_theta = 0.0;
    if (k == 2 || k == 6) a.body = Body::disk(1.5);
  }
  for (const char* algorithm : {"pp", "cecbs"}) {
    CAPTURE(algorithm);
    SolverSettings s = car_settings(4);
    s.algorithm = algorithm;
    const SolveResult r = solve(sc, s);
    REQUIRE(r.solution.status == Status::Solved);
    CHECK(all_violations(sc, r.solution).empty());
    for (std::size_t k = 0; k < sc.agents.size(); ++k)
      CHECK(r.solution.agents[k].trajectory.follows_arcs() == sc.agents[k].is_car());
  }
}

TEST_CASE("cars: grid CBS refuses them with the reason", "[car]") {
  const Scenario sc = crossing_cars(1.0, true);
  SolverSettings s = car_settings(1);
  s.algorithm = "grid-cbs";
  CHECK_THROWS_WITH(solve(sc, s),
                    Catch::Contains("algorithm 'grid-cbs' does not plan cars; use cecbs, pp or auto"));
}
