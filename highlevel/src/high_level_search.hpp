#pragma once
// The focal search over the CE-CBS constraint tree (internal to
// cecbs_highlevel; solve_cecbs in cecbs_solver.hpp is the public entry).
//
// Order of the open list: lowest sum of costs, then fewest conflicting pairs,
// then lowest node id; ids are given in generation order (root 0, then the
// children of each expansion, side i before side j), so the order never
// depends on threads. Expanded next (ECBS's FOCAL, Barer et al. 2014): among
// the open nodes with cost <= W x the lowest open cost (W =
// HighLevelSettings::suboptimality), the one with the fewest conflicting pairs,
// ties broken by the open order. At W = 1 that is the open list's first node:
// plain best-first search.
// Randomness: agent k's root plan draws from derive_seed(seed, kRootStream + k);
// the child of node n on side s (0: constrain agent_i, 1: agent_j) from
// derive_seed(seed, 2 n + s), and its relaxed retry (relax_on_failure) from
// derive_seed(derive_seed(seed, 2 n + s), kRelaxStream). With threads = 2 the
// two children (and the root's agents) are planned concurrently, with identical
// results.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/constraint_tree.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

namespace cecbs {

// The one termination condition of a solve: the caller's, the time limit and
// the node limit (raised by the search itself when it would expand one node too many).
struct SearchLimits {
  TerminationCondition stop;
  std::shared_ptr<std::atomic<bool>> node_limit_hit;

  static SearchLimits make(const TerminationCondition& caller, const HighLevelSettings& high);
};

struct SearchOutcome {
  Status status = Status::Infeasible;
  std::string message;
  std::shared_ptr<const CtNode> node;  // solution node, or the best open node when stopped
};

class HighLevelSearch {
 public:
  static constexpr std::uint64_t kRootStream = 0x8000'0000'0000'0000ULL;
  static constexpr std::uint64_t kRelaxStream = 1;

  // All references must outlive run(). `stats` is added to.
  HighLevelSearch(const Scenario& scenario, const SolverSettings& settings, const LowLevelPlanner& planner,
                  const SearchLimits& limits, HighLevelStats& stats);

  SearchOutcome run();
  // Wall time spent waiting for low-level calls (with two threads, for the pair together).
  double low_level_wall_s() const { return batch_wall_s_; }

 private:
  struct Open {
    std::shared_ptr<const CtNode> node;
    std::shared_ptr<const ConflictDetector> detector;  // this node's trajectories
    std::optional<Conflict> conflict;                  // its earliest conflict
  };
  struct Before {
    bool operator()(const Open& a, const Open& b) const;
  };
  using OpenList = std::set<Open, Before>;
  // The node to expand: the FOCAL node of the header comment.
  OpenList::const_iterator focal_pick(const OpenList& open) const;
  // One child's low-level call(s) and, when they succeed, its conflict state.
  struct Replan {
    Status status = Status::Infeasible;
    Constraint constraint;
    std::shared_ptr<const PlannedPath> plan;
    std::shared_ptr<ConflictDetector> detector;
    LowLevelStats stats;
    double seconds = 0.0;
    int calls = 0;         // low-level calls made (0 when the stop had fired before)
    bool relaxed = false;  // the body constraint failed and the relaxed one was used
  };

  Replan plan_agent(int agent, const std::vector<Constraint>& constraints, std::uint64_t rng_seed) const;
  std::optional<Open> plan_root(SearchOutcome& failure);
  Replan replan_side(const Open& parent, int side, std::shared_ptr<ConflictDetector> detector) const;
  // Expands `top` into its children; false (with `outcome` set) when the search must stop.
  bool expand(const Open& top, std::vector<Open>& children, SearchOutcome& outcome);
  void account(const Replan& r);
  SearchOutcome stopped(const std::shared_ptr<const CtNode>& best) const;

  const Scenario* scenario_;
  const SolverSettings* settings_;
  const LowLevelPlanner* planner_;
  const SearchLimits* limits_;
  HighLevelStats* stats_;
  std::vector<double> radii_;  // bounding radii
  // The root's detector: with the agents' bodies (real shapes) when any is not a disk.
  std::shared_ptr<ConflictDetector> make_detector() const;
  std::uint64_t next_id_ = 0;
  double batch_wall_s_ = 0.0;
};

}  // namespace cecbs
