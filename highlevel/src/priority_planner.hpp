#pragma once
// Planning agents one after another, each against the timed trajectories of
// all agents that already have a plan (internal to cecbs_highlevel; the driver
// of solve_pp, pp_solver.hpp, and the move of LNS and the polish). Those
// trajectories are kept in one space-time index of moving bodies
// (moving_bodies.hpp) that follows the plans: each call updates only the
// agents whose plans changed since the last.

#include <cstdint>
#include <memory>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "constraint_tree.hpp"

namespace cecbs {

class PriorityPlanner {
 public:
  struct Outcome {
    // Solved (every agent of the order planned), Infeasible (agent `failed`
    // found no plan within the low level's limits) or the stop's reason.
    Status status = Status::Infeasible;
    int failed = -1;     // the agent without a plan, -1 if none
    int position = -1;   // its position in the order
    bool alone = false;  // it had no constraints: it has no path on its own
  };

  // All references must outlive the planner; `stats` is added to.
  PriorityPlanner(const Scenario& scenario, const SolverSettings& settings, const LowLevelPlanner& planner,
                  const TerminationCondition& stop, HighLevelStats& stats);

  // Plans the agents of `order` in turn. Agent order[i] is planned against
  // every agent j != order[i] with plans[j] set (the agents fixed beforehand
  // and those planned before it in the order) as moving obstacles: the plans
  // of one trajectory_constraint per such agent. The entries of `order` in
  // `plans` must be null; each is set when its agent is planned. Agent k's
  // low-level call draws from derive_seed(seed, k).
  //
  // With PpSettings::batch = b > 1 the order is taken b agents at a time: each
  // agent of a batch is first planned against the plans made before the batch
  // (on two threads with HighLevelSettings::threads = 2), and one whose plan
  // meets (first_conflict) the plan of an agent ahead of it in the batch is
  // planned again against every plan kept before it. The result is the same on
  // one thread and two, and every agent's plan is clear of every earlier one's.
  // An agent without a plan against the plans before its batch fails there.
  Outcome plan_in_order(const std::vector<int>& order, std::vector<std::shared_ptr<const PlannedPath>>& plans,
                        std::uint64_t seed);

  std::uint64_t failed_calls() const { return failed_calls_; }
  // Agents of a batch planned again because their first plan met a batch-mate's.
  std::uint64_t batch_replans() const { return batch_replans_; }
  const LowLevelPlanner& planner() const { return *planner_; }

  // A planner of the same scenario, settings (so the same objective), stop
  // and statistics that calls `planner` instead (which must outlive it), with
  // its own count of failed calls.
  // It shares this one's index of moving bodies.
  PriorityPlanner with_planner(const LowLevelPlanner& planner) const {
    PriorityPlanner other(*scenario_, *settings_, planner, *stop_, *stats_);
    other.bodies_ = bodies_;
    return other;
  }

 private:
  struct Call {
    LowLevelResult result;
    double seconds = 0.0;
  };
  // Agent k's low-level call against the bodies in the index now.
  Call plan_one(int k, std::uint64_t seed) const;
  // True if agent k moving along `mine` meets agent j's trajectory in the index.
  bool meets(int k, const Trajectory& mine, int j) const;

  const Scenario* scenario_;
  const SolverSettings* settings_;
  const LowLevelPlanner* planner_;
  const TerminationCondition* stop_;
  HighLevelStats* stats_;
  std::shared_ptr<MovingBodies> bodies_;
  std::uint64_t failed_calls_ = 0;
  std::uint64_t batch_replans_ = 0;
};

}  // namespace cecbs
