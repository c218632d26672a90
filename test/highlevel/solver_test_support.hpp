#pragma once
// Scenarios built in code and an independent exact check of plans, shared by the
// solver tests. The check uses only geometry of the collision module (segment
// clearance, pairwise first conflicts) and the constraint overlap kernel, never
// the planner's own validation.

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "solver.hpp"

#include "../support/disk_agent.hpp"

namespace cecbs::test {

// A solve's result and what white-box tests read beside it (solver.hpp): the
// node the constraint tree ended at and the units it planned in.
struct TracedResult : SolveResult, SolveTrace {};

inline TracedResult traced_solve(const Scenario& scenario, SolverSettings settings,
                                 const std::string& algorithm,
                                 const TerminationCondition& stop = TerminationCondition()) {
  settings.algorithm = algorithm;
  TracedResult out;
  static_cast<SolveResult&>(out) = solve_traced(scenario, settings, stop, std::nullopt, &out);
  return out;
}

// solve_cecbs, traced.
inline TracedResult traced_cecbs(const Scenario& scenario, const SolverSettings& settings,
                                 const TerminationCondition& stop = TerminationCondition()) {
  return traced_solve(scenario, settings, "cecbs", stop);
}

inline Agent make_agent(const std::string& name, Vec2 start, Vec2 goal, double r = 5.0, double speed = 1.0) {
  return disk_agent(name, start, goal, r, speed);
}

// Many agents with a large node budget: planning the root alone takes longer
// than the limits the tests use, so the search cannot finish before it is stopped.
inline Scenario crowded_room() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(300, 300)};
  s.map.obstacles = {{Vec2(100, 100), Vec2(200, 200)}};
  for (int k = 0; k < 12; ++k) {
    const double y = 15.0 + 22.0 * k;
    s.agents.push_back(make_agent("a" + std::to_string(k), {15, y}, {285, 285 - y}));
  }
  return s;
}

inline SolverSettings heavy_settings() {
  SolverSettings s;
  s.low.eta_max = 100000;
  s.low.eta_min = 50000;
  return s;
}

// Two agents swap corners through a 30-wide gap in a wall (radius 5):
//
//   200 +---------------------+
//       |                a0 G |  a1 S
//       |                     |
//   105 |########   ##########|
//    95 |########   ##########|   gap x in [85, 115]
//       |                     |
//       | a0 S                |  a1 G
//     0 +---------------------+ 200
inline Scenario swap_through_gap() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 200)};
  s.map.obstacles = {{Vec2(0, 95), Vec2(85, 105)}, {Vec2(115, 95), Vec2(200, 105)}};
  s.agents = {make_agent("a0", {30, 30}, {170, 170}), make_agent("a1", {170, 170}, {30, 30})};
  return s;
}

// Four agents cross an empty room; every straight line runs through the centre:
//
//            a0 S / a1 G
//                 |
//   a2 S ---------+--------- a3 S
//   a3 G          |          a2 G
//            a1 S / a0 G
inline Scenario four_crossing() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(200, 200)};
  s.agents = {make_agent("a0", {100, 180}, {100, 20}), make_agent("a1", {100, 20}, {100, 180}),
              make_agent("a2", {20, 100}, {180, 100}), make_agent("a3", {180, 100}, {20, 100})};
  return s;
}

// Two agents pass each other in a corridor of width 22.5 (4.5 radii):
//
//   100 +-----#############-----+
//       |     #############     |
// 61.25 |                       |
//       | a0 S ->       <- a1 S |
// 38.75 |                       |
//       |     #############     |
//     0 +-----#############-----+ 300
//             70          230
inline Scenario corridor() {
  Scenario s;
  s.map.bounds = {Vec2(0, 0), Vec2(300, 100)};
  s.map.obstacles = {{Vec2(70, 0), Vec2(230, 38.75)}, {Vec2(70, 61.25), Vec2(230, 100)}};
  s.agents = {make_agent("a0", {20, 50}, {280, 50}), make_agent("a1", {280, 50}, {20, 50})};
  return s;
}

// A generated 200 x 200 room with 4 boxes (sides 10-40) and `agents` disks of
// radius 5, for the prioritized planner's tests.
inline Scenario generated_room(std::uint64_t seed, int agents) {
  GeneratorSettings g;
  g.width = 200;
  g.height = 200;
  g.obstacles = 4;
  g.obstacle_min = 10;
  g.obstacle_max = 40;
  g.agents = agents;
  Rng rng(seed);
  return generate_scenario(g, rng, make_reachability_check());
}

