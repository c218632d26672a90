#include "rrt_star_search.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cecbs/core/logger.hpp"

namespace cecbs::rrt_detail {

Search::Search(const MotionValidator& validator, const LowLevelSettings& settings, const RrtOptions& options,
               double gamma, std::size_t eta_max, Rng& rng, const TerminationCondition& stop,
               const Sampler& sampler)
    : validator_(validator),
      settings_(settings),
      options_(options),
      gamma_(gamma),
      eta_max_(eta_max),
      rng_(rng),
      stop_(stop),
      sampler_(sampler),
      speed_(validator.speed()),
      start_(validator.agent().start),
      goal_(validator.agent().goal),
      sample_region_(sampler.region()),
      turns_(validator.turns()),
      timing_on_(options.measure_timings),
      timing_(false) {}

Vec2 Search::steer(const Vec2& from, const Vec2& to) const {
  return steer_towards(from, to, settings_.step_length());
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

bool Search::reversed_free(std::uint32_t j, const Vec2& x) {
  return timed_check([&] { return validator_.segment_obstacle_free(x, nodes_[j].p); });
}

bool Search::turn_free(std::uint32_t at, double heading) {
  if (!turns_ || at == 0) return true;
  return timed_check([&] { return validator_.turn_clear(nodes_[at].p, nodes_[at].heading, heading); });
}

bool Search::children_turns_free(std::uint32_t j, double heading) {
  if (!turns_) return true;
  return timed_check([&] {
    for (std::uint32_t c = nodes_[j].first_child; c != kNone; c = nodes_[c].next_sibling)
      if (!validator_.turn_clear(nodes_[j].p, heading, nodes_[c].heading)) return false;
    return true;
  });
}

void Search::gather(const Vec2& x, std::uint32_t nearest) {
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
    cands_.push_back({id, d, nodes_[id].cost + d, -1});
    has_nearest = has_nearest || id == nearest;
  }
  if (!has_nearest) {
    const double d = (nodes_[nearest].p - x).norm();
    cands_.push_back({nearest, d, nodes_[nearest].cost + d, -1});
  }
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
    return a.total < b.total || (a.total == b.total && a.id < b.id);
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
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  Node n;
  n.p = x;
  n.cost = nodes_[c.id].cost + c.dist;
  n.edge = c.dist;
  n.parent = c.id;
  if (turns_) n.heading = validator_.edge_heading(nodes_[c.id].p, x);
  n.next_sibling = nodes_[c.id].first_child;
  nodes_[c.id].first_child = id;
  nodes_.push_back(n);
  Stopwatch w(timing_, timings_.nearest_s);
  nn_->add(x);
  return id;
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
  Node& n = nodes_[x];
  // Unlink x from its old parent's child list.
  std::uint32_t* link = &nodes_[n.parent].first_child;
  while (*link != x) link = &nodes_[*link].next_sibling;
  *link = n.next_sibling;
  n.parent = parent;
  n.edge = edge;
  n.next_sibling = nodes_[parent].first_child;
  nodes_[parent].first_child = x;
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

void Search::note_goal_connection(std::uint32_t id) {
  const Vec2& p = nodes_[id].p;
  const double d = (p - goal_).norm();
  if (d > rrt_star_radius(gamma_, nodes_.size(), settings_.neighbour_cap())) return;
  bool ok = d == 0.0;
  if (!ok) {
    Stopwatch w(timing_, timings_.collision_s);
    ok = validator_.segment_obstacle_free(p, goal_);
  }
  if (ok) goal_nodes_.push_back(id);
}

std::optional<std::uint32_t> Search::best_goal() {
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
    return o.id;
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

void Search::seed() {
  const Guide* guide = sampler_.guide();
  if (!guide) return;
  std::uint32_t last = 0;  // the latest guide point in the tree (the root at first)
  for (std::size_t k = 1; k < guide->points.size() && nodes_.size() < eta_max_; ++k) {
    const Vec2& x = guide->points[k];
    if (x == nodes_[last].p || !validator_.point_clear(x)) continue;
    if (const std::optional<std::uint32_t> id = insert(x, last)) last = *id;
  }
}

bool Search::iterate() {
  const Vec2 s = sampler_(rng_);
  std::uint32_t nearest = 0;
  {
    Stopwatch w(timing_, timings_.nearest_s);
    nearest = static_cast<std::uint32_t>(nn_->nearest(s));
  }
  const Vec2 x = steer(nodes_[nearest].p, s);
  if (x == nodes_[nearest].p) return false;
  // A sample inside an obstacle (a quarter of them on the benchmark maps) is
  // rejected by one point check, before any neighbour query.
  {
    Stopwatch w(timing_, timings_.collision_s);
    if (!validator_.point_clear(x)) return false;
  }
  return insert(x, nearest).has_value();
}

RrtResult Search::run() {
  const auto t_begin = Stopwatch::Clock::now();
  const auto done = [&](Status status) {
    timing_ = false;  // the final goal selection is in the total only
    RrtResult r = finish(status);
    r.timings.total_s = std::chrono::duration<double>(Stopwatch::Clock::now() - t_begin).count();
    return r;
  };
  if (const char* why = unplannable(validator_, sample_region_)) {
    log(LogLevel::Debug, std::string("RRT*: ") + why);
    return done(Status::Infeasible);
  }
  const double cell = options_.grid_cell > 0.0 ? options_.grid_cell : 0.5 * settings_.neighbour_cap();
  nn_ = make_nearest_neighbors(options_.neighbors, sample_region_, cell);
  nodes_.reserve(eta_max_);
  nodes_.push_back(Node{start_, 0.0, 0.0, kNone, kNone, kNone});
  nn_->add(start_);
  note_goal_connection(0);
  if (start_ == goal_ && validator_.arrival_valid(0.0)) return done(Status::Solved);  // nothing can beat 0
  seed();
  const std::uint64_t max_iterations = kIterationsPerNode * eta_max_;
  std::uint64_t last_added = 0;
  while (nodes_.size() < eta_max_ && iterations_ < max_iterations) {
    if (iterations_ % kStopCheckEvery == 0 && stop_.should_stop())
      return done(stop_.reason().value_or(Status::Timeout));
    ++iterations_;
    timing_ = timing_on_ && iterations_ % kTimedEvery == 0;
    timed_iterations_ += timing_ ? 1 : 0;
    if (iterate()) last_added = iterations_;
    // A tree that has not reached the goal and stopped growing is boxed in.
    if (goal_nodes_.empty() && iterations_ - last_added > stall_limit(nodes_.size())) break;
  }
  return done(Status::Solved);
}

RrtResult Search::finish(Status status) {
  RrtResult r;
  r.nodes = nodes_.size();
  r.iterations = iterations_;
  const std::optional<std::uint32_t> best = nodes_.empty() ? std::nullopt : best_goal();
  if (best) {
    for (std::uint32_t v = *best; v != kNone; v = nodes_[v].parent) r.path.push_back(nodes_[v].p);
    std::reverse(r.path.begin(), r.path.end());
    if (r.path.back() != goal_) r.path.push_back(goal_);
    for (std::size_t k = 1; k < r.path.size(); ++k) r.cost += (r.path[k] - r.path[k - 1]).norm();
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
    msg << "RRT*: no goal connection after " << iterations_ << " iterations (" << nodes_.size() << " nodes)";
    log(LogLevel::Debug, msg.str());
  }
  return r;
}

}  // namespace cecbs::rrt_detail
