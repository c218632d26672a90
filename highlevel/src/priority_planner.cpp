#include "priority_planner.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/random.hpp"
#include "conflict_constraint.hpp"
#include "solver_parts.hpp"

namespace cecbs {

PriorityPlanner::PriorityPlanner(const Scenario& scenario, const SolverSettings& settings,
                                 const LowLevelPlanner& planner, const TerminationCondition& stop,
                                 HighLevelStats& stats)
    : scenario_(&scenario),
      settings_(&settings),
      planner_(&planner),
      stop_(&stop),
      stats_(&stats),
      bodies_(std::make_shared<MovingBodies>(scenario.agents, scenario.map.bounds, settings.high.at_goal)) {}

PriorityPlanner::Call PriorityPlanner::plan_one(int k, std::uint64_t seed) const {
  using Clock = std::chrono::steady_clock;
  Rng rng(derive_seed(seed, static_cast<std::uint64_t>(k)));
  const auto t0 = Clock::now();
  Call call;
  call.result =
      planner_->plan(scenario_->agents[static_cast<std::size_t>(k)], {}, bodies_.get(), k, rng, *stop_);
  call.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return call;
}

bool PriorityPlanner::meets(int k, const Trajectory& mine, int j) const {
  const Body& body_k = scenario_->agents[static_cast<std::size_t>(k)].body;
  const Body& body_j = scenario_->agents[static_cast<std::size_t>(j)].body;
  return first_conflict(mine, body_k, *bodies_->trajectory(j), body_j, settings_->high.at_goal).has_value();
}

PriorityPlanner::Outcome PriorityPlanner::plan_in_order(
    const std::vector<int>& order, std::vector<std::shared_ptr<const PlannedPath>>& plans,
    std::uint64_t seed) {
  Outcome out;
  follow_plans(*bodies_, plans);
  for (const int k : order)
    if (plans.at(static_cast<std::size_t>(k)))
      throw std::invalid_argument("PriorityPlanner::plan_in_order: agent in the order already has a plan");
  const std::size_t batch = std::max<std::size_t>(1, settings_->pp.batch);
  const bool two_threads = settings_->high.threads == 2;
  std::vector<Call> calls;
  for (std::size_t pos = 0; pos < order.size(); pos += batch) {
    if (stop_->should_stop()) {
      out.status = stop_->reason().value_or(Status::Timeout);
      return out;
    }
    // Every agent of the batch is planned against the plans made before it;
    // the calls only read the index of moving bodies, so two threads share it.
    const std::size_t size = std::min(batch, order.size() - pos);
    calls.assign(size, Call{});
    run_indexed(size, two_threads, [&](std::size_t i) { calls[i] = plan_one(order[pos + i], seed); });
    // In the batch's order, each plan is kept unless it meets the plan of an
    // agent ahead of it in the batch; then it is planned again against every
    // plan kept so far, as if planned alone after them.
    for (std::size_t i = 0; i < size; ++i) {
      const int k = order[pos + i];
      Call& call = calls[i];
      if (call.result.status == Status::Solved) {
        for (std::size_t j = 0; j < i; ++j) {
          if (!meets(k, call.result.trajectory, order[pos + j])) continue;
          add_low_level(*stats_, call.result.stats, 1, call.seconds);
          ++batch_replans_;
          call = plan_one(k, seed);
          break;
        }
      }
      add_low_level(*stats_, call.result.stats, 1, call.seconds);
      LowLevelResult& res = call.result;
      if (res.status != Status::Solved) {
        out.status = res.status;
        if (res.status == Status::Infeasible) {
          ++failed_calls_;
          out.failed = k;
          out.position = static_cast<int>(pos + i);
          out.alone = bodies_->count() == 0;
        }
        return out;
      }
      plans[static_cast<std::size_t>(k)] = planned_path(std::move(res), settings_->low.waiting);
      bodies_->set(k, plans[static_cast<std::size_t>(k)]->trajectory);
    }
  }
  out.status = Status::Solved;
  return out;
}

}  // namespace cecbs
