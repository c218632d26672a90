#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "grid_cbs_internal.hpp"
#include "solver_checks.hpp"

#include "../support/disk_agent.hpp"

using namespace cecbs;
using cecbs::test::counter;

namespace {

Agent agent(const std::string& name, Vec2 start, Vec2 goal, double r = 0.25, double speed = 1.0) {
  return test::disk_agent(name, start, goal, r, speed);
}

Scenario scene(double w, double h, std::vector<Rect> obstacles, std::vector<Agent> agents) {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(w, h)};
  s.map.obstacles.assign(obstacles.begin(), obstacles.end());
  s.agents = std::move(agents);
  return s;
}

// The corridor with a side pocket (cells of side 1):
//
//   2 +---+---+---+---+---+
//     |###|###| P |###|###|
//   1 +---+---+---+---+---+
//     | A |   |   |   | B |     A: (0.5, 0.5) -> (4.5, 0.5), B the reverse
//   0 +---+---+---+---+---+
//     0   1   2   3   4   5
Scenario pocket(double speed_b = 1.0) {
  return scene(5, 2, {{Vec2(0, 1), Vec2(2, 2)}, {Vec2(3, 1), Vec2(5, 2)}},
               {agent("A", {0.5, 0.5}, {4.5, 0.5}), agent("B", {4.5, 0.5}, {0.5, 0.5}, 0.25, speed_b)});
}

std::string setting(const Solution& s, const std::string& name) {
  for (const auto& [key, value] : s.settings)
    if (key == name) return value;
  FAIL("no setting " << name);
  return "";
}

// Grid-clock cells of a plan whose starts and goals are cell centres (cell 1,
// origin 0): point k of the trajectory is the agent's cell at step k.
std::vector<std::vector<Vec2>> steps_of(const Solution& s) {
  std::vector<std::vector<Vec2>> out;
  for (const AgentPlan& a : s.agents) {
    std::vector<Vec2> cells;
    for (const TimedPoint& p : a.trajectory.points()) cells.push_back(p.p);
    out.push_back(cells);
  }
  return out;
}

// Independent: two points moving linearly a0 -> a1 and b0 -> b1 during one step meet?
bool meet(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 d0 = a0 - b0;
  const Vec2 dd = (a1 - a0) - (b1 - b0);
  if (dd.squaredNorm() == 0.0) return d0.squaredNorm() == 0.0;
  if (std::abs(d0.x() * dd.y() - d0.y() * dd.x()) > 1e-12) return false;
  const double s = -d0.dot(dd) / dd.squaredNorm();
  return s >= 0.0 && s <= 1.0;
}

// No two agents meet on the grid clock: each step every pair is checked for meeting.
void check_grid_timeline(const Solution& s) {
  const auto steps = steps_of(s);
  std::size_t horizon = 0;
  for (const auto& c : steps) horizon = std::max(horizon, c.size());
  auto at = [](const std::vector<Vec2>& c, std::size_t t) { return t < c.size() ? c[t] : c.back(); };
  for (std::size_t i = 0; i < steps.size(); ++i)
    for (std::size_t j = i + 1; j < steps.size(); ++j)
      for (std::size_t t = 0; t < horizon; ++t) {
        INFO(s.agents[i].name << " and " << s.agents[j].name << " at step " << t);
        CHECK_FALSE(meet(at(steps[i], t), at(steps[i], t + 1), at(steps[j], t), at(steps[j], t + 1)));
      }
}

using test::same_plans;

}  // namespace

