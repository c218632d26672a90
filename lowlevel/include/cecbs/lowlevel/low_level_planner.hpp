#pragma once
// The single-agent planner of CE-CBS: RRT* under constraints with the
// minimum-angle rule and its repairs, then B-spline smoothing, resampling and
// re-validation, retrying smoothing settings and then replanning with a smaller
// node budget (down to eta_min, then fresh samples at eta_min). The steps'
// headers named below (rrt_star.hpp, path_shortcut.hpp, angle_repair.hpp,
// motion_validator.hpp, wait_timing.hpp, timed_shortcut.hpp) are internal to
// cecbs_lowlevel, in lowlevel/src/.
//
// One call, in order (Janovska & Surynek, "Path validation" and "Path
// smoothing"):
//   0. The cheapest plan first (with settings.guide): when the agent's guide
//      (guide.hpp) is clear of its constraints at full speed, or with waits
//      can be timed to arrive within 1 % of that, it is the raw path, and
//      steps 2-4 follow without sampling; if they fail, step 1 begins.
//   1. RRT* with budget eta (rrt_star.hpp); eta starts at settings.eta_max.
//      With settings.guide the tree is first seeded with the agent's guide
//      (guide.hpp) and part of the samples are drawn about it.
//   2. Shortcutting of its path (path_shortcut.hpp): vertex elimination,
//      random shortcuts and corner cutting, each change validated exactly with
//      the new times.
//   3. The minimum-angle rule and its repair (angle_repair.hpp): remove, move.
//   4. Smoothing: PathSmoother::smooth(raw, attempt) for each attempt in turn,
//      the dense polyline time-stamped at the agent's speed and validated
//      (MotionValidator::trajectory_valid); the first that passes is the result.
//   5. When the repair fails or no smoothing attempt passes: replan from 1
//      with eta <- max(floor, eta * eta_step), floor = eta_min at first; once at
//      the floor, replan there with fresh samples up to settings.max_replans
//      times. When RRT* finds no path at all, the budget doubles instead (up
//      to settings.budget_cap(), or for an agent with constraints up to
//      min(cap, 2 eta_max): there a failure mostly means the constraints leave
//      no way, and a larger tree rarely helps; the floor becomes that budget, and the guide's
//      sampling tube doubles its width); a search at the cap that finds no path
//      ends the call. The call then ends Infeasible, or, with
//      settings.accept_raw_fallback, Solved with the shortest valid raw path
//      seen (resampled, spline = nullopt).
// Steps 1-3 work with the body inflated by safety_margin + smoothing_clearance
// (low_level_settings.hpp), so the smoothed curve has room to cut corners; step
// 4 validates with safety_margin alone. When RRT* finds no path with the
// clearance, the same budget is searched once more without it (a replan), and
// the call goes on without it.
// `stop` is checked inside every loop; when it fires the call ends with its
// reason (Timeout, Cancelled, ...) and an empty trajectory.
//
// With waits (settings.waiting = Allowed) and constraints to keep, step 1 is
// safe-interval RRT*, steps 2-3 shortcut and repair the raw path as a
// geometric guide that is kept only if fastest_timing (wait_timing.hpp) can
// time it (timed_shortcut.hpp; each change of the angle repair must keep it
// timeable, and the search's own path is repaired when both shortcuts fail), and step 4 times each smoothed
// curve the same way, with waits at its points where the motion ahead is blocked; the first valid curve that
// arrives no later than its raw path wins, else the earliest valid one. An agent without constraints is
// planned as without waits.
//
// Guarantee: a result with status Solved has a trajectory that starts at
// the agent's start at t=0, ends at its goal, moves at exactly the agent's speed
// (or, with waits, stands still between two points at one position, and see
// below for the chords of a curve),
// keeps the body (inflated by the safety margin) clear of obstacles and inside
// the bounds, violates none of the given constraints, and (AtGoal::Park) its
// parked tail violates none either. Its raw_path satisfies the minimum angle.
// Its points are those the curve needs: each plan is validated densely sampled
// (points at most 1 / samples_per_unit apart) and then thinned (trajectory.hpp)
// to the points where the curve turns, within 1 / (20 samples_per_unit) of the
// dense sampling, and validated again (else the dense one is kept); straight
// stretches are one segment, so the point count does not depend on the unit.
// Without waits the thinned path is timed at the agent's speed; with waits its
// points keep the dense plan's times, so a chord that replaces an arc takes the
// arc's time and moves slower than the speed by the chord's shortfall. When
// start == goal (and staying is valid) the trajectory is that one point, with
// spline = nullopt.
// The same settings, inputs and rng state give the same result bit for bit.
//
// Shapes (motion_validator.hpp). An agent with a heading is planned
// with its real body: raw edges translate with their heading, a Tangent agent
// turns in place at raw vertices (checked against obstacles). Its trajectory
// carries headings (TimedPoint::theta): the smoothed curve's tangent
// directions, unwrapped (HeadingMode::Tangent), or Agent::theta throughout
// (HeadingMode::Fixed), and is validated with the body at those poses against
// obstacles and constraints. Since a raw path with turns in place is no timed
// plan, accept_raw_fallback does not apply to Tangent agents: their result is
// always a smoothed curve (or a failure). A start == goal plan of one point has
// heading 0 (Tangent) or Agent::theta (Fixed).
//
// Cars (Agent::is_car(), kinematics.hpp) have a low level of their own
// (lowlevel/src/car_planner.hpp): RRT* in (x, y, heading) with Dubins /
// Reeds-Shepp steering, its path timed with waits against the constraints and
// moving bodies, every check along the arcs. Steps 0-5 above do not apply; its
// result's trajectory is a car's schedule (Trajectory::Segments::Arcs), with
// spline = nullopt.

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/guide.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"
#include "cecbs/smoothing/smoothing_settings.hpp"

