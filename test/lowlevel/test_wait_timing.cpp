// Timing with waits: safe intervals, blocked departures, the fastest timing of
// a path, and the low level with waits allowed (safe-interval RRT*).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "../support/disk_agent.hpp"
#include "../support/moving_disk.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/constraint.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

#include "motion_validator.hpp"
#include "path_shortcut.hpp"
#include "timed_shortcut.hpp"
#include "wait_timing.hpp"

using namespace cecbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Map room(double w, double h) {
  Map m;
  m.bounds = Rect{{0.0, 0.0}, {w, h}};
  return m;
}

using test::moving_disk;

// The exact check of the constraint language, independent of the planner.
bool violates(const Trajectory& tr, const Constraint& c) {
  if (tr.front().t > 0.0 && constraint_overlap(c, tr.front().p, 0.0, tr.front().p, tr.front().t)) return true;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    if (constraint_overlap(c, tr[k].p, tr[k].t, tr[k + 1].p, tr[k + 1].t)) return true;
  return parked_violates(c, tr.back().p, tr.back().t);
}

// A plan with waits: from the start at t = 0 to the goal, never faster than
// the agent's speed (standing still or moving at it), and no earlier than the
// straight line allows.
void check_waiting_plan(const LowLevelResult& res, const Agent& agent, const std::vector<Constraint>& cs) {
  REQUIRE(res.status == Status::Solved);
  const Trajectory& tr = res.trajectory;
  REQUIRE_FALSE(tr.check().has_value());
  CHECK(tr.front().p == agent.start);
  CHECK(tr.front().t == 0.0);
  CHECK(tr.back().p == agent.goal);
  int too_fast = 0;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
    const double d = (tr[k + 1].p - tr[k].p).norm();
    const double dt = tr[k + 1].t - tr[k].t;
    too_fast += d > agent.speed * dt * (1.0 + 1e-9) + 1e-12 ? 1 : 0;
  }
  CHECK(too_fast == 0);
  CHECK(tr.end_time() >= (agent.goal - agent.start).norm() / agent.speed * (1.0 - 1e-12));
  for (const Constraint& c : cs) CHECK_FALSE(violates(tr, c));
}

// Six disks of radius 8 crossing the middle of a 200 x 200 room in straight
// lines at speed 1, each setting off at a uniform time in [0, t_max].
std::vector<Constraint> crossing_disks(Rng& scene, double t_max) {
  std::vector<Constraint> cs;
  for (int k = 0; k < 6; ++k) {
    const Vec2 p0(uniform(scene, 40, 160), uniform(scene, 20, 180));
    const Vec2 p1(uniform(scene, 40, 160), uniform(scene, 20, 180));
    const double t0 = uniform(scene, 0, t_max);
    cs.push_back(moving_disk({{p0, t0}, {p1, t0 + (p1 - p0).norm()}}, t0, t0 + (p1 - p0).norm(), 8.0));
  }
  return cs;
}

}  // namespace

// A disk parked on p from t = 5 to t = 10:
//   wait at p over [0, 5]            -> meets it at the one instant t = 5: a conflict
//   wait at p over [0, 5 - 1 ulp]    -> clear
TEST_CASE("a wait is checked exactly, to the instant", "[wait_timing]") {
  const CollisionWorld world(room(100, 100));
  const Vec2 p(50, 50);
  const Constraint c = moving_disk({{p, 0.0}}, 5.0, 10.0, 4.0);
  const Agent a = test::disk_agent("a0", p, {90, 90}, 2.0);
  const MotionValidator v(world, a, {c}, 0.0);
  CHECK_FALSE(v.motion_constraint_free(p, 0.0, p, 5.0));
  CHECK(v.motion_constraint_free(p, 0.0, p, std::nextafter(5.0, 0.0)));
  CHECK(v.motion_constraint_free(p, std::nextafter(10.0, kInf), p, kInf));
  const std::vector<TimeInterval> w = WaitTiming(v).safe_intervals(p);
  REQUIRE(w.size() == 2);
  CHECK(w[0].lo == 0.0);
  CHECK(w[0].hi == 5.0);
  CHECK(w[1].lo == 10.0);
  CHECK(w[1].hi == kInf);
}

