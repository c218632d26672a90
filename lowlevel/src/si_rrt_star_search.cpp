#include "si_rrt_star_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cecbs/core/logger.hpp"

namespace cecbs::rrt_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Safe intervals kept per sampled point: the earliest ones and the last (the
// one that stays open, where a goal is reached); more are rare and far in time.
constexpr std::size_t kMaxWindows = 8;
// Iterations between two refreshes of the best goal arrival.
constexpr std::uint64_t kRefreshEvery = 256;

}  // namespace

// Only the total time is measured: the departures timed by WaitTiming carry no
// stopwatch, so a split would leave their share out.
SiSearch::SiSearch(const MotionValidator& validator, const LowLevelSettings& settings,
                   const RrtOptions& options, double gamma, std::size_t eta_max, Rng& rng,
                   const TerminationCondition& stop, const Sampler& sampler)
    : TreeSearch(validator, settings, options, gamma, eta_max, rng, stop, sampler, "SI-RRT*", false),
      wait_timing_(validator),
      has_heading_(validator.has_heading()),
      park_(validator.at_goal() == AtGoal::Park) {}

std::optional<SiNode> SiSearch::make_root() {
  const std::vector<TimeInterval> start_windows = wait_timing_.safe_intervals(start_);
  if (start_windows.empty() || start_windows.front().lo > 0.0) {
    log(LogLevel::Debug, "SI-RRT*: the start is not safe at t = 0");
    return std::nullopt;
  }
  goal_windows_ = wait_timing_.safe_intervals(goal_);
  if (park_ && (goal_windows_.empty() || goal_windows_.back().hi < kInf)) {
    // Some body stays on the goal for ever: no arrival can park there.
    log(LogLevel::Debug, "SI-RRT*: the goal is blocked for ever");
    return std::nullopt;
  }
  SiNode root;
  root.p = start_;
  root.window = start_windows.front();
  return root;
}

bool SiSearch::may_stay_at_start() const {
  return !park_ || nodes_[0].window.hi == kInf;
}

bool SiSearch::pruned(const Vec2& x) {
  // Once the goal is reached, a sample that adds no vertex spends one unit of
  // the budget too (SI-RRT* counts iterations): the bound then shortens the
  // search instead of making it run to the iteration cap.
  const bool beyond = best_arrival_ < kInf && (x - start_).norm() / speed_ + to_goal(x) >= best_arrival_;
  if (beyond) ++spent_;
  return beyond;
}

void SiSearch::added_none() {
  if (best_arrival_ < kInf) ++spent_;
}

void SiSearch::before_iteration() {
  if (iterations_ % kRefreshEvery == 0) best_goal();
}

void SiSearch::on_goal_connection(std::uint32_t id) {
  if (const std::optional<double> t = goal_arrival(id)) best_arrival_ = std::min(best_arrival_, *t);
}

bool SiSearch::reached_goal() const {
  return best_arrival_ < kInf;
}

bool SiSearch::edge_free(Candidate& c, const Vec2& x) {
  if (c.free < 0) {
    const Vec2& p = nodes_[c.id].p;
    const bool ok =
        validator_.segment_obstacle_free(p, x) && (!turns_ || turn_free(c.id, validator_.edge_heading(p, x)));
    c.free = ok ? 1 : 0;
  }
  return c.free == 1;
}

std::optional<SiSearch::Arrival> SiSearch::arrival_from(std::uint32_t from, const Vec2& x,
                                                        const TimeInterval& window, double cap) {
  const SiNode& n = nodes_[from];
  const double h = has_heading_ ? validator_.edge_heading(n.p, x) : 0.0;
  const double hi = std::min(window.hi, cap);
  if (!(window.lo <= hi)) return std::nullopt;
  const std::optional<double> y =
      wait_timing_.earliest_departure({n.p, h}, {x, h}, n.arrive, n.window.hi, window.lo, hi);
  if (!y) return std::nullopt;
  return Arrival{*y + (x - n.p).norm() / speed_, *y};
}

std::uint32_t SiSearch::add_node(const Vec2& x, const TimeInterval& window, std::uint32_t parent,
                                 const Arrival& a, double edge) {
  SiNode n;
  n.p = x;
  n.window = window;
  n.arrive = a.arrive;
  n.depart = a.depart;
  n.edge = edge;
  return attach(n, parent);
}

void SiSearch::propagate(std::uint32_t x) {
  // Children of a vertex that now arrives earlier may leave earlier; their old
  // departures stay valid (same interval, a longer wait), so a failed
  // recomputation keeps them.
  stack_.clear();
  stack_.push_back(x);
  while (!stack_.empty()) {
    const std::uint32_t y = stack_.back();
    stack_.pop_back();
    for (std::uint32_t c = nodes_[y].first_child; c != kNone; c = nodes_[c].next_sibling) {
      const std::optional<Arrival> a = arrival_from(y, nodes_[c].p, nodes_[c].window, nodes_[c].arrive);
      if (!a || !(a->arrive < nodes_[c].arrive)) continue;
      nodes_[c].arrive = a->arrive;
      nodes_[c].depart = a->depart;
      stack_.push_back(c);
    }
  }
}