TEST_CASE("solve_grid_cbs: the corridor with a side pocket", "[grid_cbs]") {
  // By hand (see test_grid_cbs_search.cpp): objective 11 = 10 moves + 1 wait; the
  // written sum of costs is the path length, 10.
  const Scenario s = pocket();
  const SolveResult r = solve_grid_cbs(s, SolverSettings{});
  REQUIRE(r.solution.status == Status::Solved);
  CHECK(counter(r.solution, "grid_cbs_objective") == Approx(11.0));
  CHECK(r.solution.sum_of_costs.value() == Approx(10.0));
  check_grid_timeline(r.solution);
  // All moves are straight and speed 1, so the written timeline is the grid clock:
  // the validator accepts the plan as it is (bodies of radius 0.25 never meet).
  const ValidationReport report = validate_plan(s, r.solution);
  for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
  CHECK(report.valid());
  CHECK(r.stats.expanded >= 1);
  CHECK(counter(r.solution, "high_level_expanded") == static_cast<double>(r.stats.expanded));
  CHECK(counter(r.solution, "grid_cells") == 10.0);
  CHECK(counter(r.solution, "grid_blocked_cells") == 4.0);
  CHECK(setting(r.solution, "algorithm") == "grid-cbs");
  CHECK(setting(r.solution, "cell") == "1");
  CHECK(setting(r.solution, "inflate") == "false");
  CHECK(setting(r.solution, "at_goal") == "park");
  CHECK(r.solution.settings.size() == 6);  // the search's settings and the grid's: what grid CBS reads
  CHECK_FALSE(r.solution.seed);
}

TEST_CASE("solve_grid_cbs: two agents crossing - one agent around a wall", "[grid_cbs]") {
  // Crossing in a 5 x 5 room through (2.5, 2.5): optimum 6 + 2 sqrt(2), no waits.
  const Scenario cross =
      scene(5, 5, {}, {agent("A", {0.5, 2.5}, {4.5, 2.5}), agent("B", {2.5, 0.5}, {2.5, 4.5})});
  const SolveResult rc = solve_grid_cbs(cross, SolverSettings{});
  REQUIRE(rc.solution.status == Status::Solved);
  CHECK(counter(rc.solution, "grid_cbs_objective") == Approx(6 + 2 * std::numbers::sqrt2));
  CHECK(rc.solution.sum_of_costs.value() == Approx(6 + 2 * std::numbers::sqrt2));
  check_grid_timeline(rc.solution);
  // Around the wall [3, 4] x [0, 4] of a 7 x 5 room (see test_grid_cbs_astar.cpp):
  // octile legs (1 diag + 2) + 2 + (1 diag + 2), in length units of cell 1.
  //
  //   5 +---------------+
  //     | . . . . . . . |
  //   4 |       #       |
  //     |  S    #    G  |
  //   0 +-------#-------+ 7
  const Scenario wall = scene(7, 5, {{Vec2(3, 0), Vec2(4, 4)}}, {agent("A", {1.5, 1.5}, {5.5, 1.5})});
  const SolveResult rw = solve_grid_cbs(wall, SolverSettings{});
  REQUIRE(rw.solution.status == Status::Solved);
  CHECK(rw.solution.sum_of_costs.value() == Approx(6 + 2 * std::numbers::sqrt2));
  CHECK(validate_plan(wall, rw.solution).valid());
}

TEST_CASE("solve_grid_cbs: output conversion at the agent's speed", "[grid_cbs]") {
  SECTION("waits are pauses of cell / speed, moves take length / speed") {
    const Scenario s = pocket(2.0);
    const SolveResult r = solve_grid_cbs(s, SolverSettings{});
    REQUIRE(r.solution.status == Status::Solved);
    for (std::size_t k = 0; k < s.agents.size(); ++k) {
      const auto& pts = r.solution.agents[k].trajectory.points();
      const double v = s.agents[k].speed;
      CHECK(pts.front().t == 0.0);
      CHECK(pts.front().p == s.agents[k].start);
      CHECK(pts.back().p == s.agents[k].goal);
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const double len = (pts[i].p - pts[i - 1].p).norm();
        const double dt = pts[i].t - pts[i - 1].t;
        CHECK(dt == Approx(len > 0 ? len / v : 1.0 / v));
      }
    }
    // B now runs ahead of the grid clock, so bodies may touch; nothing else may be wrong.
    for (const Violation& v : validate_plan(s, r.solution).violations)
      CHECK(v.kind == Violation::Kind::AgentOverlap);
  }
  SECTION("exact start and goal off the cell centres") {
    // Cell 2 on a 6 x 2 room; A from (0.3, 1.6) in cell (0, 0) to (5.1, 0.4) in cell (2, 0).
    const Scenario s = scene(6, 2, {}, {agent("A", {0.3, 1.6}, {5.1, 0.4})});
    SolverSettings gs;
    gs.grid.cell = 2.0;
    const SolveResult r = solve_grid_cbs(s, gs);
    REQUIRE(r.solution.status == Status::Solved);
    const auto& pts = r.solution.agents[0].trajectory.points();
    REQUIRE(pts.size() == 5);  // start, centres (1, 1), (3, 1), (5, 1), goal
    CHECK(pts[1].p == Vec2(1, 1));
    CHECK(pts[3].p == Vec2(5, 1));
    CHECK(pts[4].p == Vec2(5.1, 0.4));
    CHECK(r.solution.sum_of_costs.value() ==
          Approx((Vec2(1, 1) - Vec2(0.3, 1.6)).norm() + 4.0 + (Vec2(5.1, 0.4) - Vec2(5, 1)).norm()));
    CHECK(counter(r.solution, "grid_cbs_objective") == Approx(4.0));
    CHECK(validate_plan(s, r.solution).valid());
  }
}