TEST_CASE("safe intervals: a disk passing by twice leaves three intervals", "[wait_timing]") {
  // The disk (radius 3) passes p = (10, 0) going right (t in [7, 13]), then back left.
  const CollisionWorld world(room(100, 100));
  const Constraint c = moving_disk({{{0, 0}, 0.0}, {{20, 0}, 20.0}, {{0, 0}, 40.0}}, 0.0, kInf, 3.0);
  const Agent a = test::disk_agent("a0", {10, 0}, {90, 90}, 1.0);
  const MotionValidator v(world, a, {c}, 0.0);
  const std::vector<TimeInterval> w = WaitTiming(v).safe_intervals({10, 0});
  REQUIRE(w.size() == 3);
  CHECK(w[0].hi == Approx(7.0));
  CHECK(w[1].lo == Approx(13.0));
  CHECK(w[1].hi == Approx(27.0));
  CHECK(w[2].lo == Approx(33.0));
  CHECK(w[2].hi == kInf);
}

// For any departure y strictly inside the interval the delayed motion overlaps
// the disk (exact check for that y), and for any y outside it does not.
TEST_CASE("departure_overlap agrees with the exact check of each departure", "[wait_timing][property]") {
  Rng rng(7);
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 e(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const Vec2 u(uniform(rng, -2, 2), uniform(rng, -2, 2));
    const Vec2 w(uniform(rng, -2, 2), uniform(rng, -2, 2));
    const double T = uniform(rng, 0.1, 15);
    const double a = uniform(rng, -5, 5);
    const double b = a + uniform(rng, 0.0, 20);
    const double r = uniform(rng, 0.5, 8);
    const std::optional<TimeInterval> iv = departure_overlap(e, u, w, T, a, b, r);
    for (int k = 0; k <= 60; ++k) {
      const double y = a - T - 2.0 + (b - a + T + 4.0) * k / 60.0;
      const double lo = std::max(y, a);
      const double hi = std::min(y + T, b);
      bool exact = false;
      if (lo <= hi) {
        // At time lo the centre is at e + u (lo - y), the other at w lo.
        const Vec2 d0 = e + u * (lo - y) - w * lo;
        exact = linear_overlap(d0, u - w, lo, hi, r).has_value();
      }
      const double tol = 1e-7 * (1.0 + std::abs(y));
      if (iv && y > iv->lo + tol && y < iv->hi - tol) {
        CHECK(exact);
        ++inside;
      }
      if (!iv || y < iv->lo - tol || y > iv->hi + tol) CHECK_FALSE(exact);
    }
  }
  CHECK(inside > 1000);
}

// Blocked departures against the exact check of each departure, on paths that
// wait and then park for ever, at a near horizon and at a far one (a park is
// blocked for ever at any horizon, and a far horizon keeps the precision).
TEST_CASE("blocked departures agree with the exact check, waits and parks included, at any horizon",
          "[wait_timing][property]") {
  Rng rng(11);
  int blocked_checked = 0;
  int for_ever = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<TimedPoint> pts;
    double t = uniform(rng, 0, 10);
    Vec2 p(uniform(rng, 0, 40), uniform(rng, 0, 40));
    pts.push_back({p, t});
    for (int k = 0; k < 4; ++k) {
      if (uniform01(rng) < 0.4) {
        t += uniform(rng, 0.5, 8);  // a wait: the same point later
      } else {
        const Vec2 q(uniform(rng, 0, 40), uniform(rng, 0, 40));
        t += (q - p).norm() / uniform(rng, 0.5, 2);
        p = q;
      }
      pts.push_back({p, t});
    }
    const double r = uniform(rng, 1, 6);
    const Constraint c = moving_disk(pts, 0.0, kInf, r);
    const ConstraintIndex index(c);
    const Vec2 a(uniform(rng, 0, 40), uniform(rng, 0, 40));
    const Vec2 b(uniform(rng, 0, 40), uniform(rng, 0, 40));
    if (a == b) continue;
    const double T = (b - a).norm() / uniform(rng, 0.5, 2);
    const double y_lo = uniform(rng, 0, 20);
    const double y_hi = trial % 2 == 0 ? y_lo + 60.0 : 1e9;
    std::vector<TimeInterval> blocked;
    index.path().blocked_departures(a, b, T, y_lo, y_hi, r, blocked);
    for (const TimeInterval& iv : blocked) for_ever += iv.hi == kInf ? 1 : 0;
    for (int k = 0; k <= 200; ++k) {
      const double y = y_lo + 60.0 * k / 200.0;
      const bool exact = constraint_overlap(c, a, y, b, y + T).has_value();
      const double tol = 1e-7 * (1.0 + y);
      bool inside = false;
      bool near_end = false;
      for (const TimeInterval& iv : blocked) {
        inside = inside || (y > iv.lo + tol && y < iv.hi - tol);
        near_end = near_end || std::abs(y - iv.lo) <= tol || std::abs(y - iv.hi) <= tol;
      }
      if (near_end) continue;
      CHECK(inside == exact);
      blocked_checked += exact ? 1 : 0;
    }
  }
  CHECK(blocked_checked > 1000);
  CHECK(for_ever > 20);
}

