#pragma once
// Private to cecbs_lowlevel: a car's schedule against what moves, and the
// timing of a car's path with waits.
//
// CarObstacles holds what a car must not touch in time: its constraints
// (constraint.hpp; the other body moving along c.path over [t_from, t_to],
// or, without a body, the disk of c.radius touching the car's reference
// point) and the agents of a MovingBodies (moving_bodies.hpp: before its
// first time each stands at its first point, after its last it is parked
// there for ever, or gone with AtGoal::Vanish). Each check slices both
// schedules to the window in question and asks first_schedule_contact
// (collision/shaped_motion.hpp), which follows a car's arcs exactly with
// conservative advancement; the car's body is the one given (the caller
// inflates it so that "clear" here is clear for the validator too). The
// moving bodies are found through their space-time index, the constraints
// by their windows.
//
// time_schedule times a path (a car's schedule at its speed, from t = 0)
// with waits: a search over (point, delay) in order of delay, where the car
// either drives on to the next point or stands still for `delta` more, each
// step kept only when clear; the first state at the last point whose parking
// is clear for ever ends it, so the arrival is the earliest with waits in
// steps of delta at the path's points. Long pieces are first cut in equal
// parts no longer than `wait_spacing`, so that the car can also stop between
// the path's points; waits stop once nothing moves any more (quiet_after).
// Every choice is checked exactly, so a schedule it returns is clear.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/moving_bodies.hpp"

#include "car_search.hpp"

namespace cecbs::car_detail {

// A motion from pose a to pose b (an arc of a car's schedule) that is blocked
// by something static other than the map.
using StaticBlock = std::function<bool(const Pose& a, const Pose& b)>;

// The time after t0 at which a motion of length `len` at `speed` ends, moved up
// until the validator's own arithmetic (len <= speed * dt) holds.
double arrival(double t0, double len, double speed);

// The motion of `tr` over [t0, t1] (t0 <= t1) as a schedule of the same kind:
// its pose at t0, its points strictly between, its pose at t1. Before its first
// time it stands at its first point; after its last, with `park`, it stands at
// its last point, else the slice ends at its last time (nullopt if t0 is later).
std::optional<Trajectory> slice(const Trajectory& tr, double t0, double t1, bool park);

class CarObstacles {
 public:
  // All references must outlive this. `others` may be null; `self` is the
  // car's own index there (-1: none).
  CarObstacles(const Body& body, const std::vector<Constraint>& constraints, const MovingBodies* others,
               int self, AtGoal at_goal);

  bool empty() const { return constraints_.empty() && others_count_ == 0; }
  // The car driving (or standing, a.p == b.p) from a to b over [a.t, b.t] touches nothing.
  bool piece_clear(const TimedPoint& a, const TimedPoint& b) const;
  // Parked at q from time t for ever touches nothing (always with AtGoal::Vanish).
  bool parked_clear(const Pose& q, double t) const;
  // Every point-to-point piece of the schedule, and the parking at its end.
  bool schedule_clear(const Trajectory& tr) const;
  // A time after which nothing here moves any more.
  double quiet_after() const { return quiet_after_; }
  // The moving bodies that end parked for ever (AtGoal::Park), as a static
  // check: a motion blocked by one of them at its last pose. Empty when none.
  StaticBlock parked_block() const;

 private:
  bool others_clear(const Trajectory& mine, const Vec2& lo, const Vec2& hi, double t0, double t1) const;
  bool constraints_clear(const Trajectory& mine, double t0, double t1) const;

  const Body& body_;
  const std::vector<Constraint>& constraints_;
  const MovingBodies* others_;
  int self_;
  AtGoal at_goal_;
  std::size_t others_count_ = 0;
  double quiet_after_ = 0.0;
};

// The schedule `base` (no waits, from t = 0, driven at `speed`) timed with
// waits as in the header comment, or nullopt when no timing was found within
// `max_checks` piece checks (or `stop` fired). `delta` > 0 [time units].
std::optional<Trajectory> time_schedule(const Trajectory& base, double speed, const CarObstacles& obstacles,
                                        double delta, double wait_spacing, std::size_t max_checks,
                                        const TerminationCondition& stop);

}  // namespace cecbs::car_detail
