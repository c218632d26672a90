// The one constraint-tree search (constraint_tree_search.hpp) on a scripted
// domain: every node's conflict and every child's cost and conflict count come
// from a table, so the order of expansion, the focal choice, the node limit and
// the stops are checked exactly. The two real domains are checked through their
// solvers at the end, with the same properties.
#include <catch2/catch.hpp>

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cecbs/highlevel/cecbs_solver.hpp"
#include "constraint_tree_search.hpp"
#include "grid_cbs_internal.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;

namespace {

struct ToyPlan {
  double cost = 0.0;
};
struct ToyConstraint {
  int agent = 0;
};
struct ToyConflict {
  int a = 0, b = 1;
};

// A child as the script has it: cost of the replanned agent's new plan and the
// child's conflict count, or no plan.
struct Scripted {
  double cost = 0.0;
  std::size_t conflicts = 0;
  Status status = Status::Solved;
};

class ScriptedDomain {
 public:
  using Plan = ToyPlan;
  using Constraint = ToyConstraint;
  using Conflict = ToyConflict;
  using Node = ConstraintTreeNode<ToyPlan, ToyConstraint>;
  struct State {};
  using Child = TreeChild<ToyPlan, ToyConstraint, State>;

  // children[id] = the two sides of node id; a node with no entry is conflict-free.
  std::map<std::uint64_t, std::pair<Scripted, Scripted>> children;
  std::vector<std::uint64_t> expanded;  // node ids in the order they were split
  bool two_threads = false;
  std::atomic<int> replans{0};

  std::optional<ToyConflict> conflict(const Node& node, const State&) const {
    if (children.count(node.id()) == 0) return std::nullopt;
    return ToyConflict{};
  }
  Child replan(const Node& parent, const State&, const ToyConflict& c, int side) {
    ++replans;
    if (side == 0) expanded.push_back(parent.id());  // side 0 runs on the calling thread
    const auto& [s0, s1] = children.at(parent.id());
    const Scripted& s = side == 0 ? s0 : s1;
    Child r;
    r.status = s.status;
    r.constraint.agent = side == 0 ? c.a : c.b;
    // The plan's cost is chosen so that the child's sum of costs is s.cost.
    const double others = parent.cost() - parent.plan(r.constraint.agent)->cost;
    if (s.status == Status::Solved) r.plan = std::make_shared<const ToyPlan>(ToyPlan{s.cost - others});
    r.conflicts = s.conflicts;
    return r;
  }
  void account(const Child&) {}
  bool parallel() const { return two_threads; }
  double value(double cost) const { return cost; }
};

using Tree = ConstraintTreeSearch<ScriptedDomain>;

// Runs the script from a root of two agents with plan costs 5 + 5 and 3 conflicts.
Tree::Outcome run(ScriptedDomain& domain, double w, std::uint64_t node_limit,
                  const TerminationCondition& stop = TerminationCondition()) {
  HighLevelStats stats;
  Tree tree(domain, {w, node_limit}, stop, stats);
  std::vector<std::shared_ptr<const ToyPlan>> plans{std::make_shared<const ToyPlan>(ToyPlan{5.0}),
                                                    std::make_shared<const ToyPlan>(ToyPlan{5.0})};
  Tree::Outcome out = tree.run(std::move(plans), 3, {});
  CHECK(stats.expanded == tree.expanded());
  CHECK(stats.generated == tree.generated());
  return out;
}

// Root 0 (cost 10) -> 1 (cost 12, 2 conflicts), 2 (cost 11, 1 conflict).
// Node 2 -> 3 (cost 13, 0 conflicts: a solution), 4 (cost 11.5, 1 conflict).
// Node 4 -> 5 (cost 11.5, 0 conflicts), 6 (cost 11.5, 0 conflicts).
void script_seven(ScriptedDomain& d) {
  d.children[0] = {{12.0, 2}, {11.0, 1}};
  d.children[2] = {{13.0, 0}, {11.5, 1}};
  d.children[4] = {{11.5, 0}, {11.5, 0}};
  d.children[1] = {{20.0, 0}, {20.0, 0}};
}

}  // namespace

TEST_CASE("constraint tree search: best-first on cost, ties on conflicts, then generation order",
          "[constraint_tree]") {
  for (const bool threads : {false, true}) {
    ScriptedDomain d;
    script_seven(d);
    d.two_threads = threads;
    const Tree::Outcome out = run(d, 1.0, 100);
    REQUIRE(out.end == Tree::Outcome::End::Solved);
    // 0, then 2 (11 < 12), then 4 (11.5 < 12 < 13); its children tie at 11.5 with
    // 0 conflicts each, and the first generated (5) wins.
    CHECK(d.expanded == std::vector<std::uint64_t>{0, 2, 4});
    CHECK(out.node->id() == 5);
    CHECK(out.node->cost() == 11.5);
    CHECK(out.node->depth() == 3);
  }
}

TEST_CASE("constraint tree search: focal search expands the fewest conflicts within W", "[constraint_tree]") {
  SECTION("W = 1.2 takes the conflict-free node 3 at 13 <= 1.2 x 11.5") {
    ScriptedDomain d;
    script_seven(d);
    const Tree::Outcome out = run(d, 1.2, 100);
    REQUIRE(out.end == Tree::Outcome::End::Solved);
    // Root's children: 2 (1 conflict) beats 1 (2); then FOCAL = {4, 1, 3} at
    // bound 1.2 x 11.5 = 13.8: 3 has no conflict.
    CHECK(d.expanded == std::vector<std::uint64_t>{0, 2});
    CHECK(out.node->id() == 3);
  }
  SECTION("a bound too tight for node 3 gives best-first's answer") {
    ScriptedDomain d;
    script_seven(d);
    const Tree::Outcome out = run(d, 1.1, 100);  // 1.1 x 11.5 = 12.65 < 13
    CHECK(out.node->id() == 5);
  }
}