// A remembered departure answers as a fresh search would, whatever the cap
// it was first searched under (up to rounding at the cap itself).
TEST_CASE("remembered departures agree with fresh searches under every cap", "[wait_timing][property]") {
  const CollisionWorld world(room(200, 200));
  const Agent agent = test::disk_agent("a0", {20, 100}, {180, 100}, 4.0);
  Rng scene(5);
  const std::vector<Constraint> cs = crossing_disks(scene, 60.0);
  const MotionValidator v(world, agent, cs, 0.0);
  const WaitTiming remembered(v);
  Rng rng(9);
  int found = 0;
  int none = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose a{{uniform(rng, 20, 180), uniform(rng, 20, 180)}, 0.0};
    const Pose b{{uniform(rng, 20, 180), uniform(rng, 20, 180)}, 0.0};
    const double t_ready = uniform(rng, 0, 80);
    const double y_latest = trial % 3 == 0 ? t_ready + uniform(rng, 0, 40) : kInf;
    const double duration = (b.p - a.p).norm() / agent.speed;
    const double arrive_lo = t_ready + duration - uniform(rng, 0, 5);
    for (int ask = 0; ask < 4; ++ask) {
      const double arrive_hi = ask == 3 ? kInf : t_ready + duration + uniform(rng, 0, 60);
      const std::optional<double> y =
          remembered.remembered_departure(a, b, t_ready, y_latest, arrive_lo, arrive_hi);
      const std::optional<double> fresh =
          WaitTiming(v).earliest_departure(a, b, t_ready, y_latest, arrive_lo, arrive_hi);
      const double at_cap = fresh ? std::abs(*fresh + duration - arrive_hi) : kInf;
      if (at_cap < 1e-9 * (1.0 + arrive_hi)) continue;
      REQUIRE(y.has_value() == fresh.has_value());
      if (y) CHECK(*y == Approx(*fresh).epsilon(1e-12).margin(1e-9));
      (y ? found : none) += 1;
    }
  }
  CHECK(found > 100);
  CHECK(none > 100);
}

// A one-lane swap in time: the other disk drives through the agent's straight
// line and parks past it. The fastest timing waits, then drives at full speed.
//
//   S ------------------ G      S = (10, 50), G = (90, 50)
//            ^ other: (50, 10) -> (50, 90) over t in [0, 80]
TEST_CASE("the fastest timing of a fixed path waits for a crossing disk", "[wait_timing]") {
  const CollisionWorld world(room(100, 100));
  const Constraint c = moving_disk({{{50, 10}, 0.0}, {{50, 90}, 80.0}}, 0.0, kInf, 10.0);
  const Agent a = test::disk_agent("a0", {10, 50}, {90, 50}, 5.0);
  const MotionValidator v(world, a, {c}, 1e-6);
  const WaitTiming timing(v);
  REQUIRE_FALSE(v.segment_constraint_free(a.start, a.goal, 0.0));
  const std::optional<Trajectory> tr = fastest_timing({{a.start, 0.0}, {a.goal, 0.0}}, timing);
  REQUIRE(tr);
  CHECK(v.trajectory_valid(*tr));
  REQUIRE(tr->size() == 3);  // start, the end of the wait there, goal
  CHECK((*tr)[1].p == a.start);
  CHECK((*tr)[1].t > 0.0);
  CHECK(tr->end_time() == Approx((*tr)[1].t + 80.0));
  // Leaving a moment earlier would meet the disk.
  CHECK_FALSE(v.motion_constraint_free(a.start, (*tr)[1].t - 1e-3, a.goal, (*tr)[1].t - 1e-3 + 80.0));
}