namespace cecbs {

struct LowLevelStats {
  std::uint64_t rrt_runs = 0;       // RRT* searches (1 + replans)
  std::uint64_t replans = 0;        // searches after the first
  std::uint64_t nodes_sampled = 0;  // RRT* nodes added, over all runs
  std::uint64_t smoothing_tries = 0;
  std::uint64_t angle_repairs = 0;   // vertices removed or moved by the minimum-angle repair
  std::uint64_t raw_fallbacks = 0;   // calls solved with the unsmoothed raw path (accept_raw_fallback)
  std::uint64_t budget_growths = 0;  // budgets doubled because RRT* found no path
  std::uint64_t guide_plans = 0;     // calls solved by the guide itself, without sampling
  double rrt_time_s = 0.0;
  double repair_time_s = 0.0;     // shortcutting and angle repair
  double smoothing_time_s = 0.0;  // fitting, resampling and re-validation

  LowLevelStats& operator+=(const LowLevelStats& o);
};

struct LowLevelResult {
  Status status = Status::Infeasible;  // Solved, Timeout, Cancelled or Infeasible
  Trajectory trajectory;               // dense, timed from t=0 (empty unless Solved)
  std::vector<Vec2> raw_path;          // RRT* path after shortcutting and angle repair
  std::optional<SplineData> spline;    // the curve the trajectory was sampled from (nullopt: raw fallback)
  double length = 0.0;                 // trajectory length
  LowLevelStats stats;
  // Last RRT* tree, if keep_tree (the guide's edges when step 0 planned without a tree).
  std::vector<std::pair<Vec2, Vec2>> tree_edges;
};

// The schedule with its times rounded up where a segment is faster than
// `speed` in floating point, as the validator measures it (length <= speed x
// dt). Times summed from lengths / speed can land a few ulps short, which on a
// segment far shorter than the clock is a real excess (3e-7 long at t = 200,
// where one ulp of t is 3e-14, is 1e-7 too fast). When some segment is too
// fast by more than 1e-12 of its length, every point whose segment is too fast
// by rounding (up to 64 ulps) moves later until it is not, and the rest of the
// schedule with it; otherwise, and for a larger excess (a real error, left for
// the validator to report), the schedule is returned as it is. Used on every
// plan the low level returns.
Trajectory speed_kept(Trajectory trajectory, double speed);

class LowLevelPlanner {
 public:
  // Throws std::invalid_argument if either settings struct does not validate.
  LowLevelPlanner(const CollisionWorld& world, LowLevelSettings settings, SmoothingSettings smoothing,
                  AtGoal at_goal = AtGoal::Park);

  // Plans `agent` under `constraints`, all of which are taken as this agent's
  // (the caller selects them). Deterministic for a given rng state. Checks
  // `stop` inside its loops. Throws std::invalid_argument if agent.speed is not
  // finite and > 0.
  LowLevelResult plan(const Agent& agent, const std::vector<Constraint>& constraints, Rng& rng,
                      const TerminationCondition& stop) const;
  // The same with the agents of `others` that have a trajectory, except
  // `self` (the agent's own index there, -1 for none), as moving obstacles
  // (moving_bodies.hpp): the same plan as with their trajectory_constraint's
  // appended to `constraints`. `others` may be null.
  LowLevelResult plan(const Agent& agent, const std::vector<Constraint>& constraints,
                      const MovingBodies* others, int self, Rng& rng, const TerminationCondition& stop) const;

  // The same, for the agent with index `agent_index` in a scenario: only the
  // constraints with Constraint::agent == agent_index are used, the others are
  // ignored.
  LowLevelResult plan(int agent_index, const Agent& agent, const std::vector<Constraint>& constraints,
                      Rng& rng, const TerminationCondition& stop) const;

  const LowLevelSettings& settings() const { return settings_; }
  const SmoothingSettings& smoothing() const { return smoothing_; }

  // A planner of the same world, smoothing and goal rule with other low-level
  // settings, sharing this one's guides. Throws std::invalid_argument if
  // `settings` does not validate.
  LowLevelPlanner with_settings(LowLevelSettings settings) const;

 private:
  const CollisionWorld* world_;
  LowLevelSettings settings_;
  SmoothingSettings smoothing_;
  AtGoal at_goal_;
  // The agents' guides (guide.hpp), shared by copies of the planner and by
  // calls on two threads.
  std::shared_ptr<GuideCache> guides_;
  // The map as a car's checks take it (lowlevel/src/car_planner.hpp), made
  // when the first car is planned and shared like the guides.
  std::shared_ptr<struct CarWorldCache> car_worlds_;
};

}  // namespace cecbs
