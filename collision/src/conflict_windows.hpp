#pragma once
// Private to cecbs_collision: the exact check of one pair restricted to its
// candidate windows (runs of slabs where the broadphase boxes overlap). Windows
// arrive in time order, are merged when they touch, and each is swept as soon
// as it is closed, so the first overlap found is the pair's first conflict:
// outside the windows no overlap is possible, and every swept piece is computed
// exactly as first_conflict computes it.

#include <optional>

#include "cecbs/collision/conflict.hpp"
#include "conflict_sweep.hpp"

namespace cecbs::detail {

struct PairCheck {
  const Trajectory* a;  // the lower agent index
  const Trajectory* b;
  double r;  // r_a + r_b
  AtGoal at_goal;
  // The bodies, when the detector has them: then a pair with a polygon is
  // swept by sweep_first_contact; without (or two disks) by the radii.
  const Body* body_a = nullptr;
  const Body* body_b = nullptr;

  bool shaped() const { return body_a && body_b && !(body_a->is_disk() && body_b->is_disk()); }
  // r_a + r_b of a pair of disks: the bodies' own radii when given (r is
  // then the broadphase's, grown by the shaped contact tolerance).
  double disk_radii() const { return body_a && body_b ? body_a->radius() + body_b->radius() : r; }
};

struct PairWindow {
  double lo = 0.0;
  double hi = 0.0;
  bool open = false;
  bool done = false;  // a conflict was found; later windows are ignored
};

// Sweeps the open window, if any. Returns the conflict found there.
inline std::optional<Conflict> flush_window(PairWindow& w, const PairCheck& check) {
  if (!w.open || w.done) return std::nullopt;
  w.open = false;
  auto c =
      check.shaped()
          ? sweep_first_contact(*check.a, *check.body_a, *check.b, *check.body_b, check.at_goal, w.lo, w.hi)
          : sweep_first_conflict(*check.a, *check.b, check.disk_radii(), check.at_goal, w.lo, w.hi);
  w.done = c.has_value();
  return c;
}

// Adds candidate window [t_lo, t_hi] (t_lo not below earlier windows' starts).
// Returns the conflict found when this closes the previous window.
inline std::optional<Conflict> add_window(PairWindow& w, double t_lo, double t_hi, const PairCheck& check) {
  if (w.done) return std::nullopt;
  if (w.open && t_lo <= w.hi) {
    w.hi = t_hi > w.hi ? t_hi : w.hi;
    return std::nullopt;
  }
  auto c = flush_window(w, check);
  if (c) return c;
  w.open = true;
  w.lo = t_lo;
  w.hi = t_hi;
  return std::nullopt;
}

}  // namespace cecbs::detail