// Property: a deadline only drops timings that arrive after it. With the
// fastest arrival as the deadline the same trajectory comes back; a deadline
// just before it gives none. Paths of 2-6 vertices among random moving disks.
TEST_CASE("fastest_timing with a deadline returns the fastest timing exactly when it is met",
          "[wait_timing][property]") {
  const CollisionWorld world(room(200, 200));
  const Agent a = test::disk_agent("a0", {20, 100}, {180, 100}, 4.0);
  int timed = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng scene(300 + seed);
    const std::vector<Constraint> cs = crossing_disks(scene, 60.0);
    const MotionValidator v(world, a, cs, 1e-6);
    const WaitTiming timing(v);
    std::vector<Pose> path{{a.start, 0.0}};
    const int inner = static_cast<int>(seed % 5);
    for (int k = 0; k < inner; ++k) path.push_back({{uniform(scene, 30, 170), uniform(scene, 30, 170)}, 0.0});
    path.push_back({a.goal, 0.0});
    const std::optional<Trajectory> free = fastest_timing(path, timing);
    if (!free) {
      CHECK_FALSE(fastest_timing(path, timing, kTimingIntervals, 1e6));
      continue;
    }
    ++timed;
    const double t = free->end_time();
    const std::optional<Trajectory> met = fastest_timing(path, timing, kTimingIntervals, t);
    REQUIRE(met);
    CHECK(met->end_time() == t);
    CHECK(met->size() == free->size());
    CHECK_FALSE(fastest_timing(path, timing, kTimingIntervals, t * (1.0 - 1e-6)));
  }
  CHECK(timed >= 6);
}

TEST_CASE("no timing exists when the goal is blocked for ever", "[wait_timing]") {
  const CollisionWorld world(room(100, 100));
  const Constraint c = moving_disk({{{90, 50}, 0.0}}, 20.0, kInf, 10.0);
  const Agent a = test::disk_agent("a0", {10, 50}, {90, 50}, 5.0);
  const MotionValidator v(world, a, {c}, 1e-6);
  CHECK_FALSE(fastest_timing({{a.start, 0.0}, {a.goal, 0.0}}, WaitTiming(v)));
}

TEST_CASE("with waits the low level stands aside instead of failing: goal covered until T", "[wait_timing]") {
  const CollisionWorld world(room(540, 540));
  const Agent agent = test::disk_agent("a0", {20, 20}, {520, 520}, 5.0);
  const double straight = (agent.goal - agent.start).norm();
  const Constraint c = moving_disk({{agent.goal, 0.0}}, 0.0, 1.5 * straight, 10.0);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
    Rng rng(seed);
    const LowLevelResult res = planner.plan(agent, {c}, rng, TerminationCondition());
    check_waiting_plan(res, agent, {c});
    CHECK(res.trajectory.end_time() >= c.t_to);
    // Waiting, not a detour of half the way again: close to the earliest arrival.
    CHECK(res.trajectory.end_time() < c.t_to + 0.1 * straight);
  }
}

// Property: on random open maps with random moving-disk constraints, every plan
// with waits is clear of every constraint (exact), never faster than the
// agent's speed, and arrives no earlier than the straight line allows.
TEST_CASE("every plan with waits keeps every constraint", "[wait_timing][property]") {
  const CollisionWorld world(room(200, 200));
  const Agent agent = test::disk_agent("a0", {20, 100}, {180, 100}, 4.0);
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Rng scene(100 + seed);
    const std::vector<Constraint> cs = crossing_disks(scene, 100.0);
    LowLevelSettings s;
    s.eta_max = 2000;
    const LowLevelPlanner planner(world, s, SmoothingSettings{});
    Rng rng(seed);
    const LowLevelResult res = planner.plan(agent, cs, rng, TerminationCondition());
    if (res.status != Status::Solved) continue;
    ++solved;
    check_waiting_plan(res, agent, cs);
  }
  CHECK(solved >= 6);
}

TEST_CASE("with waits the same seed gives the same plan bit for bit", "[wait_timing][determinism]") {
  const CollisionWorld world(room(200, 200));
  const Agent agent = test::disk_agent("a0", {20, 100}, {180, 100}, 4.0);
  const Constraint c = moving_disk({{{100, 20}, 0.0}, {{100, 180}, 160.0}}, 0.0, kInf, 8.0);
  const auto run = [&] {
    const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
    Rng rng(4);
    return planner.plan(agent, {c}, rng, TerminationCondition());
  };
  const LowLevelResult a = run();
  const LowLevelResult b = run();
  REQUIRE(a.status == Status::Solved);
  REQUIRE(a.trajectory.size() == b.trajectory.size());
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    CHECK(a.trajectory[k].p == b.trajectory[k].p);
    CHECK(a.trajectory[k].t == b.trajectory[k].t);
  }
}

