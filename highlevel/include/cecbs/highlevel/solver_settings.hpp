#pragma once
// The settings of one solve: one plain struct per part of the planner, with the
// defaults, filled from the scenario's `planner:` block, the command line or the
// Python keywords through the settings registry (settings_registry.hpp, which
// names each field's key, type, unit and the algorithms that read it). validate()
// throws std::invalid_argument naming the bad value by its key.

#include <cstdint>
#include <optional>
#include <string>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"
#include "cecbs/smoothing/smoothing_settings.hpp"

namespace cecbs {

// The search's limits (every algorithm), and CE-CBS's constraint tree.
struct HighLevelSettings {
  // `seed`: the only source of randomness (cecbs, pp): the same seed and
  // settings give the same plan.
  std::uint64_t seed = 1;
  // `time_limit`: wall clock for the whole solve [s], > 0 (.inf = none); 60 s
  // keeps an unsolvable instance from holding a batch for long.
  double time_limit_s = 60.0;
  // `node_limit`: what the algorithm expands before Status::NodeLimit, >= 1:
  // constraint-tree nodes (cecbs, grid-cbs) or priority orders (pp).
  std::uint64_t node_limit = 100000;
  // `at_goal`: agents stay at their goals (park) or leave the map on arrival
  // (vanish, which grid CBS refuses).
  AtGoal at_goal = AtGoal::Park;
  // `unsafe_margin`: widening of a conflict's interval on both sides in the
  // constraints of its children [time units], finite and >= 0. nullopt (`auto`,
  // the default): for the constraint on agent i, the time i takes to travel its
  // own radius, r_i / v_i. Why: a replanned agent that just clears the other's
  // body over the bare interval tends to meet it again a moment before or after;
  // the margin trades those repeated conflicts against longer detours, and the
  // body's own travel time is the scale on which such near-misses recur.
  std::optional<double> unsafe_margin;
  // `relax_on_failure`: a child whose agent cannot keep clear of the other's body
  // within the low level's limits is retried once with the relaxed constraint of
  // highlevel/src/conflict_constraint.hpp (step half the way off its own old
  // path) before it is dropped; false drops it at once. Needed for meetings in
  // corridors that fit two bodies side by side only when both step aside.
  bool relax_on_failure = true;
  // `suboptimality`: bound W of focal search (ECBS, Barer et al. 2014), finite
  // and >= 1 (unitless). The tree expands, among the open nodes whose cost is at
  // most W x the lowest open cost (FOCAL), the one with the fewest conflicting
  // agent pairs (ties: cost, then node id), so a solution's sum of costs is at
  // most W x the lowest open cost when it was found. The default 1 is plain
  // best-first search on cost: the near-optimum the tree can prove, with no
  // trade of cost for scale unless the user asks for it.
  double suboptimality = 1.0;
  // `conflict_avoidance`: the low-level half of focal search (ECBS's low-level
  // focal, here a preference): a replanned child's agent whose new plan
  // conflicts with another agent's is planned a second time against every other
  // agent's current trajectory as a moving obstacle (moving_bodies.hpp), with
  // one RRT* budget (eta_max, no replans), and that conflict-free plan is kept when it costs at most
  // (1 + conflict_avoidance) x the plan under the node's constraints alone.
  // Relative (unitless), finite, in [0, suboptimality - 1]; 0 turns it off.
  // nullopt (`auto`, the default) is suboptimality - 1: off for best-first
  // search, at W = 1.2 up to 20 % dearer plans that avoid every current
  // conflict. Node bounds use the unpreferred costs, so a solution still costs
  // at most W x the lowest open bound.
  std::optional<double> conflict_avoidance;
  double avoidance() const { return conflict_avoidance.value_or(suboptimality - 1.0); }
  // `threads`: 1 or 2; with 2 the two children of a node (and the root's
  // agents) are planned on two threads, with the same result.
  int threads = 1;

