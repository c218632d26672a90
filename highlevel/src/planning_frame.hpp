#pragma once
// The units the continuous solvers (CE-CBS, prioritized planning) plan in,
// internal to cecbs_highlevel.
//
// Lengths are in units of L, the largest covering radius among the agents;
// times in units of T = L / v, v the fastest agent's speed. Every coordinate
// (bounds, obstacles, starts, goals, polygon vertices) and radius is rounded
// to a grid of 2^-40 of the map's extent (its bounds' largest coordinate) in
// those units, speeds and the length- and time-valued settings to 40
// significant bits. Why: a scenario scaled as a whole by any factor reads in
// this frame as the same numbers to the last bit (its coordinates differ from
// the unscaled ones by a few ulps, which the rounding removes unless one lies
// within those ulps of a midpoint between two grid points, about one
// coordinate in a thousand), so the sampling planner takes the same decisions
// and returns the same plan scaled, with the same number of points. Dividing by a power of two would be exact
// but not invariant: a factor of 3 would give a different scene.
//
// The rounding moves an obstacle by at most half a grid step, which the
// low level's safety margin covers: the frame is used only when every
// agent's margin is at least kMarginSteps grid steps (the `auto` margin of
// 2e-7 R is, on maps within 8192 radii of the origin), and when the scenario in
// the frame still has every start and goal clear (the bounds are moved in by
// one step, so that a plan inside them is inside the user's). Otherwise the
// solvers plan in the scenario's own units (the identity frame).
//
// A scenario with a car plans in its own units: moving a car's first and last
// point to its exact start and goal would bend its first and last arcs by the
// rounding, and on a short arc that is a curvature beyond the validator's
// tolerance. (Its sampling takes the same draws scaled, so a scaled fleet of
// cars is still planned alike but for the last bits.)
//
// Plans come back scaled by L and T, their first and last points (and any
// wait there) at the agent's exact start and goal, and their times delayed
// where the rounding would make a segment faster than the agent's speed (by
// about a grid step over the agent's speed, well within the margin).

#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

class PlanningFrame {
 public:
  // The smallest safety margin, in grid steps, that lets a solve use the frame.
  static constexpr double kMarginSteps = 16.0;

  // `user` must pass check_scenario and outlive the frame.
  PlanningFrame(const Scenario& user, const SolverSettings& settings);

  const Scenario& scenario() const { return scenario_; }
  const SolverSettings& settings() const { return settings_; }

  // Maps a solve's plans (trajectories, splines, raw paths, trees; written by
  // fill_plans, in scenario order), its cost-valued counters and curve back to
  // the user's scenario, and recomputes the plans' costs from the mapped
  // trajectories.
  void restore(SolveResult& result) const;

  // The frame's units in the user's: a length, a time, and a cost (a time for
  // arrival times, with waits allowed, else a length).
  double length_unit() const { return length_; }
  double time_unit() const { return time_; }
  double cost_unit() const { return settings_.low.waiting == Waiting::Allowed ? time_ : length_; }

 private:
  Trajectory restored(const Trajectory& trajectory, int agent) const;

  const Scenario* user_;
  Scenario scenario_;
  SolverSettings settings_;
  double length_ = 1.0;
  double time_ = 1.0;
  bool scaled_ = false;
};

}  // namespace cecbs
