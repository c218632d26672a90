#include "timed_shortcut.hpp"

#include <algorithm>
#include <limits>
#include <optional>

#include "path_shortcut.hpp"

namespace cecbs {

namespace {

// A path and the arrival time of its fastest timing.
struct Timed {
  std::vector<Vec2> path;
  double arrival;
};

class TimedShortcutter {
 public:
  TimedShortcutter(const MotionValidator& free, const WaitTiming& timing, double min_angle_deg)
      : free_(free), timing_(timing), alpha_(min_angle_deg) {}

  // The arrival of the path's fastest timing, if it arrives by `deadline`.
  std::optional<double> arrival(const std::vector<Vec2>& path,
                                double deadline = std::numeric_limits<double>::infinity()) const {
    std::vector<Pose> poses(path.size());
    for (std::size_t k = 0; k < path.size(); ++k) {
      poses[k].p = path[k];
      if (!free_.has_heading()) continue;
      poses[k].theta =
          k + 1 < path.size() ? free_.edge_heading(path[k], path[k + 1]) : free_.final_heading(path);
    }
    const std::optional<Trajectory> tr = fastest_timing(poses, timing_, kTimingIntervals, deadline);
    if (!tr) return std::nullopt;
    return tr->end_time();
  }

  // Keeps `candidate` when it can be timed no later than `cur` (ties: shorter).
  bool accept(Timed& cur, std::vector<Vec2> candidate) const {
    const std::optional<double> t = arrival(candidate, cur.arrival);
    if (!t || *t > cur.arrival) return false;
    if (*t == cur.arrival && !(path_length(candidate) < path_length(cur.path))) return false;
    cur = {std::move(candidate), *t};
    return true;
  }

  // The angle rule of path_shortcut.hpp: a new angle is at least the minimum,
  // or at least what the vertex had before.
  bool angle_ok(double new_deg, double old_deg) const { return new_deg >= alpha_ || new_deg >= old_deg; }

  // Removing vertex k: its neighbours see each other with the angle rule kept.
  bool removable(const std::vector<Vec2>& p, std::size_t k) const {
    const Vec2& a = p[k - 1];
    const Vec2& c = p[k + 1];
    if (k >= 2 && !angle_ok(interior_angle_deg(p[k - 2], a, c), interior_angle_deg(p[k - 2], a, p[k])))
      return false;
    if (k + 2 < p.size() &&
        !angle_ok(interior_angle_deg(a, c, p[k + 2]), interior_angle_deg(p[k], c, p[k + 2])))
      return false;
    if (!free_.segment_obstacle_free(a, c)) return false;
    return (k < 2 || free_.corner_clear(p[k - 2], a, c)) &&
           (k + 2 >= p.size() || free_.corner_clear(a, c, p[k + 2]));
  }

  bool eliminate_pass(Timed& cur, const TerminationCondition& stop) const {
    bool removed = false;
    for (std::size_t k = 1; k + 1 < cur.path.size() && !stop.should_stop();) {
      if (removable(cur.path, k)) {
        std::vector<Vec2> cand = cur.path;
        cand.erase(cand.begin() + static_cast<std::ptrdiff_t>(k));
        if (accept(cur, std::move(cand))) {
          removed = true;
          continue;  // the next vertex is now at k
        }
      }
      ++k;
    }
    return removed;
  }

  void try_shortcut(Timed& cur, double u1, double u2) const {
    const std::vector<Vec2>& p = cur.path;
    const std::vector<double> s = arc_lengths(p);
    const auto seg = [&](double u) {
      const auto it = std::upper_bound(s.begin(), s.end(), u);
      const std::size_t k = it == s.begin() ? 0 : static_cast<std::size_t>(it - s.begin()) - 1;
      return std::min(k, s.size() - 2);
    };
    const std::size_t i1 = seg(u1);
    const std::size_t i2 = seg(u2);
    if (i1 == i2) return;
    const double eps = 1e-9 * std::max(1.0, s.back());
    if (u1 - s[i1] < eps || s[i1 + 1] - u1 < eps || u2 - s[i2] < eps || s[i2 + 1] - u2 < eps) return;
    const auto at = [&](std::size_t k, double u) {
      const double len = s[k + 1] - s[k];
      return Vec2(p[k] + ((u - s[k]) / len) * (p[k + 1] - p[k]));
    };
    const Vec2 p1 = at(i1, u1);
    const Vec2 p2 = at(i2, u2);
    if (interior_angle_deg(p[i1], p1, p2) < alpha_ || interior_angle_deg(p1, p2, p[i2 + 1]) < alpha_) return;
    if (!free_.segment_obstacle_free(p1, p2)) return;
    if (!free_.corner_clear(p[i1], p1, p2) || !free_.corner_clear(p1, p2, p[i2 + 1])) return;
    std::vector<Vec2> cand(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i1 + 1));
    cand.push_back(p1);
    cand.push_back(p2);
    cand.insert(cand.end(), p.begin() + static_cast<std::ptrdiff_t>(i2 + 1), p.end());
    accept(cur, std::move(cand));
  }

