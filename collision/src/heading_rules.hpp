#pragma once
// Private to cecbs_collision: the validator's heading rules (plan_validator.hpp).

#include <optional>
#include <string>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/solution.hpp"

namespace cecbs::detail {

struct HeadingProblem {
  double t = 0.0;
  Vec2 p{0.0, 0.0};
  std::string message;  // complete, naming the agent
};

// The first violation of the heading rules by a well-formed schedule of an
// agent with a heading (nullopt for disks):
//  - the plan carries theta (AgentPlan::has_heading);
//  - Fixed: every theta is within tol.fixed_heading [rad] of Agent::theta;
//  - Tangent: on every segment longer than kUndirectedChordRadii (body.hpp)
//    times the body's covering radius the direction of motion is
//    within tol.heading_deg of the heading at both ends (the heading is
//    linear along the segment, so the ends are its extremes); the body turns
//    only over time: a change of theta between two points of equal time is a
//    violation (a turn in zero time).
std::optional<HeadingProblem> find_heading_problem(const Agent& agent, const AgentPlan& plan,
                                                   const ValidationTolerances& tol);

}  // namespace cecbs::detail
