#pragma once
// Private to rrt_star*.cpp: RRT* over safe intervals (waiting allowed, SI-RRT*
// of Sim, Kim & Nam 2024, with exact timing). A vertex is a position with one
// of its safe intervals (wait_timing.hpp); a position carries one vertex per
// interval it was reached in. An edge leaves its parent at the earliest time
// within the parent's interval from which the motion is clear (the agent waits
// at the parent until then), and the child's arrival time is its cost.
//  - choose-parent: for each safe interval of the new point, the neighbour
//    giving the earliest arrival in it (neighbours in order of the bound
//    arrival + distance / speed, stopping once the bound cannot win);
//  - rewire: a neighbour reached earlier through the new vertex, in its own
//    interval, is re-parented. Its children stay valid as they are: they may
//    leave at their old departure times, only waiting longer, inside the same
//    interval. Their arrivals are then lowered where an earlier departure is
//    clear (propagated down the subtree);
//  - goal: reached in its last safe interval, which must stay open
//    (AtGoal::Park: a goal that some body holds for ever ends the search at
//    once, Infeasible); any interval with AtGoal::Vanish.
//  - bound (as SI-RRT*'s pruning, with the distance to the goal added): once
//    the goal is reached at time T, no vertex, parent or rewiring is tried
//    whose arrival plus the straight-line time to the goal is T or more. No
//    path through such a vertex can reach the goal before T, since arrivals
//    only fall and the straight line is the fastest way on, so only work that
//    cannot improve the result is skipped.
// The loop (iteration count, node budget, stop checks) is TreeSearch's.

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "rrt_tree_search.hpp"
#include "wait_timing.hpp"

namespace cecbs::rrt_detail {

struct SiNode {
  Vec2 p;
  TimeInterval window;   // the safe interval of p this vertex stands in
  double arrive = 0.0;   // arrival time (the cost), inside window
  double depart = 0.0;   // departure from the parent
  double edge = 0.0;     // length of the edge from the parent
  double heading = 0.0;  // heading of the edge from the parent (agents that turn)
  std::uint32_t parent = kNone;
  std::uint32_t first_child = kNone;
  std::uint32_t next_sibling = kNone;
};

class SiSearch : public TreeSearch<SiSearch, SiNode> {
 public:
  SiSearch(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
           double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
           const Sampler& sampler);

 private:
  friend class TreeSearch<SiSearch, SiNode>;
  static constexpr bool kWaits = true;

  struct Arrival {
    double arrive;
    double depart;
  };

  // The root in the start's first safe interval, which must hold t = 0; reads
  // the goal's intervals (nullopt when no arrival can park there).
  std::optional<SiNode> make_root();
  bool may_stay_at_start() const;
  // Once the goal is reached, a sample that cannot improve on it.
  bool pruned(const Vec2& x);
  void added_none();
  void before_iteration();
  void on_goal_connection(std::uint32_t id);
  bool reached_goal() const;
  // A lower bound on the arrival at x through node id: if it never waited.
  double cost_through(std::uint32_t id, double dist) const { return nodes_[id].arrive + dist / speed_; }
  // Adds a vertex at x for each of its safe intervals that some neighbour (or
  // `nearest`, always a candidate) reaches, then rewires; the vertex of the
  // earliest interval added, if any.
  std::optional<std::uint32_t> insert(const Vec2& x, std::uint32_t nearest);
  // The earliest arrival at x inside `window` leaving node `from`, if one
  // arrives no later than `cap` (nullopt if none). A caller that keeps only an
  // arrival earlier than one it has passes that one as the cap, so the search
  // for a departure ends there instead of scanning the window's later ones.
  std::optional<Arrival> arrival_from(std::uint32_t from, const Vec2& x, const TimeInterval& window,
                                      double cap = std::numeric_limits<double>::infinity());
  bool edge_free(Candidate& c, const Vec2& x);
  std::uint32_t add_node(const Vec2& x, const TimeInterval& window, std::uint32_t parent, const Arrival& a,
                         double edge);
  void rewire(std::uint32_t x);
  void propagate(std::uint32_t x);
  // The goal's arrival through vertex id (the final edge timed into the
  // goal's last interval when parking), if it can reach the goal.
  std::optional<double> goal_arrival(std::uint32_t id);
  // The earliest goal arrival over the goal-connected vertices (and
  // best_arrival_ lowered to it).
  std::optional<GoalPick> best_goal();
  // The straight-line time from p to the goal: no path from p arrives sooner.
  double to_goal(const Vec2& p) const { return (p - goal_).norm() / speed_; }

  WaitTiming wait_timing_;
  bool has_heading_;
  bool park_;
  std::vector<TimeInterval> goal_windows_;
  // The earliest goal arrival found so far (an upper bound on the result:
  // arrivals only fall); refreshed when a vertex connects to the goal and
  // every kRefreshEvery iterations, as rewiring lowers it unseen.
  double best_arrival_ = std::numeric_limits<double>::infinity();
};

}  // namespace cecbs::rrt_detail
