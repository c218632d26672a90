#pragma once
// The independent validator: checks any plan for a scenario exactly, whoever
// made it. It uses only the scenario, the plan's timed polylines and the exact
// geometric checks of this module (no planner code):
//  - every scenario agent has a schedule, and no schedule names an unknown agent;
//  - each schedule is well formed (finite, time never decreases, no jump in zero time),
//    starts at t = 0 at the agent's start and ends at its goal;
//  - no segment is faster than the agent's speed;
//  - the body stays inside the bounds and touches no obstacle, along every segment;
//  - no two bodies overlap at any instant (closer than r_i + r_j), parked agents included
//    (or gone, with AtGoal::Vanish);
//  - the reported sum_of_costs equals the measured objective: the sum of the
//    arrival times (each schedule's last time) when the plan's settings say
//    `waiting: allowed`, of the path lengths for `waiting: never`, either one
//    when the setting is absent (a plan from another planner); flowtime,
//    sum_of_lengths, total_wait (time standing still) and total_slowdown
//    (time lost below full speed), where reported, equal the measured ones.
// Bodies with a heading (polygons) are checked as they are, at the schedule's
// thetas: at every point the outline lies in the bounds; every segment is
// CollisionWorld::motion_clear (position and heading linear along it); pairs
// go through ConflictDetector with bodies (first_conflict's shaped overload);
// and the heading rules hold (WrongHeading): the plan carries theta; a fixed
// heading never changes (within tol.fixed_heading); a tangent heading turns
// only over time (no change of theta in zero time) and on every segment
// longer than 1e-9 of the body's covering radius (kUndirectedChordRadii,
// body.hpp) the direction of motion is within tol.heading_deg of the heading
// at both ends.
// Cars (kinematics.hpp) have schedules of arcs (Trajectory::Segments::Arcs) and
// their own rules (CarMotion): the schedule starts at the start heading and
// ends at the goal heading when one is given (within tol.car_heading, modulo
// 2 pi); no segment turns in place; every moving segment's arc leaves along the
// heading (forward) or against it (reverse, only with kinematics.reverse), so
// the path has no kink and no sideways step (within tol.car_heading, on chords
// longer than 1e-9 of the covering radius); its curvature is at most
// 1 / turning_radius (relative tol.speed_rel); its speed is measured along the
// arc. A car's body is checked against obstacles along the arc
// (CollisionWorld::arc_motion_clear) and against every other agent by
// first_schedule_contact (shaped_motion.hpp), both to the contact tolerance of
// shaped_motion.hpp; pairs without a car go through ConflictDetector as above.
// Tolerances (ValidationTolerances) apply only to equalities of reported numbers
// (start/goal positions, speed, cost, headings); obstacle and agent checks are
// exact for disks and translating polygons, and hold to the contact tolerance
// of shaped_motion.hpp for turning polygons and pairs with a polygon.

#include <optional>
#include <string>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"

namespace cecbs {

struct ValidationTolerances {
  double position = 1e-6;   // start/goal match [length units]
  double speed_rel = 1e-9;  // relative excess over the agent's speed per segment
  double cost_rel = 1e-6;   // relative difference of reported vs measured sum_of_costs
  // Tangent headings: largest angle between a segment's direction of motion
  // and the body's heading at its ends [degrees]. Smoothed plans sample the
  // curve's tangent at every point, so a chord deviates from its end tangents
  // by about half the turn between them; 10 degrees leaves room for the
  // sampling while still catching a body that slides sideways or backwards.
  double heading_deg = 10.0;
  double fixed_heading = 1e-9;  // Fixed headings: |theta - Agent::theta| [rad]
  // Cars: the direction of travel against the heading, and the start and goal
  // headings [rad]. A car's schedule follows its curve exactly, so only
  // rounding separates them.
  double car_heading = 1e-6;
};

struct Violation {
  enum class Kind {
    MissingAgent,
    UnknownAgent,
    MalformedSchedule,
    WrongStart,
    WrongGoal,
    TooFast,
    OutOfBounds,
    ObstacleContact,
    AgentOverlap,
    CostMismatch,
    WrongHeading,
    CarMotion
  };
  Kind kind;
  std::string agent;    // the agent concerned ("" for plan-wide problems)
  std::string other;    // the other agent for AgentOverlap
  double t = 0.0;       // time of the violation (segment start for segment problems)
  Vec2 position{0, 0};  // where (the agent's position at t)
  int obstacle = -1;    // obstacle index for ObstacleContact
  std::string message;  // one line, complete (names agents, time, position, obstacle)
};

// The kind's snake_case name (as the validator's reports and pictures name it).
const char* to_string(Violation::Kind kind);

// True for the kinds that happen to one agent at a time and place (Violation::t
// and position mean something); false for the plan-wide ones (a missing or
// unknown agent, a malformed schedule, a cost mismatch), whose t and position
// are left at 0.
bool has_place(Violation::Kind kind);

struct ValidationReport {
  std::vector<Violation> violations;
  std::optional<Conflict> first_conflict;  // earliest agent overlap, indices into scenario agents
  bool valid() const { return violations.empty(); }
};

ValidationReport validate_plan(const Scenario& scenario, const Solution& solution,
                               AtGoal at_goal = AtGoal::Park, const ValidationTolerances& tol = {});

// The at_goal mode a solution's settings name: "park" or "vanish", Park when the
// setting is absent. Any other value throws InputError at `source` (the
// solution's file), field "settings.at_goal": guessing park for a typo would
// validate the plan under rules its planner did not use.
AtGoal solution_at_goal(const Solution& solution, const std::string& source);

}  // namespace cecbs