TEST_CASE("solve_grid_cbs: infeasible cases say why", "[grid_cbs]") {
  auto message = [](const Scenario& s, SolverSettings gs = {}) {
    const SolveResult r = solve_grid_cbs(s, gs);
    CHECK(r.solution.status == Status::Infeasible);
    CHECK(r.solution.agents.empty());
    return r.solution.message;
  };
  // A full-height wall between start and goal:  S | G
  CHECK(
      message(scene(5, 3, {{Vec2(2, 0), Vec2(3, 3)}}, {agent("a0", {0.5, 1.5}, {4.5, 1.5})})) ==
      "agent 'a0': its goal cell (4, 1) cannot be reached from its start cell (0, 1) on the 8-connected grid "
      "of cell 1");
  // A start in the strip beyond the last whole column (bounds 5.5 wide, cell 1).
  CHECK(message(scene(5.5, 1, {}, {agent("a0", {5.2, 0.5}, {0.5, 0.5})})) ==
        "agent 'a0': start [5.2, 0.5] lies outside the grid (5 x 1 cells of side 1 from [0, 0])");
  // With cell 2, an obstacle corner reaches into the start's cell [2, 4] x [2, 4].
  SolverSettings two;
  two.grid.cell = 2.0;
  CHECK(message(scene(10, 10, {{Vec2(3, 3), Vec2(5, 5)}}, {agent("a0", {2.2, 2.2}, {9, 9})}), two) ==
        "agent 'a0': start [2.2, 2.2] lies in grid cell (1, 1), which an obstacle reaches into");
  CHECK(message(scene(4, 4, {}, {agent("a0", {0.5, 0.5}, {3.5, 3.5}), agent("a1", {1.5, 1.5}, {0.5, 3.5})}),
                two) == "agents 'a0' and 'a1' start in the same grid cell (0, 0); use a smaller cell");
  CHECK(message(scene(4, 4, {}, {agent("a0", {0.5, 0.5}, {3.5, 3.5}), agent("a1", {3.5, 0.5}, {2.5, 2.5})}),
                two) ==
        "agents 'a0' and 'a1' have their goals in the same grid cell (1, 1); use a smaller cell");
  // With inflate, the centre (1, 1) of the start's cell is closer than r = 1.2 to the bounds.
  SolverSettings inflate_two = two;
  inflate_two.grid.inflate = true;
  CHECK(message(scene(10, 10, {}, {agent("a0", {1.5, 1.5}, {5, 5}, 1.2)}), inflate_two) ==
        "agent 'a0': start [1.5, 1.5] lies in grid cell (0, 0), blocked for its body (inflate, r=1.2): the "
        "centre is "
        "within r of an obstacle or closer than r to the bounds");
}