// A scenario of data/ by name ("star3" reads data/star3.yaml).
inline Scenario bundled(const std::string& name) {
  return load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
}

inline SolverSettings quick_settings(std::uint64_t seed) {
  SolverSettings s;
  s.algorithm = "cecbs";  // what most cases here test; solve_pp and the others set their own
  s.high.seed = seed;
  s.high.time_limit_s = 120.0;  // a safety net only: these cases solve in well under a second
  s.low.eta_max = 1500;
  s.low.eta_min = 300;
  return s;
}

// The YAML text of one recorded setting, "" when the solution records none.
inline std::string setting(const Solution& solution, const std::string& key) {
  for (const auto& [k, v] : solution.settings)
    if (k == key) return v;
  return {};
}

// Everything wrong with a plan, checked exactly and independently of the planner.
inline std::vector<std::string> plan_problems(const Scenario& scenario, const Solution& solution,
                                              AtGoal at_goal) {
  std::vector<std::string> out;
  auto say = [&](const std::string& agent, const std::string& what) { out.push_back(agent + ": " + what); };
  if (solution.agents.size() != scenario.agents.size()) {
    say("plan", "wrong number of agents");
    return out;
  }
  const CollisionWorld world(scenario.map);
  for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
    const Agent& a = scenario.agents[k];
    const Trajectory& t = solution.agents[k].trajectory;
    if (solution.agents[k].name != a.name) say(a.name, "plan in the wrong order");
    if (t.empty() || t.check()) {
      say(a.name, "malformed trajectory");
      continue;
    }
    if (t.front().t != 0.0 || (t.front().p - a.start).norm() > 1e-9)
      say(a.name, "does not start at its start at t=0");
    if ((t.back().p - a.goal).norm() > 1e-9) say(a.name, "does not end at its goal");
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      const double len = (t[i + 1].p - t[i].p).norm();
      const double dt = t[i + 1].t - t[i].t;
      if (len > a.speed * dt * (1.0 + 1e-9) + 1e-12) {
        std::ostringstream msg;
        msg << "faster than its speed on segment " << i;
        say(a.name, msg.str());
      }
      if (!world.segment_clear(a.body, t[i].p, t[i + 1].p)) {
        std::ostringstream msg;
        msg << "segment " << i << " touches an obstacle or leaves the bounds";
        say(a.name, msg.str());
      }
    }
  }
  for (std::size_t i = 0; i < scenario.agents.size(); ++i)
    for (std::size_t j = i + 1; j < scenario.agents.size(); ++j)
      if (first_conflict(solution.agents[i].trajectory, scenario.agents[i].radius(),
                         solution.agents[j].trajectory, scenario.agents[j].radius(), at_goal))
        say(scenario.agents[i].name, "overlaps " + scenario.agents[j].name);
  // The objective of the plan's model: arrival times with waits, lengths without.
  const bool never = std::any_of(solution.settings.begin(), solution.settings.end(), [](const auto& kv) {
    return kv.first == "waiting" && kv.second == "never";
  });
  Solution measured = solution;
  measured.update_costs(never ? Objective::SumOfLengths : Objective::Flowtime);
  if (!solution.sum_of_costs ||
      std::abs(*measured.sum_of_costs - *solution.sum_of_costs) > 1e-6 * (1.0 + *measured.sum_of_costs))
    say("plan", "sum_of_costs differs from the objective measured on the schedules");
  // And the product's own validator agrees.
  for (const Violation& v : validate_plan(scenario, solution, at_goal).violations)
    say("validator", v.message);
  return out;
}

// Constraints of the solution node that agent k's final trajectory violates.
inline std::size_t violated_constraints(const TracedResult& r, AtGoal at_goal) {
  std::size_t bad = 0;
  for (std::size_t k = 0; k < r.solution.agents.size(); ++k) {
    const Trajectory& t = r.solution.agents[k].trajectory;
    for (const Constraint& c : r.final_node->constraints(static_cast<int>(k))) {
      bool hit = false;
      for (std::size_t i = 0; i + 1 < t.size() && !hit; ++i)
        hit = constraint_overlap(c, t[i].p, t[i].t, t[i + 1].p, t[i + 1].t).has_value();
      if (!hit && at_goal == AtGoal::Park) hit = parked_violates(c, t.back().p, t.end_time());
      if (hit) ++bad;
    }
  }
  return bad;
}

}  // namespace cecbs::test