  // One pass of path_shortcut.hpp's corner cutting, judged on the whole path's
  // timing: vertex b between a and c becomes p1 = b + f (a - b), p2 = b + f
  // (c - b) for the largest f the bisection finds whose chord is clear of
  // obstacles (and its corners, for an agent that turns) and whose path is
  // timed no later. The new angles are larger than b's (the chord is parallel
  // to a-c). Cuts gaining less than min_gain in length are skipped.
  bool cut_pass(Timed& cur, double min_gain, const TerminationCondition& stop) const {
    bool cut = false;
    for (std::size_t k = 1; k + 1 < cur.path.size() && !stop.should_stop(); ++k) {
      const Vec2 a = cur.path[k - 1];
      const Vec2 c = cur.path[k + 1];
      std::optional<Timed> best;  // the path of the largest valid fraction so far
      const double f = corner_cut_fraction(a, cur.path[k], c, min_gain, [&](double mid) {
        const auto [p1, p2] = corner_cut(a, cur.path[k], c, mid);
        if (!free_.segment_obstacle_free(p1, p2) || !free_.corner_clear(a, p1, p2) ||
            !free_.corner_clear(p1, p2, c))
          return false;
        std::vector<Vec2> cand = cur.path;
        cand[k] = p2;
        cand.insert(cand.begin() + static_cast<std::ptrdiff_t>(k), p1);
        const std::optional<double> t = arrival(cand, cur.arrival);
        if (!t || *t > cur.arrival) return false;
        best = Timed{std::move(cand), *t};
        return true;
      });
      if (f > 0.0) {
        cur = std::move(*best);
        cut = true;
        ++k;  // p2 is now cur.path[k]; continue after it
      }
    }
    return cut;
  }

 private:
  const MotionValidator& free_;
  const WaitTiming& timing_;
  double alpha_;
};

}  // namespace

std::vector<Vec2> shortcut_timed_path(const std::vector<Vec2>& path, const MotionValidator& free,
                                      const WaitTiming& timing, const LowLevelSettings& settings, Rng& rng,
                                      const TerminationCondition& stop) {
  const TimedShortcutter sc(free, timing, settings.min_angle_deg);
  std::vector<Vec2> start = without_duplicates(path);
  const std::optional<double> t0 = sc.arrival(start);
  if (!t0 || start.size() <= 2) return start;
  Timed cur{std::move(start), *t0};
  while (cur.path.size() > 2 && sc.eliminate_pass(cur, stop)) {
  }
  for (std::size_t i = 0; i < settings.shortcut_tries && cur.path.size() > 2 && !stop.should_stop(); ++i) {
    const double total = path_length(cur.path);
    double u1 = total * uniform01(rng);
    double u2 = total * uniform01(rng);
    if (u1 > u2) std::swap(u1, u2);
    sc.try_shortcut(cur, u1, u2);
  }
  while (cur.path.size() > 2 && sc.eliminate_pass(cur, stop)) {
  }
  // Disks only: for a body with a heading every cut's timing checks the real
  // shapes, and the cuts cost far more time than they gain (timed_shortcut.hpp).
  const std::size_t passes = free.has_heading() ? 0 : settings.corner_cut_passes;
  const double min_gain = 1e-9 * path_length(cur.path);
  for (std::size_t p = 0; p < passes && cur.path.size() > 2 && !stop.should_stop(); ++p) {
    if (!sc.cut_pass(cur, min_gain, stop)) break;
    while (cur.path.size() > 2 && sc.eliminate_pass(cur, stop)) {
    }
  }
  return std::move(cur.path);
}

}  // namespace cecbs