TEST_CASE("solve_grid_cbs: inflate keeps bodies off the obstacles", "[grid_cbs]") {
  // A wall at x in [3, 4] with a one-cell gap at y in [2, 3]; the gap cell's centre
  // is 0.5 from the wall.
  //
  //   5 +------+#+------+
  //     |      |#|      |
  //   3 |      +-+      |
  //     |  S    gap   G |
  //   2 |      +-+      |
  //     |      |#|      |
  //   0 +------+#+------+ 7
  auto gap = [](double r) {
    return scene(7, 5, {{Vec2(3, 0), Vec2(4, 2)}, {Vec2(3, 3), Vec2(4, 5)}},
                 {agent("a0", {1.5, 2.5}, {5.5, 2.5}, r)});
  };
  SolverSettings inflate;
  inflate.grid.inflate = true;
  SECTION("a body that fits goes through, clear of the wall") {
    const SolveResult r = solve_grid_cbs(gap(0.4), inflate);
    REQUIRE(r.solution.status == Status::Solved);
    CHECK(r.solution.sum_of_costs.value() == Approx(4.0));
    CHECK(validate_plan(gap(0.4), r.solution).valid());
    CHECK(setting(r.solution, "inflate") == "true");
  }
  SECTION("a body that does not fit: infeasible with inflate, through the wall without") {
    const SolveResult r = solve_grid_cbs(gap(0.6), inflate);
    CHECK(r.solution.status == Status::Infeasible);
    CHECK(r.solution.message ==
          "agent 'a0': its goal cell (5, 2) cannot be reached from its start cell (1, 2) on the 8-connected "
          "grid "
          "of cell 1 (inflated)");
    const SolveResult plain = solve_grid_cbs(gap(0.6), SolverSettings{});
    REQUIRE(plain.solution.status == Status::Solved);
    const ValidationReport report = validate_plan(gap(0.6), plain.solution);
    REQUIRE_FALSE(report.valid());  // bodies ignored: the honest caveat of the header
    CHECK(report.violations.front().kind == Violation::Kind::ObstacleContact);
  }
}

TEST_CASE("solve_grid_cbs: random scenes, validated - deterministic", "[grid_cbs]") {
  // Plans on random maps: legal paths at legal speeds, exact start and goal, true
  // lengths; only body contacts may remain (agents are not checked against each
  // other), and with inflate nothing touches an obstacle or leaves the bounds.
  GeneratorSettings gen;
  gen.width = 24;
  gen.height = 18;
  gen.obstacles = 8;
  gen.obstacle_min = 1;
  gen.obstacle_max = 4;
  gen.agents = 5;
  gen.radius_min = 0.2;
  gen.radius_max = 0.35;
  const auto reachable = [](const Map& m, const Agent& a) {
    const GridCbsMap g = GridCbsMap::build(m, 1.0, a.radius());
    const auto s = g.cell_of(a.start), e = g.cell_of(a.goal);
    return s && e && grid_reachable(g, *s, *e);
  };
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Rng rng(seed);
    const Scenario s = generate_scenario(gen, rng, reachable);
    for (const bool inflate : {false, true}) {
      SolverSettings gs;
      gs.grid.inflate = inflate;
      gs.high.node_limit = 2000;
      const SolveResult r = solve_grid_cbs(s, gs);
      INFO("seed " << seed << " inflate " << inflate << ": " << r.solution.message);
      if (r.solution.status != Status::Solved) {
        CHECK((r.solution.status == Status::Infeasible || r.solution.status == Status::NodeLimit));
        continue;
      }
      ++solved;
      for (const Violation& v : validate_plan(s, r.solution).violations) {
        INFO(v.message);
        using K = Violation::Kind;
        const bool body_ignored = v.kind == K::ObstacleContact || v.kind == K::OutOfBounds;
        CHECK((v.kind == K::AgentOverlap || (!inflate && body_ignored)));
      }
      CHECK(counter(r.solution, "grid_cbs_objective") > 0.0);
      CHECK(same_plans(r.solution, solve_grid_cbs(s, gs).solution));
    }
  }
  CHECK(solved >= 10);
}

