#pragma once
// CE-CBS as a domain of the constraint-tree search (constraint_tree_search.hpp,
// which gives the order, focal selection and limits); internal to
// cecbs_highlevel, solve_cecbs in cecbs_solver.hpp is the public entry. A
// node's conflict count is its number of conflicting agent pairs; its conflict
// to split is the earliest one (ConflictDetector::earliest_conflict), both
// computed when the node is made.
//
// Randomness: agent k's root plan draws from derive_seed(seed, kRootStream + k);
// the child of node n on side s (0: constrain agent_i, 1: agent_j) from
// derive_seed(seed, 2 n + s), and its relaxed retry (relax_on_failure) from
// derive_seed(derive_seed(seed, 2 n + s), kRelaxStream), and its
// conflict-avoiding call (conflict_avoidance) from
// derive_seed(derive_seed(seed, 2 n + s), kAvoidStream). With threads = 2 the
// two children (and the root's agents) are planned concurrently, with
// identical results.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/highlevel/solve.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"
#include "constraint_tree.hpp"
#include "constraint_tree_search.hpp"

namespace cecbs {

struct SearchOutcome {
  Status status = Status::Infeasible;
  std::string message;
  std::shared_ptr<const CtNode> node;  // solution node, or the best open node when stopped
};

// CE-CBS's domain of the constraint-tree search and its driver.
class HighLevelSearch {
 public:
  static constexpr std::uint64_t kRootStream = 0x8000'0000'0000'0000ULL;
  static constexpr std::uint64_t kRelaxStream = 1;
  static constexpr std::uint64_t kAvoidStream = 2;

  // All references must outlive run(). `stats` is added to.
  HighLevelSearch(const Scenario& scenario, const SolverSettings& settings, const LowLevelPlanner& planner,
                  const TerminationCondition& stop, HighLevelStats& stats);

  SearchOutcome run();
  // Wall time spent waiting for low-level calls (with two threads, for the pair together).
  double low_level_wall_s() const { return batch_wall_s_; }

  // The domain interface of ConstraintTreeSearch.
  using Plan = PlannedPath;
  using Constraint = cecbs::Constraint;
  using Conflict = cecbs::Conflict;
  using Node = CtNode;
  struct State {
    std::shared_ptr<const ConflictDetector> detector;  // this node's trajectories
    std::optional<Conflict> conflict;                  // its earliest conflict
  };
  // One side's low-level call(s) and, when they succeed, its conflict state.
  struct Child : TreeChild<PlannedPath, Constraint, State> {
    LowLevelStats stats;
    double seconds = 0.0;
    int calls = 0;                // low-level calls made (0 when the stop had fired before)
    bool relaxed = false;         // the body constraint failed and the relaxed one was used
    bool avoidance_call = false;  // planned a second time to avoid the other agents
  };
  std::optional<Conflict> conflict(const CtNode&, const State& state) const { return state.conflict; }
  Child replan(const CtNode& parent, const State& state, const Conflict& c, int side) const;
  void account(const Child& r);
  bool parallel() const { return settings_->high.threads == 2; }
  double value(double cost) const { return cost; }

 private:
  Child plan_agent(int agent, const std::vector<Constraint>& constraints, std::uint64_t rng_seed,
                   const LowLevelPlanner* planner = nullptr, const MovingBodies* others = nullptr) const;
  // Replaces r's plan by one that avoids every other agent of `parent` when
  // one costs at most (1 + conflict_avoidance) x as much (the header of
  // cecbs_solver.hpp, HighLevelSettings::conflict_avoidance).
  void prefer_avoiding(const CtNode& parent, int agent, const std::vector<Constraint>& constraints,
                       std::uint64_t rng_seed, Child& r) const;
  // The root's plans and conflict state; false (with `failure` set) when the search cannot start.
  bool plan_root(std::vector<std::shared_ptr<const PlannedPath>>& plans, State& state,
                 SearchOutcome& failure);
  SearchOutcome stopped(Status reason, std::shared_ptr<const CtNode> best) const;
  // The root's detector: with the agents' bodies (real shapes) when any is not a disk.
  std::shared_ptr<ConflictDetector> make_detector() const;

  const Scenario* scenario_;
  const SolverSettings* settings_;
  const LowLevelPlanner* planner_;
  const TerminationCondition* stop_;
  HighLevelStats* stats_;
  std::vector<double> radii_;  // bounding radii
  double batch_wall_s_ = 0.0;
  // With conflict avoidance: the planner of the second, conflict-avoiding call
  // (one RRT* budget, eta_max, and no replans: a preference, not worth a search),
  // and the other agents' plans it avoids, following the node being expanded.
  std::optional<LowLevelPlanner> avoider_;
  std::unique_ptr<MovingBodies> bodies_;
  mutable std::mutex bodies_mutex_;
};

}  // namespace cecbs
