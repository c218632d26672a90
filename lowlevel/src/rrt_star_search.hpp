#pragma once
// Private to rrt_star*.cpp: the state of one RrtStar::plan call, with the
// iteration split into sample / steer / choose_parent / rewire.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "cecbs/lowlevel/nearest_neighbors.hpp"
#include "cecbs/lowlevel/rrt_star.hpp"
#include "rrt_sampler.hpp"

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

struct Node {
  Vec2 p;
  double cost = 0.0;  // arc length from the start; arrival time = cost / speed
  double edge = 0.0;  // length of the edge from the parent
  // Heading of the edge from the parent [rad], kept only for an agent that
  // turns (MotionValidator::turns()); the root has none (the start heading is free).
  double heading = 0.0;
  std::uint32_t parent = kNone;
  std::uint32_t first_child = kNone;
  std::uint32_t next_sibling = kNone;
};

// A neighbour of the node being added, with its cost through that neighbour.
struct Candidate {
  std::uint32_t id;
  double dist;       // |p_id - x|
  double total;      // cost_id + dist
  std::int8_t free;  // obstacle check of the segment: -1 unknown, 0 blocked, 1 clear
};

// Accumulates wall time into a counter when timing is on (one clock read at
// each end; nothing at all when off). A clock read costs 30-70 ns here, as much
// as a nearest-neighbour query, so the search times one iteration in
// kTimedEvery and scales the split up: the split is an estimate, the total is
// measured.
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;
  Stopwatch(bool on, double& acc) : on_(on), acc_(acc) {
    if (on_) t0_ = Clock::now();
  }
  ~Stopwatch() {
    if (on_) acc_ += std::chrono::duration<double>(Clock::now() - t0_).count();
  }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  bool on_;
  double& acc_;
  Clock::time_point t0_;
};

class Search {
 public:
  Search(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
         double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
         const Sampler& sampler);
  RrtResult run();

 private:
  // One iteration; true if a node was added.
  bool iterate();
  // Adds x through its cheapest valid parent among its neighbours and
  // `nearest` (always a candidate), then rewires; the new node, if any.
  std::optional<std::uint32_t> insert(const Vec2& x, std::uint32_t nearest);
  // Puts the guide's points into the tree (RrtStar's constructor states how).
  void seed();
  Vec2 steer(const Vec2& from, const Vec2& to) const;
  // Fills cands_ with the neighbours of x (within the radius, plus `nearest`).
  void gather(const Vec2& x, std::uint32_t nearest);
  // Index into cands_ of the cheapest valid parent of x, if any: the cheapest
  // candidate is found by one scan and is almost always valid; only when it is
  // not are the candidates sorted (by cost through them, then id).
  std::optional<std::size_t> choose_parent(const Vec2& x);
  bool parent_valid(std::size_t cand_index, const Vec2& x);
  std::uint32_t add_node(const Vec2& x, std::size_t parent_cand);
  void rewire(std::uint32_t x, std::uint32_t parent);
  bool subtree_constraint_free(std::uint32_t x, double delta);
  void reparent(std::uint32_t x, std::uint32_t parent, double edge);
  void note_goal_connection(std::uint32_t id);
  std::optional<std::uint32_t> best_goal();
  bool obstacle_free(std::size_t cand_index, const Vec2& x);
  // The segment from x to node j is obstacle-free (checked anew, not cached).
  bool reversed_free(std::uint32_t j, const Vec2& x);
  bool constraint_free(const Vec2& a, double cost_a, const Vec2& b);
  // For an agent that turns: the turn at node `at` from its incoming heading to
  // `heading` is clear (always true at the root and for other agents).
  bool turn_free(std::uint32_t at, double heading);
  // For an agent that turns: node j, entered with heading `heading`, can turn
  // into the edge of each of its children.
  bool children_turns_free(std::uint32_t j, double heading);
  RrtResult finish(Status status);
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
  double speed_;
  Vec2 start_;
  Vec2 goal_;
  Rect sample_region_;
  bool turns_;      // validator.turns(): vertices are turns in place
  bool timing_on_;  // options.measure_timings
  bool timing_;     // timing this iteration (one in kTimedEvery)

  std::vector<Node> nodes_;
  std::unique_ptr<NearestNeighbors> nn_;
  std::vector<Neighbor> near_;
  std::vector<Candidate> cands_;
  std::vector<std::uint32_t> stack_;
  std::vector<std::uint32_t> goal_nodes_;  // nodes with an obstacle-free segment to the goal
  std::uint64_t iterations_ = 0;
  std::uint64_t timed_iterations_ = 0;
  RrtTimings timings_;               // of the timed iterations only, scaled up at the end
  double wiring_s_ = 0.0;            // choose-parent + rewire, including their checks
  double wiring_collision_s_ = 0.0;  // the checks inside them
};

}  // namespace cecbs::rrt_detail