TEST_CASE("solve_grid_cbs: limits and bad input", "[grid_cbs]") {
  const Scenario s = pocket();
  SolverSettings gs;
  SECTION("node limit") {
    gs.high.node_limit = 1;
    const SolveResult r = solve_grid_cbs(s, gs);
    CHECK(r.solution.status == Status::NodeLimit);
    CHECK(r.solution.message.rfind("grid CBS stopped (node_limit) after 1 expansions", 0) == 0);
    CHECK(r.solution.agents.empty());
  }
  SECTION("time limit") {
    gs.high.time_limit_s = 1e-9;
    CHECK(solve_grid_cbs(s, gs).solution.status == Status::Timeout);
  }
  SECTION("cancel") {
    auto flag = std::make_shared<std::atomic<bool>>(true);
    CHECK(solve_grid_cbs(s, gs, TerminationCondition::cancel_flag(flag)).solution.status ==
          Status::Cancelled);
  }
  SECTION("settings") {
    gs.grid.cell = -1;
    CHECK_THROWS_WITH(solve_grid_cbs(s, gs), "grid setting 'cell' must be finite and > 0 (got -1)");
    gs.grid.cell = 1;
    gs.high.time_limit_s = std::nan("");
    CHECK_THROWS_WITH(gs.validate(),
                      "high-level setting 'time_limit' must be > 0 seconds (.inf = none) (got nan)");
    gs.high.time_limit_s = 1;
    gs.high.node_limit = 0;
    CHECK_THROWS_WITH(gs.validate(), "high-level setting 'node_limit' must be at least 1 (got 0)");
    gs.high.node_limit = 1;
    gs.high.time_limit_s = std::numeric_limits<double>::infinity();
    CHECK_NOTHROW(gs.validate());
    gs.high.at_goal = AtGoal::Vanish;
    CHECK_THROWS_WITH(solve_grid_cbs(s, gs),
                      "grid-cbs plans park at their goals; --at-goal vanish is not supported");
    gs.high.at_goal = AtGoal::Park;
    gs.high.time_limit_s = 60;
    gs.lns.anytime = true;
    CHECK_THROWS_WITH(solve_grid_cbs(s, gs),
                      "--anytime (planner.anytime) applies only to --algorithm auto, cecbs and pp");
  }
  SECTION("scenario and grid") {
    Scenario none = s;
    none.agents.clear();
    CHECK_THROWS_WITH(solve_grid_cbs(none, gs), Catch::Matchers::StartsWith("check_scenario:"));
    gs.grid.cell = 1e-4;
    CHECK_THROWS_WITH(solve_grid_cbs(s, gs),
                      "grid: cell 0.0001 gives 50000 x 20000 cells, more than 33554432; use a larger cell");
  }
  SECTION("a body that is not a disk") {
    Scenario boxed = s;
    boxed.agents[0].body =
        Body::polygon({Vec2(-0.3, -0.2), Vec2(0.3, -0.2), Vec2(0.3, 0.2), Vec2(-0.3, 0.2)});
    CHECK_THROWS_WITH(solve_grid_cbs(boxed, gs),
                      Catch::Matchers::StartsWith("grid CBS plans disks only: agent '" +
                                                  boxed.agents[0].name + "' has a polygon("));
  }
}

TEST_CASE("solve_grid_cbs: the shipped 4 x 4 rooms", "[grid_cbs]") {
  // Cells of 1, agents at cell centres swapping corners, with and without the 2 x 1
  // obstacle (which blocks exactly its two cells).
  for (const char* name :
       {"room4x4_2", "room4x4_3", "room4x4_4", "room4x4_obstacle_2", "room4x4_obstacle_3"}) {
    INFO(name);
    const Scenario s = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
    const SolveResult r = solve_grid_cbs(s, SolverSettings{});
    REQUIRE(r.solution.status == Status::Solved);
    check_grid_timeline(r.solution);
    // Each agent needs at least its octile distance 3 sqrt(2) corner to corner.
    CHECK(counter(r.solution, "grid_cbs_objective") >= s.agents.size() * 3 * std::numbers::sqrt2 - 1e-9);
    CHECK(r.solution.sum_of_costs <= counter(r.solution, "grid_cbs_objective") + 1e-9);
  }
}
