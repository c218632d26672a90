#include "car_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_set>
#include <utility>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/kinematics.hpp"

namespace cecbs::car_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A box that holds the reference point's arc from a to b: the chord's box
// grown by the arc's bulge.
void arc_box(const TimedPoint& a, const TimedPoint& b, Vec2& lo, Vec2& hi) {
  const double bulge = arc_bulge({a.p, a.theta}, {b.p, b.theta});
  lo = a.p.cwiseMin(b.p).array() - bulge;
  hi = a.p.cwiseMax(b.p).array() + bulge;
}

}  // namespace

double arrival(double t0, double len, double speed) {
  double t = t0 + len / speed;
  while (len > speed * (t - t0)) t = std::nextafter(t, kInf);
  return t;
}

std::optional<Trajectory> slice(const Trajectory& tr, double t0, double t1, bool park) {
  if (!park && t0 > tr.end_time()) return std::nullopt;
  return between(tr, t0, park ? t1 : std::max(t0, std::min(t1, tr.end_time())));
}

CarObstacles::CarObstacles(const Body& body, const std::vector<Constraint>& constraints,
                           const MovingBodies* others, int self, AtGoal at_goal)
    : body_(body), constraints_(constraints), others_(others), self_(self), at_goal_(at_goal) {
  if (others_) {
    for (std::size_t j = 0; j < others_->size(); ++j) {
      if (static_cast<int>(j) == self_ || !others_->trajectory(static_cast<int>(j))) continue;
      ++others_count_;
      quiet_after_ = std::max(quiet_after_, others_->trajectory(static_cast<int>(j))->end_time());
    }
  }
  for (const Constraint& c : constraints_) {
    quiet_after_ = std::max({quiet_after_, c.t_from, c.path.end_time()});
    if (std::isfinite(c.t_to)) quiet_after_ = std::max(quiet_after_, c.t_to);
  }
}

bool CarObstacles::others_clear(const Trajectory& mine, const Vec2& lo, const Vec2& hi, double t0,
                                double t1) const {
  if (others_count_ == 0) return true;
  thread_local std::vector<std::uint32_t> near;
  near.clear();
  others_->near(lo, hi, body_.bounding_radius(), t0, t1, self_, near);
  std::sort(near.begin(), near.end());
  const bool park = at_goal_ == AtGoal::Park;
  for (const std::uint32_t j : near) {
    const auto& tj = others_->trajectory(static_cast<int>(j));
    if (!tj) continue;
    const std::optional<Trajectory> sj = slice(*tj, t0, t1, park);
    if (!sj) continue;
    if (first_schedule_contact(body_, mine, others_->body(static_cast<int>(j)), *sj, AtGoal::Vanish))
      return false;
  }
  return true;
}

bool CarObstacles::constraints_clear(const Trajectory& mine, double t0, double t1) const {
  for (const Constraint& c : constraints_) {
    const double lo = std::max(t0, c.t_from);
    const double hi = std::min(t1, c.t_to);
    if (lo > hi) continue;
    const std::optional<Trajectory> mw = slice(mine, lo, hi, true);
    const std::optional<Trajectory> cw = slice(c.path, lo, hi, true);
    if (c.body) {
      if (first_schedule_contact(body_, *mw, *c.body, *cw, AtGoal::Vanish)) return false;
    } else {
      // The disk of c.radius about the other's centre against the car's reference point.
      const Body point = Body::disk(1e-9 * std::max(1.0, c.radius));
      if (first_schedule_contact(point, *mw, Body::disk(c.radius), *cw, AtGoal::Vanish)) return false;
    }
  }
  return true;
}

bool CarObstacles::piece_clear(const TimedPoint& a, const TimedPoint& b) const {
  const Trajectory mine({a, b}, Trajectory::Segments::Arcs);
  Vec2 lo;
  Vec2 hi;
  arc_box(a, b, lo, hi);
  return constraints_clear(mine, a.t, b.t) && others_clear(mine, lo, hi, a.t, b.t);
}

bool CarObstacles::parked_clear(const Pose& q, double t) const {
  if (at_goal_ == AtGoal::Vanish) return true;
  const double end = std::max(t, quiet_after_) + 1.0;
  const TimedPoint a{q.p, t, q.theta};
  const TimedPoint b{q.p, end, q.theta};
  const Trajectory mine({a, b}, Trajectory::Segments::Arcs);
  return constraints_clear(mine, t, end) && others_clear(mine, q.p, q.p, t, kInf);
}

bool CarObstacles::schedule_clear(const Trajectory& tr) const {
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    if (!piece_clear(tr[k], tr[k + 1])) return false;
  if (tr.front().t > 0.0 && !piece_clear({tr.front().p, 0.0, tr.front().theta}, tr.front())) return false;
  return parked_clear({tr.back().p, tr.back().theta}, tr.back().t);
}

