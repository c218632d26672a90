#include "rrt_star_search.hpp"

#include <algorithm>
#include <vector>

namespace cecbs::rrt_detail {

Search::Search(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
               double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
               const Sampler& sampler)
    : TreeSearch(validator, settings, options, gamma, eta_max, rng, stop, sampler, "RRT*",
                 options.measure_timings) {}

std::optional<Node> Search::make_root() const {
  // No cost, no edge, no heading of its own (0, as arrival_valid takes it
  // when the start is the goal), no parent and no children.
  return Node{.p = start_};
}

bool Search::obstacle_free(std::size_t cand_index, const Vec2& x) {
  Candidate& c = cands_[cand_index];
  if (c.free < 0)
    c.free = timed_check([&] { return validator_.segment_obstacle_free(nodes_[c.id].p, x); }) ? 1 : 0;
  return c.free == 1;
}

bool Search::constraint_free(const Vec2& a, double cost_a, const Vec2& b) {
  if (!validator_.has_constraints()) return true;
  return timed_check([&] { return validator_.segment_constraint_free(a, b, cost_a / speed_); });
}

bool Search::parent_valid(std::size_t cand_index, const Vec2& x) {
  const std::uint32_t id = cands_[cand_index].id;
  const Node& n = nodes_[id];
  return obstacle_free(cand_index, x) && constraint_free(n.p, n.cost, x) &&
         (!turns_ || turn_free(id, validator_.edge_heading(n.p, x)));
}

std::optional<std::size_t> Search::choose_parent(const Vec2& x) {
  Stopwatch w(timing_, wiring_s_);
  // Order: cost through the candidate, ties by id (so it is not the neighbour
  // structure's listing order that decides).
  const auto before = [](const Candidate& a, const Candidate& b) {
    return a.via < b.via || (a.via == b.via && a.id < b.id);
  };
  const auto best = std::min_element(cands_.begin(), cands_.end(), before);
  const auto best_index = static_cast<std::size_t>(best - cands_.begin());
  if (parent_valid(best_index, x)) return best_index;
  const std::uint32_t failed = best->id;
  std::sort(cands_.begin(), cands_.end(), before);
  for (std::size_t i = 0; i < cands_.size(); ++i)
    if (cands_[i].id != failed && parent_valid(i, x)) return i;
  return std::nullopt;
}

std::uint32_t Search::add_node(const Vec2& x, std::size_t parent_cand) {
  const Candidate& c = cands_[parent_cand];
  Node n;
  n.p = x;
  n.cost = nodes_[c.id].cost + c.dist;
  n.edge = c.dist;
  return attach(n, c.id);
}

bool Search::subtree_constraint_free(std::uint32_t x, double delta) {
  double t = 0.0;
  bool ok = true;
  {
    Stopwatch w(timing_, t);
    stack_.clear();
    stack_.push_back(x);
    while (ok && !stack_.empty()) {
      const Node& n = nodes_[stack_.back()];
      stack_.pop_back();
      const double cost = n.cost + delta;  // the shifted cost of n
      for (std::uint32_t c = n.first_child; c != kNone && ok; c = nodes_[c].next_sibling) {
        const Node& child = nodes_[c];
        ok = validator_.motion_constraint_free(n.p, cost / speed_, child.p, (cost + child.edge) / speed_);
        stack_.push_back(c);
      }
    }
  }
  timings_.collision_s += t;
  wiring_collision_s_ += t;
  return ok;
}

void Search::reparent(std::uint32_t x, std::uint32_t parent, double edge) {
  relink(x, parent);
  nodes_[x].edge = edge;
  // Costs of the subtree: parent cost + edge, top down.
  stack_.clear();
  stack_.push_back(x);
  while (!stack_.empty()) {
    const std::uint32_t y = stack_.back();
    stack_.pop_back();
    nodes_[y].cost = nodes_[nodes_[y].parent].cost + nodes_[y].edge;
    for (std::uint32_t c = nodes_[y].first_child; c != kNone; c = nodes_[c].next_sibling) stack_.push_back(c);
  }
}

void Search::rewire(std::uint32_t x, std::uint32_t parent) {
  Stopwatch w(timing_, wiring_s_);
  const Vec2 px = nodes_[x].p;
  for (std::size_t i = 0; i < cands_.size(); ++i) {
    const std::uint32_t j = cands_[i].id;
    if (j == parent) continue;
    const double new_cost = nodes_[x].cost + cands_[i].dist;
    if (!(new_cost < nodes_[j].cost)) continue;
    // The segment x -> j is the segment j -> x already checked (or not) above;
    // not for a body that turns with its path: it sweeps x -> j heading the
    // other way, which differs unless the body is centrally symmetric.
    if (!(turns_ ? reversed_free(j, px) : obstacle_free(i, px))) continue;
    if (!constraint_free(px, nodes_[x].cost, nodes_[j].p)) continue;
    if (validator_.has_constraints() && !subtree_constraint_free(j, new_cost - nodes_[j].cost)) continue;
    if (turns_) {
      const double h = validator_.edge_heading(px, nodes_[j].p);
      if (!turn_free(x, h) || !children_turns_free(j, h)) continue;
      nodes_[j].heading = h;
    }
    reparent(j, x, cands_[i].dist);
  }
}

std::optional<GoalPick> Search::best_goal() {
  struct Option {
    double total;
    std::uint32_t id;
  };
  std::vector<Option> options;
  options.reserve(goal_nodes_.size());
  for (std::uint32_t id : goal_nodes_)
    options.push_back({nodes_[id].cost + (nodes_[id].p - goal_).norm(), id});
  std::sort(options.begin(), options.end(), [](const Option& a, const Option& b) {
    return a.total < b.total || (a.total == b.total && a.id < b.id);
  });
  Stopwatch w(timing_, timings_.collision_s);
  for (const Option& o : options) {
    const Node& n = nodes_[o.id];
    // Costs may have dropped by rewiring since the connection was recorded, so
    // the times are those of now.
    if (n.p != goal_ && !validator_.segment_constraint_free(n.p, goal_, n.cost / speed_)) continue;
    const double h_goal = n.p != goal_ ? validator_.edge_heading(n.p, goal_) : n.heading;
    if (n.p != goal_ && !turn_free(o.id, h_goal)) continue;
    if (!validator_.arrival_valid(o.total / speed_, h_goal)) continue;
    return GoalPick{o.id, o.total / speed_};
  }
  return std::nullopt;
}

std::optional<std::uint32_t> Search::insert(const Vec2& x, std::uint32_t nearest) {
  gather(x, nearest);
  const std::optional<std::size_t> parent = choose_parent(x);
  if (!parent) return std::nullopt;
  const std::uint32_t parent_id = cands_[*parent].id;
  const std::uint32_t id = add_node(x, *parent);
  rewire(id, parent_id);
  note_goal_connection(id);
  return id;
}

}  // namespace cecbs::rrt_detail
