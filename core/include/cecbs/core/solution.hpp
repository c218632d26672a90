#pragma once
// A plan and what is known about how it was found. The YAML form is documented in
// README.md ("Solution format"); read_solution / write_solution in solution_io.hpp.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

// A clamped B-spline curve as plain data (degree, knot vector, control points),
// kept beside the dense schedule so users can re-evaluate the smooth curve.
struct SplineData {
  int degree = 3;
  std::vector<double> knots;
  std::vector<Vec2> control_points;
};

struct AgentPlan {
  std::string name;
  Trajectory trajectory;             // the dense timed polyline: the plan that is checked
  std::optional<SplineData> spline;  // the curve it was sampled from, if any
  std::vector<Vec2> raw_path;        // the low level's raw path, if kept (may be empty)
  // Whether the points' theta is part of the plan (agents with a heading,
  // Agent::has_heading): then every schedule point is written with its theta
  // and the reader requires it on every point; else theta is neither written
  // nor read (it stays 0).
  bool has_heading = false;
};

// What a plan's sum_of_costs sums over its agents.
enum class Objective {
  SumOfLengths,  // path lengths (agents never wait: the CE-CBS paper's model)
  Flowtime       // arrival times, each agent's last schedule time (agents may wait, as in CCBS)
};

// Time a trajectory spends standing still: the durations of its segments whose
// two points are at one position (turns in place included).
double standing_time(const Trajectory& trajectory);

// Time a trajectory loses moving slower than `speed`: over its segments that
// move, the duration less length / speed (a chord of a thinned curve keeps
// the time of the arc it replaces, trajectory.hpp). Not clamped at 0, so that
// the last time less the first is length / speed + standing_time + this, to
// rounding.
double slowdown_time(const Trajectory& trajectory, double speed);

// One point of an anytime solver's improvement curve: the plan's sum of costs
// from `time_s` seconds after the solve began.
struct CostPoint {
  double time_s = 0.0;
  double sum_of_costs = 0.0;
};

struct Solution {
  Status status = Status::InvalidInput;
  std::string message;  // human-readable detail (why not solved), may be empty
  // The objective (Objective): sum of lengths or of arrival times, and the
  // latest arrival time. Empty when unknown: a plan read from a file that
  // gives none (another planner's), or a solution without a plan (update_costs fills them).
  std::optional<double> sum_of_costs;
  std::optional<double> makespan;
  // The parts of the cost, when known (update_costs fills them; a file may omit them):
  std::optional<double> flowtime;        // sum of arrival times
  std::optional<double> sum_of_lengths;  // sum of path lengths
  std::optional<double> total_wait;      // time spent standing still, summed over the agents
  // Time lost moving slower than full speed, summed over the agents
  // (slowdown_time): an agent's arrival is its length / speed + its wait + this.
  std::optional<double> total_slowdown;
  double runtime_s = 0.0;
  std::optional<std::uint64_t> seed;
  // Further statistics in the order they are written (counters, timings, bounds).
  std::vector<std::pair<std::string, double>> counters;
  // An anytime solver's improvement curve: the first solution and every
  // improvement, in time order, each cost lower than the one before (empty for
  // the other solvers). Written as statistics.cost_curve, [[time_s, cost], ...].
  std::vector<CostPoint> cost_curve;
  // The settings used, as key -> YAML scalar text, in the order they are written.
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<AgentPlan> agents;

  // Index of the plan for this agent name, or -1.
  int find_agent(const std::string& name) const;
  // The value of the named entry of `counters`, if there is one.
  std::optional<double> counter(const std::string& name) const;
  // Recomputes sum_of_costs (for `objective`), makespan, flowtime,
  // sum_of_lengths and total_wait from the trajectories, and total_slowdown
  // when `speeds` gives each plan's agent's speed (in the order of `agents`;
  // otherwise it is left unknown).
  void update_costs(Objective objective = Objective::SumOfLengths, const std::vector<double>& speeds = {});
};

}  // namespace cecbs
