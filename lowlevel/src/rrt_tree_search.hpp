#pragma once
// Private to rrt_star*.cpp: the RRT* search both variants share (rrt_star.hpp
// states the algorithm). TreeSearch owns the tree and the loop: sampling, the
// nearest node, steering, the point check, the node budget, the iteration cap,
// the stop checks, the stall, seeding with the guide, gathering the
// neighbours, attaching and re-linking nodes, the turn checks of an agent that
// turns, the record of goal connections and the result. A variant derives from
// TreeSearch<Variant, Node> (static polymorphism: the loop makes no virtual
// call) and supplies how a node is connected and what its cost is:
//
//   static constexpr bool kWaits;       the agent may wait at a vertex
//   std::optional<Node> make_root();    the start's node, or nullopt (logged by
//                                       the variant) when none can be made
//   double cost_through(std::uint32_t id, double dist) const;
//                                       a candidate's cost for x at `dist`
//                                       from node id (Candidate::via)
//   std::optional<std::uint32_t> insert(const Vec2& x, std::uint32_t nearest);
//                                       adds x (choose parent, rewire, goal
//                                       connection); the node added, if any
//   std::optional<GoalPick> best_goal(); the goal connection the path ends with
//
// and may hide the defaults below (may_stay_at_start ... reached_goal) where
// its bookkeeping differs. Node has at least p, edge, heading, parent,
// first_child and next_sibling, as rrt_star_search.hpp's Node.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cecbs/core/logger.hpp"
#include "nearest_neighbors.hpp"
#include "rrt_sampler.hpp"
#include "rrt_star.hpp"
#include "rrt_stopwatch.hpp"

namespace cecbs::rrt_detail {

constexpr std::uint32_t kNone = 0xffffffffu;
constexpr std::uint64_t kTimedEvery = 16;
constexpr std::uint64_t kStopCheckEvery = 64;  // iterations between two looks at `stop`
constexpr std::uint64_t kIterationsPerNode = 20;
// Iterations without a new node after which a search that has not reached the
// goal gives up: a tree boxed in by obstacles or bodies grows no more, and
// the iteration cap (kIterationsPerNode x the budget) would spend it all.
inline std::uint64_t stall_limit(std::size_t nodes) {
  return std::max<std::uint64_t>(2000, 2 * static_cast<std::uint64_t>(nodes));
}

// A neighbour of the node being added.
struct Candidate {
  std::uint32_t id;
  double dist;       // |p_id - x|
  double via;        // the variant's cost of x through it (cost_through)
  std::int8_t free;  // the variant's check of the segment: -1 unknown, 0 blocked, 1 clear
};

// The goal connection a path ends with: the node, and the arrival time at the
// goal through it (read only by a variant that waits: without waits the
// arrival is the returned path's length / speed).
struct GoalPick {
  std::uint32_t id;
  double arrival;
};

template <typename Variant, typename Node>
class TreeSearch {
 public:
  RrtResult run();

 protected:
  // `name` prefixes the search's log lines; `measure_timings` fills
  // RrtResult::timings' split (the total is always measured).
  TreeSearch(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
             double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
             const Sampler& sampler, const char* name, bool measure_timings);

  // Defaults a variant may hide.
  // start == goal ends the search at once when staying at the start is valid.
  bool may_stay_at_start() const { return true; }
  // A sample the variant skips before its point check.
  bool pruned(const Vec2&) { return false; }
  // After a sample that was point-checked and added no node.
  void added_none() {}
  // Before each iteration.
  void before_iteration() {}
  // After node id was recorded as goal-connected.
  void on_goal_connection(std::uint32_t) {}
  // The search has reached the goal (else a stalled tree ends it).
  bool reached_goal() const { return !goal_nodes_.empty(); }