void SiSearch::rewire(std::uint32_t x) {
  const Vec2 px = nodes_[x].p;
  for (Candidate& c : cands_) {
    const std::uint32_t j = c.id;
    if (j == nodes_[x].parent || nodes_[j].p == px) continue;
    // Arrivals grow strictly along every branch, so an ancestor of x never passes this.
    const double lower = nodes_[x].arrive + c.dist / speed_;
    if (!(lower < nodes_[j].arrive)) continue;
    const double h = to_goal(nodes_[j].p);
    if (lower + h >= best_arrival_) continue;
    // The segment j -> x was checked (or not) above; a body that turns with its
    // path sweeps x -> j heading the other way, so it is checked anew.
    if (turns_ ? !reversed_free(j, px) : !edge_free(c, px)) continue;
    const double heading = turns_ ? validator_.edge_heading(px, nodes_[j].p) : 0.0;
    if (turns_ && (!turn_free(x, heading) || !children_turns_free(j, heading))) continue;
    const std::optional<Arrival> a =
        arrival_from(x, nodes_[j].p, nodes_[j].window, std::min(nodes_[j].arrive, best_arrival_ - h));
    if (!a || !(a->arrive < nodes_[j].arrive) || a->arrive + h >= best_arrival_) continue;
    relink(j, x);
    nodes_[j].arrive = a->arrive;
    nodes_[j].depart = a->depart;
    nodes_[j].edge = c.dist;
    if (turns_) nodes_[j].heading = heading;
    propagate(j);
  }
}

std::optional<std::uint32_t> SiSearch::insert(const Vec2& x, std::uint32_t nearest) {
  std::vector<TimeInterval> windows = wait_timing_.safe_intervals(x);
  keep_earliest_and_last(windows, kMaxWindows);
  if (windows.empty()) return std::nullopt;
  gather(x, nearest);
  std::sort(cands_.begin(), cands_.end(), [](const Candidate& a, const Candidate& b) {
    return a.via < b.via || (a.via == b.via && a.id < b.id);
  });
  std::vector<std::uint32_t> added;
  const double h = to_goal(x);
  for (const TimeInterval& w : windows) {
    if (w.lo + h >= best_arrival_) break;  // the windows are in time order
    std::optional<Arrival> best;
    std::uint32_t parent = kNone;
    double edge = 0.0;
    for (Candidate& c : cands_) {
      const double lower = std::max(c.via, w.lo);
      if ((best && lower >= best->arrive) || lower + h >= best_arrival_) break;
      if (nodes_[c.id].window.hi + c.dist / speed_ < w.lo) continue;  // must leave before w opens
      if (!edge_free(c, x)) continue;
      const double cap = std::min(best ? best->arrive : kInf, best_arrival_ - h);
      const std::optional<Arrival> a = arrival_from(c.id, x, w, cap);
      if (a && a->arrive + h < best_arrival_ && (!best || a->arrive < best->arrive)) {
        best = a;
        parent = c.id;
        edge = c.dist;
      }
    }
    if (best) added.push_back(add_node(x, w, parent, *best, edge));
    if (nodes_.size() >= eta_max_) break;
  }
  for (const std::uint32_t id : added) {
    rewire(id);
    note_goal_connection(id);
  }
  if (added.empty()) return std::nullopt;
  return added.front();
}

std::optional<GoalPick> SiSearch::best_goal() {
  std::sort(goal_nodes_.begin(), goal_nodes_.end(), [&](std::uint32_t a, std::uint32_t b) {
    const double ta = nodes_[a].arrive + to_goal(nodes_[a].p);
    const double tb = nodes_[b].arrive + to_goal(nodes_[b].p);
    return ta < tb || (ta == tb && a < b);
  });
  std::optional<GoalPick> best;
  for (const std::uint32_t id : goal_nodes_) {
    const SiNode& n = nodes_[id];
    if (best && n.arrive + to_goal(n.p) >= best->arrival) break;
    const std::optional<double> arrive = goal_arrival(id);
    if (arrive && (!best || *arrive < best->arrival)) best = GoalPick{id, *arrive};
  }
  if (best) best_arrival_ = std::min(best_arrival_, best->arrival);
  return best;
}

std::optional<double> SiSearch::goal_arrival(std::uint32_t id) {
  if (goal_windows_.empty()) return std::nullopt;
  // Parked for good: the goal's last interval, which must stay open.
  const TimeInterval last = goal_windows_.back();
  if (park_ && last.hi < kInf) return std::nullopt;
  const SiNode& n = nodes_[id];
  double arrive = n.arrive;
  double h = n.heading;
  if (n.p == goal_) {
    if (park_ && n.window.hi < kInf) return std::nullopt;
  } else {
    h = validator_.edge_heading(n.p, goal_);
    if (!turn_free(id, h)) return std::nullopt;
    const TimeInterval target = park_ ? last : TimeInterval{0.0, kInf};
    const std::optional<double> y =
        wait_timing_.earliest_departure({n.p, h}, {goal_, h}, n.arrive, n.window.hi, target.lo, target.hi);
    if (!y) return std::nullopt;
    arrive = *y + to_goal(n.p);
  }
  if (!validator_.arrival_valid(arrive, h)) return std::nullopt;
  return arrive;
}

}  // namespace cecbs::rrt_detail