TEST_CASE("constraint tree search: the node limit bounds expansions, a solution after them is returned",
          "[constraint_tree]") {
  SECTION("limit 2: node 4 would be the third expansion") {
    ScriptedDomain d;
    script_seven(d);
    const Tree::Outcome out = run(d, 1.0, 2);
    CHECK(out.end == Tree::Outcome::End::Stopped);
    CHECK(out.status == Status::NodeLimit);
    CHECK(d.expanded.size() == 2);
    // The lowest-cost open node is reported.
    CHECK(out.node->id() == 4);
  }
  SECTION("limit 3: the conflict-free node 5 comes after the third expansion") {
    ScriptedDomain d;
    script_seven(d);
    const Tree::Outcome out = run(d, 1.0, 3);
    CHECK(out.end == Tree::Outcome::End::Solved);
    CHECK(d.expanded.size() == 3);
  }
  SECTION("limit 0 with a conflict-free root") {
    ScriptedDomain d;
    const Tree::Outcome out = run(d, 1.0, 0);
    CHECK(out.end == Tree::Outcome::End::Solved);
    CHECK(out.node->id() == 0);
  }
}

TEST_CASE("constraint tree search: failed sides give no child; a tree without children is exhausted",
          "[constraint_tree]") {
  ScriptedDomain d;
  d.children[0] = {{11.0, 1}, {12.0, 0, Status::Infeasible}};
  d.children[1] = {{0.0, 0, Status::Infeasible}, {0.0, 0, Status::Infeasible}};
  HighLevelStats stats;
  const TerminationCondition never;
  Tree tree(d, {1.0, 100}, never, stats);
  const Tree::Outcome out = tree.run(
      {std::make_shared<const ToyPlan>(ToyPlan{5.0}), std::make_shared<const ToyPlan>(ToyPlan{5.0})}, 3, {});
  CHECK(out.end == Tree::Outcome::End::Exhausted);
  CHECK(out.node == nullptr);
  CHECK(stats.generated == 2);
  CHECK(stats.dropped_children == 3);
  CHECK(stats.expanded == 2);
}

TEST_CASE("constraint tree search: a stop ends the search with its reason", "[constraint_tree]") {
  SECTION("cancelled before the first step: the root is the best node") {
    ScriptedDomain d;
    script_seven(d);
    auto flag = std::make_shared<std::atomic<bool>>(true);
    const Tree::Outcome out = run(d, 1.0, 100, TerminationCondition::cancel_flag(flag));
    CHECK(out.status == Status::Cancelled);
    CHECK(out.node->id() == 0);
    CHECK(d.replans == 0);
  }
  SECTION("a stop that fires during the first expansion's replans") {
    ScriptedDomain d;
    script_seven(d);
    d.children[0].first.status = Status::Timeout;  // the low level saw the stop
    const TerminationCondition stop =
        TerminationCondition::predicate([&d] { return d.replans.load() > 0; }, Status::Timeout);
    const Tree::Outcome out = run(d, 1.0, 100, stop);
    CHECK(out.status == Status::Timeout);
    CHECK(out.node->id() == 0);  // the node being expanded
    CHECK(d.replans == 1);       // one thread: side 1 is not planned after a stop
  }
}

// The real domains, through their solvers: the same limits mean the same thing.
// (How soon a limit takes effect inside a running search is measured by
// bench_highlevel_limits, not asserted here.)
TEST_CASE("constraint tree search: CE-CBS and grid CBS share the node limit and the stops",
          "[constraint_tree][solver]") {
  // Four agents swapping through one centre: both trees need several expansions.
  const Scenario s = test::four_crossing();
  SolverSettings cecbs_settings = test::quick_settings(1);
  SolverSettings grid_settings;
  grid_settings.grid.cell = 20.0;
  auto solve = [&](bool grid, std::uint64_t node_limit, const TerminationCondition& stop) {
    if (grid) {
      SolverSettings g = grid_settings;
      g.high.node_limit = node_limit;
      return solve_grid_cbs(s, g, stop);
    }
    SolverSettings c = cecbs_settings;
    c.high.node_limit = node_limit;
    return solve_cecbs(s, c, stop);
  };
  for (const bool grid : {false, true}) {
    INFO((grid ? "grid CBS" : "CE-CBS"));
    const SolveResult full = solve(grid, 100000, TerminationCondition());
    REQUIRE(full.solution.status == Status::Solved);
    REQUIRE(full.stats.expanded >= 2);
    // A limit of the expansions the solve needed still solves it, with the same plan.
    const SolveResult enough = solve(grid, full.stats.expanded, TerminationCondition());
    CHECK(enough.solution.status == Status::Solved);
    CHECK(enough.solution.sum_of_costs == full.solution.sum_of_costs);
    // One fewer stops at node_limit, after exactly that many expansions.
    const SolveResult short_by_one = solve(grid, full.stats.expanded - 1, TerminationCondition());
    CHECK(short_by_one.solution.status == Status::NodeLimit);
    CHECK(short_by_one.stats.expanded == full.stats.expanded - 1);
    auto flag = std::make_shared<std::atomic<bool>>(true);
    const SolveResult cancelled = solve(grid, 100000, TerminationCondition::cancel_flag(flag));
    CHECK(cancelled.solution.status == Status::Cancelled);
    CHECK(cancelled.stats.expanded == 0);
    const SolveResult late = solve(grid, 100000, TerminationCondition::time_limit(1e-9));
    CHECK(late.solution.status == Status::Timeout);
    CHECK(late.stats.expanded == 0);
  }
}