  // Fills cands_ with the neighbours of x (within the radius, plus `nearest`).
  void gather(const Vec2& x, std::uint32_t nearest);
  // Puts n into the tree as a child of `parent` (its heading set for an agent
  // that turns); its id.
  std::uint32_t attach(Node n, std::uint32_t parent);
  // Moves node x from its parent's child list to `parent`'s.
  void relink(std::uint32_t x, std::uint32_t parent);
  // Records node id as goal-connected when it lies within the radius of the
  // goal with an obstacle-free segment to it.
  void note_goal_connection(std::uint32_t id);
  // The segment from x to node j is obstacle-free (checked anew, not cached).
  bool reversed_free(std::uint32_t j, const Vec2& x);
  // For an agent that turns: the turn at node `at` from its incoming heading to
  // `heading` is clear (always true at the root and for other agents).
  bool turn_free(std::uint32_t at, double heading);
  // For an agent that turns: node j, entered with heading `heading`, can turn
  // into the edge of each of its children.
  bool children_turns_free(std::uint32_t j, double heading);
  // Runs one collision check, its time counted as collision time (of the wiring).
  template <typename Check>
  bool timed_check(const Check& check) {
    double t = 0.0;
    bool ok = false;
    {
      Stopwatch w(timing_, t);
      ok = check();
    }
    timings_.collision_s += t;
    wiring_collision_s_ += t;
    return ok;
  }

  const MotionValidator& validator_;
  const LowLevelSettings& settings_;
  const RrtOptions& options_;
  double gamma_;
  std::size_t eta_max_;
  Rng& rng_;
  const TerminationCondition& stop_;
  const Sampler& sampler_;
  const char* name_;
  double speed_;
  Vec2 start_;
  Vec2 goal_;
  Rect sample_region_;
  bool turns_;      // validator.turns(): vertices are turns in place
  bool timing_on_;  // measure_timings
  bool timing_;     // timing this iteration (one in kTimedEvery)

  std::vector<Node> nodes_;
  std::unique_ptr<NearestNeighbors> nn_;
  std::vector<Neighbor> near_;
  std::vector<Candidate> cands_;
  std::vector<std::uint32_t> stack_;
  std::vector<std::uint32_t> goal_nodes_;  // nodes with an obstacle-free segment to the goal
  std::uint64_t iterations_ = 0;
  // Samples that added no node but count against the node budget (a variant's
  // pruning; the budget is nodes + spent).
  std::size_t spent_ = 0;
  std::uint64_t timed_iterations_ = 0;
  RrtTimings timings_;               // of the timed iterations only, scaled up at the end
  double wiring_s_ = 0.0;            // choose-parent + rewire, including their checks
  double wiring_collision_s_ = 0.0;  // the checks inside them