StaticBlock CarObstacles::parked_block() const {
  if (at_goal_ != AtGoal::Park || others_count_ == 0) return {};
  std::vector<std::pair<Body, Pose>> parked;
  for (std::size_t j = 0; j < others_->size(); ++j) {
    const auto& tj = others_->trajectory(static_cast<int>(j));
    if (static_cast<int>(j) == self_ || !tj) continue;
    parked.emplace_back(others_->body(static_cast<int>(j)), Pose{tj->back().p, tj->back().theta});
  }
  const Body* body = &body_;
  return [parked = std::move(parked), body](const Pose& a, const Pose& b) {
    const Trajectory mine({{a.p, 0.0, a.theta}, {b.p, 1.0, b.theta}}, Trajectory::Segments::Arcs);
    Vec2 lo;
    Vec2 hi;
    arc_box({a.p, 0.0, a.theta}, {b.p, 1.0, b.theta}, lo, hi);
    for (const auto& [bj, qj] : parked) {
      const double reach = body->bounding_radius() + bj.bounding_radius();
      if ((qj.p.array() < lo.array() - reach).any() || (qj.p.array() > hi.array() + reach).any()) continue;
      const Trajectory there({{qj.p, 0.0, qj.theta}, {qj.p, 1.0, qj.theta}}, Trajectory::Segments::Arcs);
      if (first_schedule_contact(*body, mine, bj, there, AtGoal::Vanish)) return true;
    }
    return false;
  };
}

namespace {

// The base schedule with every moving piece longer than `spacing` cut into
// equal parts along its arc.
Trajectory subdivided(const Trajectory& base, double spacing) {
  std::vector<TimedPoint> pts{base.front()};
  for (std::size_t k = 0; k + 1 < base.size(); ++k) {
    const TimedPoint& a = base[k];
    const TimedPoint& b = base[k + 1];
    const double len = base.segment_length(k);
    const double parts = std::max(1.0, std::ceil(len / spacing));
    for (double i = 1.0; i < parts; i += 1.0) {
      const double s = i / parts;
      const Pose q = arc_pose({a.p, a.theta}, {b.p, b.theta}, s);
      pts.push_back({q.p, a.t + s * (b.t - a.t), a.theta + s * (b.theta - a.theta)});
    }
    pts.push_back(b);
  }
  return Trajectory(std::move(pts), Trajectory::Segments::Arcs);
}

}  // namespace

std::optional<Trajectory> time_schedule(const Trajectory& base, double speed, const CarObstacles& obstacles,
                                        double delta, double wait_spacing, std::size_t max_checks,
                                        const TerminationCondition& stop) {
  const Trajectory path = subdivided(base, wait_spacing);
  const std::size_t m = path.size() - 1;
  std::vector<double> len(m);
  for (std::size_t k = 0; k < m; ++k) len[k] = path.segment_length(k);
  const auto at = [&](std::size_t i, double t) { return TimedPoint{path[i].p, t, path[i].theta}; };
  // States (point, delay in steps of delta), found in order of delay, the
  // deepest first among equal delays; each keeps its exact time.
  struct State {
    std::size_t k;
    std::uint64_t n;
    double t;
    std::int64_t parent;
  };
  std::vector<State> states{{0, 0, 0.0, -1}};
  const auto worse = [&](std::size_t a, std::size_t b) {
    return states[a].n != states[b].n ? states[a].n > states[b].n : states[a].k < states[b].k;
  };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(worse)> open(worse);
  std::unordered_set<std::uint64_t> seen{0};
  open.push(0);
  const auto push = [&](std::size_t k, std::uint64_t n, double t, std::size_t parent) {
    if (!seen.insert(n * (m + 1) + k).second) return;
    states.push_back({k, n, t, static_cast<std::int64_t>(parent)});
    open.push(states.size() - 1);
  };
  std::size_t checks = 0;
  while (!open.empty() && checks < max_checks && !stop.should_stop()) {
    const std::size_t id = open.top();
    open.pop();
    const State s = states[id];
    ++checks;
    if (s.k == m) {
      if (!obstacles.parked_clear({path[m].p, path[m].theta}, s.t)) continue;
      std::vector<TimedPoint> out;
      for (std::int64_t i = static_cast<std::int64_t>(id); i >= 0;
           i = states[static_cast<std::size_t>(i)].parent) {
        const State& q = states[static_cast<std::size_t>(i)];
        // A run of waits at one point keeps its first and last time only.
        if (out.size() >= 2 && out.back().p == path[q.k].p && out[out.size() - 2].p == path[q.k].p)
          out.back().t = q.t;
        else
          out.push_back(at(q.k, q.t));
      }
      std::reverse(out.begin(), out.end());
      return Trajectory(std::move(out), Trajectory::Segments::Arcs);
    }
    const double reach = arrival(s.t, len[s.k], speed);
    if (obstacles.piece_clear(at(s.k, s.t), at(s.k + 1, reach))) push(s.k + 1, s.n, reach, id);
    // Waiting helps only while something still moves.
    if (s.t <= obstacles.quiet_after()) {
      ++checks;
      const double later = s.t + delta;
      if (obstacles.piece_clear(at(s.k, s.t), at(s.k, later))) push(s.k, s.n + 1, later, id);
    }
  }
  return std::nullopt;
}

}  // namespace cecbs::car_detail
