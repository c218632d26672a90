#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cecbs {

// Outcome of a planning call. Expected outcomes are values, not exceptions.
// Error marks a plan the planner called solved that failed the independent
// validator: a bug, reported loudly, never written as solved.
// Infeasible is a proof (an agent's goal is certainly unreachable); Failed is a
// sampling planner giving up within its own budgets, which proves nothing about
// the instance (another seed or larger budgets may solve it).
// SolvedOnGrid is the discrete baseline's own success (highlevel/grid_cbs.hpp):
// its plan is conflict-free on the grid's clock for point agents, but the
// validator finds bodies in contact in continuous time, which that model does
// not check. The plan is written for comparison of costs, not for execution;
// only Solved plans pass the validator.
enum class Status {
  Solved,
  Timeout,
  NodeLimit,
  Infeasible,
  Cancelled,
  InvalidInput,
  Error,
  SolvedOnGrid,
  Failed
};

// "solved", "timeout", "node_limit", "infeasible", "cancelled", "invalid_input", "error",
// "solved_on_grid", "failed".
std::string_view to_string(Status s);
// Solved or SolvedOnGrid: the solution holds a plan with its costs (valid for
// execution only when Solved).
bool has_plan(Status s);
std::optional<Status> status_from_string(std::string_view s);

}  // namespace cecbs