 private:
  Variant& self() { return static_cast<Variant&>(*this); }
  // One iteration; true if a node was added.
  bool iterate();
  // Puts the guide's points into the tree (RrtStar's constructor states how).
  void seed();
  RrtResult finish(Status status);
};

template <typename Variant, typename Node>
TreeSearch<Variant, Node>::TreeSearch(const MotionValidator& validator, const LowLevelSettings& settings,
                                      const RrtOptions& options, double gamma, std::size_t eta_max, Rng& rng,
                                      const TerminationCondition& stop, const Sampler& sampler,
                                      const char* name, bool measure_timings)
    : validator_(validator),
      settings_(settings),
      options_(options),
      gamma_(gamma),
      eta_max_(eta_max),
      rng_(rng),
      stop_(stop),
      sampler_(sampler),
      name_(name),
      speed_(validator.speed()),
      start_(validator.agent().start),
      goal_(validator.agent().goal),
      sample_region_(sampler.region()),
      turns_(validator.turns()),
      timing_on_(measure_timings),
      timing_(false) {}

template <typename Variant, typename Node>
RrtResult TreeSearch<Variant, Node>::run() {
  const auto t_begin = Stopwatch::Clock::now();
  const auto done = [&](Status status) {
    timing_ = false;  // the final goal selection is in the total only
    RrtResult r = finish(status);
    r.timings.total_s = std::chrono::duration<double>(Stopwatch::Clock::now() - t_begin).count();
    return r;
  };
  if (const char* why = unplannable(validator_, sample_region_)) {
    log(LogLevel::Debug, std::string(name_) + ": " + why);
    return done(Status::Infeasible);
  }
  const std::optional<Node> root = self().make_root();
  if (!root) return done(Status::Infeasible);
  const double cell = options_.grid_cell > 0.0 ? options_.grid_cell : 0.5 * settings_.neighbour_cap();
  nn_ = make_nearest_neighbors(options_.neighbors, sample_region_, cell);
  nodes_.reserve(eta_max_);
  nodes_.push_back(*root);
  nn_->add(start_);
  note_goal_connection(0);
  if (start_ == goal_ && self().may_stay_at_start() && validator_.arrival_valid(0.0))
    return done(Status::Solved);  // nothing can beat 0
  seed();
  if (Variant::kWaits && stop_.should_stop()) return done(stop_.reason().value_or(Status::Timeout));
  const std::uint64_t max_iterations = kIterationsPerNode * eta_max_;
  std::uint64_t last_added = 0;
  while (nodes_.size() + spent_ < eta_max_ && iterations_ < max_iterations) {
    if (iterations_ % kStopCheckEvery == 0 && stop_.should_stop())
      return done(stop_.reason().value_or(Status::Timeout));
    self().before_iteration();
    ++iterations_;
    timing_ = timing_on_ && iterations_ % kTimedEvery == 0;
    timed_iterations_ += timing_ ? 1 : 0;
    if (iterate()) last_added = iterations_;
    // A tree that has not reached the goal and stopped growing is boxed in (by
    // obstacles, or by bodies that pass or park around it): more samples only cost.
    if (!self().reached_goal() && iterations_ - last_added > stall_limit(nodes_.size())) break;
  }
  return done(Status::Solved);
}

template <typename Variant, typename Node>
bool TreeSearch<Variant, Node>::iterate() {
  const Vec2 s = sampler_(rng_);
  std::uint32_t nearest = 0;
  {
    Stopwatch w(timing_, timings_.nearest_s);
    nearest = static_cast<std::uint32_t>(nn_->nearest(s));
  }
  const Vec2 x = steer_towards(nodes_[nearest].p, s, settings_.step_length());
  if (x == nodes_[nearest].p) return false;
  if (self().pruned(x)) return false;
  // A sample inside an obstacle (a quarter of them on the benchmark maps) is
  // rejected by one point check, before any neighbour query.
  {
    Stopwatch w(timing_, timings_.collision_s);
    if (!validator_.point_clear(x)) return false;
  }
  if (self().insert(x, nearest)) return true;
  self().added_none();
  return false;
}

template <typename Variant, typename Node>
void TreeSearch<Variant, Node>::seed() {
  const Guide* guide = sampler_.guide();
  if (!guide) return;
  // With waits the guide's segments are cut into steps of at most the steering
  // length: among moving bodies a long edge is blocked at almost every
  // departure (and costly to time), where short ones let the agent wait part
  // of the way. Without waits the guide's points go in as they are.
  const double step = settings_.step_length();
  std::uint32_t last = 0;  // the latest guide node in the tree (the root at first)
  for (std::size_t k = 1; k < guide->points.size() && nodes_.size() < eta_max_; ++k) {
    const Vec2 a = guide->points[k - 1];
    const Vec2 b = guide->points[k];
    const double pieces = Variant::kWaits ? std::max(1.0, std::ceil((b - a).norm() / step)) : 1.0;
    for (double i = 1.0; i <= pieces && nodes_.size() < eta_max_; i += 1.0) {
      // Among many moving bodies one insertion can take milliseconds.
      if (Variant::kWaits && stop_.should_stop()) return;
      const Vec2 x = i < pieces ? Vec2(a + (i / pieces) * (b - a)) : b;
      if (x == nodes_[last].p || !validator_.point_clear(x)) continue;
      if (const std::optional<std::uint32_t> id = self().insert(x, last)) last = *id;
    }
  }
}

template <typename Variant, typename Node>
void TreeSearch<Variant, Node>::gather(const Vec2& x, std::uint32_t nearest) {
  const double r = rrt_star_radius(gamma_, nodes_.size() + 1, settings_.neighbour_cap());
  {
    Stopwatch w(timing_, timings_.nearest_s);
    nn_->within(x, r, near_);
  }
  Stopwatch w(timing_, wiring_s_);
  cands_.clear();
  bool has_nearest = false;
  for (const Neighbor& nb : near_) {
    const auto id = static_cast<std::uint32_t>(nb.id);
    const double d = std::sqrt(nb.dist2);
    cands_.push_back({id, d, self().cost_through(id, d), -1});
    has_nearest = has_nearest || id == nearest;
  }
  if (!has_nearest) {
    const double d = (nodes_[nearest].p - x).norm();
    cands_.push_back({nearest, d, self().cost_through(nearest, d), -1});
  }
}

template <typename Variant, typename Node>
std::uint32_t TreeSearch<Variant, Node>::attach(Node n, std::uint32_t parent) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  n.parent = parent;
  if (turns_) n.heading = validator_.edge_heading(nodes_[parent].p, n.p);
  n.next_sibling = nodes_[parent].first_child;
  nodes_[parent].first_child = id;
  nodes_.push_back(n);
  Stopwatch w(timing_, timings_.nearest_s);
  nn_->add(n.p);
  return id;
}