// The timed shortcut's corner cutting runs after its last random draw, so with
// the same seed the path without it is where the cuts start: the cuts may only
// make the arrival earlier, keep the ends, and leave a path that is timed
// clear of every constraint (checked exactly); on some bends they must gain.
// The guides go over a wall, so every path keeps bends to cut.
TEST_CASE("timed shortcut: corner cutting arrives no later, and earlier on some bends",
          "[wait_timing][property]") {
  Map walled = room(200, 200);
  walled.obstacles.push_back(Rect{{90, 0}, {110, 140}});
  const CollisionWorld world(walled);
  Rng scene(11);
  int gained = 0;
  int trials = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::vector<Constraint> cs = crossing_disks(scene, 120.0);
    const double y0 = uniform(scene, 20, 120);
    const double y1 = uniform(scene, 20, 120);
    const Agent a = test::disk_agent("a0", {10, y0}, {190, y1}, 3.0);
    std::vector<Vec2> path{a.start};
    for (int k = 0; k < 3; ++k) path.emplace_back(40 + 60.0 * k, uniform(scene, 150, 190));
    path.push_back(a.goal);
    const MotionValidator v(world, a, cs, 0.0);
    const MotionValidator free(world, a, {}, 0.0);
    const WaitTiming timing(v);
    const auto poses = [](const std::vector<Vec2>& pts) {
      std::vector<Pose> out(pts.size());
      for (std::size_t k = 0; k < pts.size(); ++k) out[k].p = pts[k];
      return out;
    };
    if (!fastest_timing(poses(path), timing)) continue;  // the guide itself cannot be timed
    ++trials;
    LowLevelSettings without;
    without.corner_cut_passes = 0;
    LowLevelSettings with;
    Rng r1(trial);
    Rng r2(trial);
    const std::vector<Vec2> base =
        shortcut_timed_path(path, free, timing, without, r1, TerminationCondition());
    const std::vector<Vec2> cut = shortcut_timed_path(path, free, timing, with, r2, TerminationCondition());
    const std::optional<Trajectory> tb = fastest_timing(poses(base), timing);
    const std::optional<Trajectory> tc = fastest_timing(poses(cut), timing);
    REQUIRE(tb);
    REQUIRE(tc);
    CHECK(cut.front() == a.start);
    CHECK(cut.back() == a.goal);
    CHECK(tc->end_time() <= tb->end_time());
    for (std::size_t k = 0; k + 1 < cut.size(); ++k) CHECK(free.segment_obstacle_free(cut[k], cut[k + 1]));
    for (const Constraint& c : cs) CHECK_FALSE(violates(*tc, c));
    gained += tc->end_time() < tb->end_time() * (1.0 - 1e-9) ? 1 : 0;
  }
  CHECK(trials >= 6);
  CHECK(gained >= 1);
}

// Two vertices 4.4e-16 apart at t = 899 (whose time stamps are 1.1e-13 apart)
// arrive at the same stamp: such a timing would jump in zero time, which no
// plan may do (and the validator refuses as ill-formed), so fastest_timing
// returns a well-formed trajectory or none.
TEST_CASE("fastest timing never returns a jump in zero time", "[wait_timing]") {
  const CollisionWorld world(room(1000, 100));
  const Agent a = test::disk_agent("a0", {900, 50}, {1, 50}, 2.0);
  const Constraint c = moving_disk({{{500, 90}, 0.0}}, 0.0, 1.0, 1.0);  // out of the way, soon over
  const MotionValidator v(world, a, {c}, 0.0);
  const WaitTiming timing(v);
  std::vector<Pose> path(3);
  path[0].p = a.start;
  path[1].p = Vec2(std::nextafter(std::nextafter(1.0, 2.0), 2.0), 50);
  path[2].p = a.goal;
  const double t_bend = (path[1].p - a.start).norm();
  REQUIRE(t_bend + (a.goal - path[1].p).norm() == t_bend);  // the stamps cannot separate them
  const std::optional<Trajectory> tr = fastest_timing(path, timing);
  if (tr) CHECK_FALSE(tr->check().has_value());
  // A bend that the stamps do separate is timed as usual.
  path[1].p = Vec2(400, 50);
  const std::optional<Trajectory> ok = fastest_timing(path, timing);
  REQUIRE(ok);
  CHECK_FALSE(ok->check().has_value());
  CHECK(ok->end_time() == Approx(899.0));
}
