// CE-CBS as an algorithm of the driver (solver.hpp): the constraint-tree search
// of high_level_search.hpp for the first plan, and its counters.

#include "cecbs/highlevel/cecbs_solver.hpp"

#include <memory>
#include <utility>

#include "high_level_search.hpp"
#include "solver.hpp"

namespace cecbs {

namespace {

class CecbsSolver final : public PlanningSolver {
 public:
  FirstPlan first_plan(const SolveContext& ctx) override {
    HighLevelSearch search(ctx.scenario, ctx.settings, *ctx.planner, ctx.stop, ctx.stats);
    SearchOutcome outcome = search.run();
    node_ = std::move(outcome.node);
    FirstPlan first;
    first.status = outcome.status;
    first.message = std::move(outcome.message);
    first.low_level_wall_s = search.low_level_wall_s();
    if (first.status == Status::Solved)
      for (std::size_t k = 0; k < ctx.scenario.agents.size(); ++k)
        first.plans.push_back(node_->plan(static_cast<int>(k)));
    return first;
  }

  Counters counters(const HighLevelStats& s, const SolveOutcome&) const override {
    auto count = [](std::uint64_t v) { return static_cast<double>(v); };
    return {
        {"high_level_expanded", count(s.expanded)},      {"high_level_generated", count(s.generated)},
        {"dropped_children", count(s.dropped_children)}, {"relaxed_children", count(s.relaxed_children)},
        {"avoidance_calls", count(s.avoidance_calls)},   {"avoiding_children", count(s.avoiding_children)}};
  }

  Counters outcome_counters(const HighLevelStats& s, const SolveOutcome& outcome) const override {
    Counters out;
    if (!outcome.cost) return out;
    out.emplace_back("focal_lower_bound", s.focal_lower_bound);
    // A lowest open cost of 0 (every agent already at its goal) is met exactly.
    out.emplace_back("achieved_bound", s.focal_lower_bound > 0.0 ? *outcome.cost / s.focal_lower_bound : 1.0);
    return out;
  }

  std::shared_ptr<const CtNode> final_node() const override { return node_; }

 private:
  std::shared_ptr<const CtNode> node_;
};

}  // namespace

std::unique_ptr<Solver> make_cecbs_solver(const SolverSettings&) {
  return std::make_unique<CecbsSolver>();
}

SolveResult solve_cecbs(const Scenario& scenario, const SolverSettings& settings,
                        const TerminationCondition& stop) {
  return solve_as("cecbs", scenario, settings, stop);
}

}  // namespace cecbs