template <typename Variant, typename Node>
void TreeSearch<Variant, Node>::relink(std::uint32_t x, std::uint32_t parent) {
  Node& n = nodes_[x];
  std::uint32_t* link = &nodes_[n.parent].first_child;
  while (*link != x) link = &nodes_[*link].next_sibling;
  *link = n.next_sibling;
  n.parent = parent;
  n.next_sibling = nodes_[parent].first_child;
  nodes_[parent].first_child = x;
}

template <typename Variant, typename Node>
void TreeSearch<Variant, Node>::note_goal_connection(std::uint32_t id) {
  const Vec2& p = nodes_[id].p;
  const double d = (p - goal_).norm();
  if (d > rrt_star_radius(gamma_, nodes_.size(), settings_.neighbour_cap())) return;
  if (d != 0.0) {
    Stopwatch w(timing_, timings_.collision_s);
    if (!validator_.segment_obstacle_free(p, goal_)) return;
  }
  goal_nodes_.push_back(id);
  self().on_goal_connection(id);
}

template <typename Variant, typename Node>
bool TreeSearch<Variant, Node>::reversed_free(std::uint32_t j, const Vec2& x) {
  return timed_check([&] { return validator_.segment_obstacle_free(x, nodes_[j].p); });
}

template <typename Variant, typename Node>
bool TreeSearch<Variant, Node>::turn_free(std::uint32_t at, double heading) {
  if (!turns_ || at == 0) return true;
  return timed_check([&] { return validator_.turn_clear(nodes_[at].p, nodes_[at].heading, heading); });
}

template <typename Variant, typename Node>
bool TreeSearch<Variant, Node>::children_turns_free(std::uint32_t j, double heading) {
  if (!turns_) return true;
  return timed_check([&] {
    for (std::uint32_t c = nodes_[j].first_child; c != kNone; c = nodes_[c].next_sibling)
      if (!validator_.turn_clear(nodes_[j].p, heading, nodes_[c].heading)) return false;
    return true;
  });
}

template <typename Variant, typename Node>
RrtResult TreeSearch<Variant, Node>::finish(Status status) {
  RrtResult r;
  r.nodes = nodes_.size();
  r.iterations = iterations_;
  const std::optional<GoalPick> best = nodes_.empty() ? std::nullopt : self().best_goal();
  if (best) {
    for (std::uint32_t v = best->id; v != kNone; v = nodes_[v].parent) r.path.push_back(nodes_[v].p);
    std::reverse(r.path.begin(), r.path.end());
    if (r.path.back() != goal_) r.path.push_back(goal_);
    for (std::size_t k = 1; k < r.path.size(); ++k) r.cost += (r.path[k] - r.path[k - 1]).norm();
    r.arrival = Variant::kWaits ? best->arrival : r.cost / speed_;
  }
  r.status = (status == Status::Solved && !best) ? Status::Infeasible : status;
  if (settings_.keep_tree) {
    r.tree_edges.reserve(nodes_.size());
    for (const Node& n : nodes_)
      if (n.parent != kNone) r.tree_edges.emplace_back(nodes_[n.parent].p, n.p);
  }
  // Scale the timed iterations' split up to all iterations.
  const double scale =
      timed_iterations_ > 0 ? static_cast<double>(iterations_) / static_cast<double>(timed_iterations_) : 0.0;
  r.timings.nearest_s = scale * timings_.nearest_s;
  r.timings.collision_s = scale * timings_.collision_s;
  r.timings.rewire_s = scale * std::max(0.0, wiring_s_ - wiring_collision_s_);
  if (r.status == Status::Infeasible) {
    std::ostringstream msg;
    msg << name_ << ": no goal connection after " << iterations_ << " iterations (" << nodes_.size()
        << " nodes)";
    log(LogLevel::Debug, msg.str());
  }
  return r;
}

}  // namespace cecbs::rrt_detail
