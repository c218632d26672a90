#include "wait_timing.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

namespace cecbs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Nudges of a departure whose exact check fails at the edge of a blocked
// window (the closed-form ends are exact up to rounding).
constexpr int kNudges = 6;
// Remembered departures per timing object (about 30 MB at most).
constexpr std::size_t kMaxDepartures = std::size_t{1} << 18;

bool by_lo(const TimeInterval& a, const TimeInterval& b) {
  return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
}

// The smallest y >= from that lies in no open interval (lo, hi) of `blocked`
// (sorted by lo).
double first_free(const std::vector<TimeInterval>& blocked, double from) {
  double y = from;
  for (const TimeInterval& b : blocked) {
    if (b.lo >= y) break;
    if (b.hi > y) y = b.hi;
  }
  return y;
}

// The disks are grown by kTimingSlack of their radius for the timing, so
// that the waits and departures it picks keep a little clearance in the
// exact checks: a departure at the very end of a blocked window, or a wait to
// the very end of a safe interval, touches the other body, and rounding (of a
// densified schedule, or of the next check) then decides either way.
constexpr double kTimingSlack = 1e-6;

double timing_radius(const ConstraintIndex& d) {
  return d.radius() * (1.0 + kTimingSlack);
}

// h combined with the hash of x (the boost hash_combine step).
std::size_t combined(std::size_t h, double x) {
  return h ^ (std::hash<double>()(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

}  // namespace

WaitTiming::WaitTiming(const MotionValidator& validator) : validator_(&validator) {}

std::size_t WaitTiming::PointHash::operator()(const Vec2& p) const {
  return combined(std::hash<double>()(p.x()), p.y());
}

const std::vector<TimeInterval>& WaitTiming::safe_intervals(const Vec2& p) const {
  const auto [it, added] = intervals_.try_emplace(p);
  std::vector<TimeInterval>& safe = it->second;
  if (!added) return safe;
  std::vector<TimeInterval> unsafe;
  validator_->disks_near(p, p, 0.0, kInf, near_);
  for (const ConstraintIndex* d : near_) d->path().parked_overlaps(p, 0.0, timing_radius(*d), unsafe);
  std::sort(unsafe.begin(), unsafe.end(), by_lo);
  double from = 0.0;
  for (const TimeInterval& u : unsafe) {
    if (u.lo > from) safe.push_back({from, u.lo});
    from = std::max(from, u.hi);
    if (!(from < kInf)) return safe;
  }
  safe.push_back({from, kInf});
  return safe;
}

std::optional<double> WaitTiming::earliest_departure(const Pose& a, const Pose& b, double t_ready,
                                                     double y_latest, double arrive_lo,
                                                     double arrive_hi) const {
  const MotionValidator& v = *validator_;
  const double duration = (b.p - a.p).norm() / v.speed();
  const double y_lo = std::max(t_ready, arrive_lo - duration);
  const double y_hi = std::min(y_latest, arrive_hi - duration);
  if (!(y_lo <= y_hi)) return std::nullopt;
  if (!(duration > 0.0)) {
    // A wait only: standing at a from t_ready to y_lo.
    if (y_lo > t_ready && !v.motion_constraint_free(a, t_ready, a, y_lo)) return std::nullopt;
    return y_lo;
  }
  // Setting off at once (no wait, no window to wait for at b) is checked
  // exactly first: in open space nearly every motion is free then, and nothing
  // needs gathering. Departures bounded by arrive_lo are left to the windows,
  // whose ends put the arrival where the parked or waiting checks at b pass.
  if (y_lo == t_ready && v.motion_constraint_free(a, y_lo, b, y_lo + duration)) return y_lo;
  // The blocked departures are gathered up to a horizon that doubles while
  // everything before it is blocked: the earliest free time is usually near
  // y_lo, and a long open window would otherwise scan every later piece.
  std::vector<TimeInterval>& blocked = blocked_;
  double horizon = std::min(y_hi, y_lo + 4.0 * duration);
  const auto collect = [&] {
    blocked.clear();
    v.disks_near(a.p.cwiseMin(b.p), a.p.cwiseMax(b.p), y_lo, horizon + duration, near_);
    for (const ConstraintIndex* d : near_)
      d->path().blocked_departures(a.p, b.p, duration, y_lo, horizon, timing_radius(*d), blocked);
    std::sort(blocked.begin(), blocked.end(), by_lo);
  };
  // The first free time from `from`, exact when below the horizon.
  const auto free_from = [&](double from) {
    double y = first_free(blocked, from);
    // A departure blocked for ever (a body parked across the motion) is known
    // at any horizon: no free time follows.
    while (y >= horizon && horizon < y_hi && y < kInf) {
      horizon = std::min(y_hi, y_lo + 2.0 * (horizon - y_lo) + duration);
      collect();
      y = first_free(blocked, from);
    }
    return y;
  };
  collect();
  double y = free_from(y_lo);
  const double scale = std::max({1.0, std::abs(y_lo), duration});
  double nudge = 1e-12 * scale;
  for (int i = 0; i <= kNudges && y <= y_hi && y < kInf; ++i) {
    const bool wait_ok = !(y > t_ready) || v.motion_constraint_free(a, t_ready, a, y);
    if (!wait_ok) return std::nullopt;  // waiting longer cannot help: the wait only grows
    if (v.motion_constraint_free(a, y, b, y + duration)) return y;
    y = free_from(y + nudge);
    nudge *= 10.0;
  }
  return std::nullopt;
}

std::size_t WaitTiming::DepartureHash::operator()(const DepartureKey& k) const {
  std::size_t h = 0;
  for (const double x : k.v) h = combined(h, x);
  return h;
}

std::optional<double> WaitTiming::remembered_departure(const Pose& a, const Pose& b, double t_ready,
                                                       double y_latest, double arrive_lo,
                                                       double arrive_hi) const {
  const DepartureKey key{
      {a.p.x(), a.p.y(), a.theta, b.p.x(), b.p.y(), b.theta, t_ready, y_latest, arrive_lo}};
  const auto it = departures_.find(key);
  if (it != departures_.end()) {
    const DepartureAnswer& known = it->second;
    if (known.y) {
      // The same bound as earliest_departure's y_hi (y <= y_latest holds already).
      const double duration = (b.p - a.p).norm() / validator_->speed();
      if (*known.y <= arrive_hi - duration) return known.y;
      return std::nullopt;
    }
    if (arrive_hi <= known.arrive_hi) return std::nullopt;
  }
  const std::optional<double> y = earliest_departure(a, b, t_ready, y_latest, arrive_lo, arrive_hi);
  if (departures_.size() >= kMaxDepartures) departures_.clear();
  departures_[key] = {y, arrive_hi};
  return y;
}

void keep_earliest_and_last(std::vector<TimeInterval>& intervals, std::size_t max) {
  if (max == 0 || intervals.size() <= max) return;
  const TimeInterval last = intervals.back();
  intervals.resize(max - 1);
  intervals.push_back(last);
}

std::optional<Trajectory> fastest_timing(const std::vector<Pose>& path, const WaitTiming& timing,
                                         std::size_t max_intervals, double deadline) {
  if (path.empty()) return std::nullopt;
  const MotionValidator& v = timing.validator();
  const std::size_t n = path.size();
  // rest[k]: the time from vertex k to the last at full speed without waits,
  // a lower bound on what is left (it orders the search and, with the
  // deadline, gives the latest useful arrival at k). The slack keeps a timing
  // that arrives exactly at the deadline despite rounding.
  std::vector<double> rest(n, 0.0);
  for (std::size_t k = n - 1; k-- > 0;)
    rest[k] = rest[k + 1] + (path[k + 1].p - path[k].p).norm() / v.speed();
  const double limit = deadline < kInf ? deadline + 1e-12 * std::max(1.0, std::abs(deadline)) : kInf;
  const bool park = v.at_goal() == AtGoal::Park && v.is_goal(path.back().p);
  struct State {
    TimeInterval window;
    double arrive = kInf;
    std::size_t from = 0;  // state index at the previous vertex
    double depart = 0.0;   // departure from the previous vertex
    bool done = false;     // expanded with its earliest arrival
  };
  // A vertex's states are made when the search first reaches it: the safe
  // intervals that do not end before the vertex can be reached nor open
  // after the deadline allows, cut to max_intervals (keep_earliest_and_last).
  std::vector<std::vector<State>> states(n);
  std::vector<bool> made(n, false);
  const auto make = [&](std::size_t k) {
    if (made[k]) return;
    made[k] = true;
    const double earliest = rest[0] - rest[k];
    std::vector<TimeInterval> w = timing.safe_intervals(path[k].p);
    w.erase(std::remove_if(w.begin(), w.end(),
                           [&](const TimeInterval& i) { return i.hi < earliest || i.lo > limit - rest[k]; }),
            w.end());
    keep_earliest_and_last(w, max_intervals);
    for (const TimeInterval& i : w) states[k].push_back({i});
  };
  // Best first by arrival + rest (a consistent bound), so the first end state
  // taken is the fastest timing and no state arriving later is expanded.
  struct Open {
    double key;
    std::size_t k;
    std::size_t j;
    bool operator>(const Open& o) const {
      return key > o.key || (key == o.key && (k < o.k || (k == o.k && j > o.j)));
    }
  };
  std::priority_queue<Open, std::vector<Open>, std::greater<Open>> open;
  make(0);
  // The agent is at its first pose at t = 0: the interval that contains 0.
  if (states[0].empty() || states[0][0].window.lo > 0.0) return std::nullopt;
  states[0][0].arrive = 0.0;
  open.push({rest[0], 0, 0});
  std::optional<std::size_t> end;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    State& s = states[top.k][top.j];
    if (s.done || top.key > s.arrive + rest[top.k]) continue;  // already expanded, or a stale entry
    s.done = true;
    if (top.k + 1 == n) {
      // The end state: the open interval when parking at the goal, else any.
      if (park && s.window.hi < kInf) continue;
      end = top.j;
      break;
    }
    const std::size_t k = top.k;
    make(k + 1);
    const double duration = (path[k + 1].p - path[k].p).norm() / v.speed();
    for (std::size_t j = 0; j < states[k + 1].size(); ++j) {
      State& next = states[k + 1][j];
      if (next.done || !(next.window.hi >= s.arrive)) continue;
      // Only an earlier arrival than next's replaces it, so none later is searched for.
      const double arrive_hi = std::min({next.window.hi, next.arrive, limit - rest[k + 1]});
      if (!(next.window.lo <= arrive_hi)) continue;
      const std::optional<double> y =
          timing.remembered_departure(path[k], path[k + 1], s.arrive, s.window.hi, next.window.lo, arrive_hi);
      if (!y) continue;
      const double arrive = *y + duration;
      if (!(arrive < next.arrive)) continue;
      next.arrive = arrive;
      next.from = top.j;
      next.depart = *y;
      open.push({arrive + rest[k + 1], k + 1, j});
    }
  }
  if (!end) return std::nullopt;
  // The chosen state at each vertex, back from the end; then forward: each
  // vertex's arrival, and a second point where the agent stands until it departs.
  std::vector<std::size_t> chosen(n);
  for (std::size_t k = n, j = *end; k-- > 0;) {
    chosen[k] = j;
    j = states[k][j].from;
  }
  std::vector<TimedPoint> pts;
  pts.reserve(n + 8);
  for (std::size_t k = 0; k < n; ++k) {
    const State& st = states[k][chosen[k]];
    pts.push_back({path[k].p, st.arrive, path[k].theta});
    if (k + 1 < n) {
      const double depart = states[k + 1][chosen[k + 1]].depart;
      if (depart > st.arrive) pts.push_back({path[k].p, depart, path[k].theta});
    }
  }
  // Two vertices closer than their arrival time's rounding (1e-14 apart at
  // t = 400) get the same stamp: a jump in zero time, which no plan may have.
  Trajectory out(std::move(pts));
  if (out.check()) return std::nullopt;
  return out;
}

}  // namespace cecbs