  void validate() const;
};

// Improvement of a first plan (cecbs and pp): the polish, and anytime large
// neighbourhood search (MAPF-LNS, Li et al. 2021).
struct LnsSettings {
  // `anytime`: keep improving the first solution until the time limit or the
  // iteration cap. Default false: a plain solve returns its first plan (polished).
  bool anytime = false;
  // `polish`: before returning the first plan (and before any LNS), replan each
  // agent delayed by more than 0.5 % once alone against all the others, keeping
  // each replan only if it is cheaper. It never raises the cost: a plan from the
  // constraint tree often detours round other agents' bodies where they no
  // longer are. It costs one RRT* search of eta_max nodes per such agent (two
  // with waits allowed: one more without waits). nullopt (`auto`, the default) =
  // on for CE-CBS, whose tree is for quality, and off for prioritized planning,
  // which is for scale: its own plan is one call per agent, so a try per delayed
  // agent against everybody's whole trajectory can take longer than the plan.
  std::optional<bool> polish;
  bool polishes(bool prioritized) const { return polish.value_or(!prioritized); }
  // `lns_neighbourhood`: agents replanned per iteration, >= 1, capped at one
  // less than the agent count (a neighbourhood of everybody would replan from
  // scratch). Default 8: MAPF-LNS found 8 the best fixed size on its grid
  // benchmarks; large enough to untangle a few interacting agents, small enough
  // that one iteration costs a handful of low-level calls.
  std::uint64_t neighbourhood = 8;
  // The neighbourhood used for `agents` agents: neighbourhood, at most agents - 1
  // (and at least 1).
  std::uint64_t neighbourhood_for(std::size_t agents) const;
  // `lns_iterations`: iterations before stopping; 0 (the default) means until the
  // time limit, which must then be finite.
  std::uint64_t iterations = 0;

  void validate() const;
};

// Prioritized planning's orders (pp_solver.hpp).
enum class PriorityOrder {
  LongestFirst,   // decreasing shortest-path time (lower_bound.hpp, length / speed); ties by index
  ShortestFirst,  // increasing shortest-path time; ties by index
  Scenario        // the scenario's order
};

// How the next order is made when agent f found no plan in the current one.
enum class PriorityRestart {
  // f is lifted over its blockers B, the agents before it whose trajectories
  // pass f's start or goal or that park on f's shortest path: f goes where
  // the first of B was and B follow it in their order, and only f and B are
  // planned again (every other agent before f keeps its plan: it is still
  // valid against their new ones). If that order was tried already, f moves
  // ahead of the first of B (to the front when B is empty) and every agent
  // after it is planned again; an order that was tried already is replaced by
  // a random one.
  FailedFirst,
  Random  // a uniformly random permutation
};

struct PpSettings {
  // `pp_order`: the first order. Default shortest_first: agents with short paths
  // park soon and the long ones route around them, where longest-first makes
  // many short agents wait for the long ones to pass.
  PriorityOrder order = PriorityOrder::ShortestFirst;
  // `pp_restart`: the next order. Default failed_first: the failed agent is the
  // one the order hurt; planned first it cannot fail for the same reason again.
  PriorityRestart restart = PriorityRestart::FailedFirst;
  // `pp_batch`: agents planned at once against the same earlier plans (on two
  // threads with `threads: 2`), each one that meets an earlier one of its batch
  // planned again. Default 1, one at a time: a batch plans its agents blind to
  // each other and pays a second call for each that meets another.
  std::uint64_t batch = 1;

  void validate() const;
};

// Grid CBS's grid (grid_cbs.hpp).
struct GridCbsSettings {
  // `cell`: side of a grid cell [length units], finite and > 0. Default 1: the
  // unit cells of the grid benchmarks (MovingAI, the paper's 4 x 4 rooms).
  double cell = 1.0;
  // `inflate`: inflate obstacles and bounds by each agent's radius (agents are
  // still points to each other). Default false, as in the paper's comparison.
  bool inflate = false;

  void validate() const;
};

// The default algorithm's split of the time limit (auto_solver.hpp).
struct AutoSettings {
  // `cecbs_share`: the share of the time limit that CE-CBS gets, in (0, 1]. A
  // quarter: on the bundled scenes CE-CBS answers in well under a second when
  // it answers at all, and prioritized planning among hundreds of agents needs
  // the rest.
  double cecbs_share = 0.25;

  void validate() const;
};

// All settings of one solve.
struct SolverSettings {
  // `algorithm`: the name of the algorithm (solve.hpp, algorithms()). Default
  // auto: CE-CBS for a share of the time limit, then prioritized planning and
  // LNS (auto_solver.hpp), the best plan the limit allows.
  std::string algorithm = "auto";
  HighLevelSettings high;
  LnsSettings lns;
  PpSettings pp;
  GridCbsSettings grid;
  AutoSettings automatic;
  LowLevelSettings low;
  SmoothingSettings smoothing;

  // Every part's validate(), the algorithm's name, and that an anytime run
  // can end (a finite time limit or an iteration cap).
  void validate() const;
};

}  // namespace cecbs
