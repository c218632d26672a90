#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../support/moving_disk.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/constraint.hpp"

using namespace cecbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const auto make = test::moving_disk;

// Random constraint: a path of 1..40 points with increasing times, a window that
// may start before and end after the path (or be infinite).
Constraint random_constraint(Rng& rng) {
  const int n = 1 + static_cast<int>(uniform_index(rng, 40));
  std::vector<TimedPoint> pts;
  double t = uniform(rng, 0.0, 5.0);
  Vec2 p(uniform(rng, 0.0, 20.0), uniform(rng, 0.0, 20.0));
  for (int k = 0; k < n; ++k) {
    pts.push_back({p, t});
    t += uniform(rng, 0.05, 1.0);
    p += Vec2(uniform(rng, -2.0, 2.0), uniform(rng, -2.0, 2.0));
  }
  const double t_from = uniform(rng, -2.0, 25.0);
  const double t_to = uniform01(rng) < 0.2 ? kInf : t_from + uniform(rng, 0.0, 20.0);
  return make(std::move(pts), t_from, t_to, uniform(rng, 0.5, 4.0));
}

// Position of the candidate (p0 at t0 -> p1 at t1) at time t in [t0, t1].
Vec2 candidate_at(const Vec2& p0, double t0, const Vec2& p1, double t1, double t) {
  if (!(t1 > t0) || std::isinf(t1)) return p0;
  return p0 + (p1 - p0) * ((t - t0) / (t1 - t0));
}

}  // namespace

// Dense sampling is the independent oracle: wherever a sample inside both the
// candidate's span and the window is closer than r (by a margin), the exact
// check must report an overlap containing it; wherever the exact check reports
// an interval, its middle must be closer than r and its ends at distance ~r or
// on a window/segment boundary.
TEST_CASE("constraint_overlap agrees with dense sampling on random cases", "[constraint]") {
  Rng rng(12345);
  int overlaps = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Constraint c = random_constraint(rng);
    // A candidate passing near a point of the path, at about the time the path is there.
    const TimedPoint& near = c.path[uniform_index(rng, c.path.size())];
    const Vec2 mid = near.p + Vec2(uniform(rng, -3.0, 3.0), uniform(rng, -3.0, 3.0));
    const Vec2 half(uniform(rng, -8.0, 8.0), uniform(rng, -8.0, 8.0));
    const Vec2 p0 = mid - half;
    const Vec2 p1 = mid + half;
    const double t0 = near.t - uniform(rng, 0.0, 8.0);
    const double t1 = near.t + uniform(rng, 0.1, 8.0);
    if (trial % 2 == 0) c.t_from = std::min(c.t_from, near.t);
    const std::optional<TimeInterval> ov = constraint_overlap(c, p0, t0, p1, t1);
    const double lo = std::max(t0, c.t_from);
    const double hi = std::min(t1, c.t_to);
    bool sampled_inside = false;
    const int samples = 4000;
    for (int s = 0; s <= samples && lo <= hi; ++s) {
      const double t = lo + (hi - lo) * s / samples;
      const double d = (candidate_at(p0, t0, p1, t1, t) - c.path.position_at(t)).norm();
      if (d < c.radius - 1e-6) {
        sampled_inside = true;
        REQUIRE(ov.has_value());
        // Inside the first interval, or after it (a later, disjoint overlap).
        CHECK(t >= ov->lo - 1e-9);
      }
    }
    if (ov) {
      ++overlaps;
      CHECK(ov->lo >= lo - 1e-9);
      CHECK(ov->hi <= hi + 1e-9);
      const double mid = 0.5 * (ov->lo + ov->hi);
      CHECK((candidate_at(p0, t0, p1, t1, mid) - c.path.position_at(mid)).norm() < c.radius + 1e-9);
      const double d_lo = (candidate_at(p0, t0, p1, t1, ov->lo) - c.path.position_at(ov->lo)).norm();
      if (ov->lo > lo + 1e-9) CHECK(d_lo == Approx(c.radius).margin(1e-6));
    } else {
      CHECK_FALSE(sampled_inside);
    }
  }
  CHECK(overlaps > 40);  // the random cases do exercise both outcomes
  CHECK(overlaps < 360);
}

TEST_CASE("ConstraintIndex gives the same answers as constraint_overlap", "[constraint]") {
  Rng rng(777);
  for (int trial = 0; trial < 300; ++trial) {
    Constraint c = random_constraint(rng);
    if (trial % 3 == 0) {
      // A long path (several blocks) wandering over the whole area.
      std::vector<TimedPoint> pts;
      Vec2 p(10, 10);
      for (int k = 0; k < 200; ++k) {
        pts.push_back({p, 0.1 * k});
        p += Vec2(uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0));
      }
      c.path = Trajectory(pts);
      c.t_from = uniform(rng, -1.0, 10.0);
      c.t_to = c.t_from + uniform(rng, 0.0, 15.0);
    }
    const ConstraintIndex index(c);
    const Vec2 p0(uniform(rng, 0.0, 20.0), uniform(rng, 0.0, 20.0));
    const Vec2 p1 = p0 + Vec2(uniform(rng, -5.0, 5.0), uniform(rng, -5.0, 5.0));
    const double t0 = uniform(rng, -1.0, 22.0);
    const double t1 = t0 + uniform(rng, 0.0, 6.0);
    const std::optional<TimeInterval> a = constraint_overlap(c, p0, t0, p1, t1);
    const std::optional<TimeInterval> b = index.overlap(p0, t0, p1, t1);
    REQUIRE(a.has_value() == b.has_value());
    CHECK(index.violated(p0, t0, p1, t1) == a.has_value());
    if (a) {
      CHECK(a->lo == b->lo);
      CHECK(a->hi == b->hi);
    }
    CHECK(index.parked_violates(p0, t0) == parked_violates(c, p0, t0));
  }
}

// A point constraint (the paper's): the disk stands at P = (10, 0), radius 2,
// during [4, 6]. The candidate moves along the x axis at speed 1.
//
//   x=0 ----- 8 [ P=10 ] 12 ------ 20     time = x (speed 1, t0 = 0)
TEST_CASE("point constraint forbids its disk only during its window", "[constraint]") {
  const Constraint c = make({{{10, 0}, 0.0}}, 4.0, 6.0, 2.0);
  // Passing at time 8..12: after the window.
  CHECK_FALSE(constraint_overlap(c, {0, 0}, 0.0, {20, 0}, 20.0).has_value());
  // Passing 5 time units earlier: inside the disk over x in (8, 12) = t in (3, 7) -> clipped to [4, 6].
  const auto ov = constraint_overlap(c, {0, 0}, -5.0, {20, 0}, 15.0);
  REQUIRE(ov.has_value());
  CHECK(ov->lo == Approx(4.0));
  CHECK(ov->hi == Approx(6.0));
  // Grazing at distance exactly 2 is touching, not overlapping.
  CHECK_FALSE(constraint_overlap(c, {0, 2}, -5.0, {20, 2}, 15.0).has_value());
  CHECK(constraint_overlap(c, {0, 1.999}, -5.0, {20, 1.999}, 15.0).has_value());
  // Parked inside the disk: violates if parked before t_to, not after.
  CHECK(parked_violates(c, {11, 0}, 5.9));
  CHECK(parked_violates(c, {11, 0}, 1.0));
  // The window is closed: parking from t_to itself overlaps at that instant.
  CHECK(parked_violates(c, {11, 0}, 6.0));
  CHECK_FALSE(parked_violates(c, {11, 0}, 6.0 + 1e-9));
  CHECK_FALSE(parked_violates(c, {13, 0}, 0.0));
}

// A moving constraint: the other body goes up the line x = 10 from (10, -10) at
// t = 0 to (10, 10) at t = 20 (speed 1), radius 1. The candidate goes right along
// y = 0 from (0, 0) at speed 1.
//
//            ^ other (t = 10 at y = 0)
//   cand --> + ------>
//            |
TEST_CASE("moving constraint: crossing in front of the mover overlaps, waiting it out does not",
          "[constraint]") {
  const Constraint c = make({{{10, -10}, 0.0}, {{10, 10}, 20.0}}, 0.0, kInf, 1.0);
  // Both at (10, 0) at t = 10: a head-on crossing.
  const auto ov = constraint_overlap(c, {0, 0}, 0.0, {20, 0}, 20.0);
  REQUIRE(ov.has_value());
  // Relative motion d(t) = (t - 10, 10 - t): |d| < 1 for |t - 10| < 1/sqrt(2).
  CHECK(ov->lo == Approx(10.0 - std::sqrt(0.5)));
  CHECK(ov->hi == Approx(10.0 + std::sqrt(0.5)));
  // Starting 5 later: at x = 10 at t = 15, the other is at y = 5 by then.
  CHECK_FALSE(constraint_overlap(c, {0, 0}, 5.0, {20, 0}, 25.0).has_value());
  // After the path ends the other parks at (10, 10) for ever (t_to = infinity).
  CHECK(parked_violates(c, {10.5, 10}, 100.0));
  CHECK_FALSE(parked_violates(c, {10, 0}, 12.0));
  // Before the path starts the other waits at (10, -10): the same path set off at t = 5.
  const Constraint late = make({{{10, -10}, 5.0}, {{10, 10}, 25.0}}, 0.0, kInf, 1.0);
  CHECK(constraint_overlap(late, {10, -10.5}, 1.0, {10, -10.5}, 3.0).has_value());
  CHECK_FALSE(constraint_overlap(late, {10, -10.5}, 6.0, {10, -10.5}, 8.0).has_value());
}

// Two disjoint overlaps: the constraint disk sits at the origin over [0, 100];
// the candidate passes through it, leaves and comes back... on one segment it
// cannot, so the constraint path does: it moves away and back.
//   path: (0,0)@0 -> (10,0)@10 -> (0,0)@20; candidate parked at (0,0).
TEST_CASE("the first maximal overlap interval is returned", "[constraint]") {
  const Constraint c = make({{{0, 0}, 0.0}, {{10, 0}, 10.0}, {{0, 0}, 20.0}}, 0.0, 100.0, 1.0);
  const auto ov = constraint_overlap(c, {0, 0}, 0.0, {0, 0}, 30.0);
  REQUIRE(ov.has_value());
  CHECK(ov->lo == Approx(0.0));
  CHECK(ov->hi == Approx(1.0));
  // Across a breakpoint the overlap is one interval: parked at (10, 0), the
  // disk arrives at t = 9 and leaves at t = 11.
  const auto across = constraint_overlap(c, {10, 0}, 0.0, {10, 0}, 30.0);
  REQUIRE(across.has_value());
  CHECK(across->lo == Approx(9.0));
  CHECK(across->hi == Approx(11.0));
  const ConstraintIndex index(c);
  const auto again = index.overlap({10, 0}, 0.0, {10, 0}, 30.0);
  REQUIRE(again.has_value());
  CHECK(again->hi == Approx(11.0));
}

TEST_CASE("instants and empty windows", "[constraint]") {
  const Constraint c = make({{{0, 0}, 0.0}}, 2.0, 2.0, 1.0);  // one instant
  CHECK(constraint_overlap(c, {0.5, 0}, 0.0, {0.5, 0}, 5.0).has_value());
  CHECK_FALSE(constraint_overlap(c, {0.5, 0}, 2.5, {0.5, 0}, 5.0).has_value());
  const Constraint inverted = make({{{0, 0}, 0.0}}, 3.0, 2.0, 1.0);
  CHECK_FALSE(constraint_overlap(inverted, {0, 0}, 0.0, {0, 0}, 5.0).has_value());
  // A zero-duration motion is checked at both of its ends.
  const Constraint wide = make({{{0, 0}, 0.0}}, 0.0, 10.0, 1.0);
  CHECK(constraint_overlap(wide, {5, 0}, 1.0, {0.5, 0}, 1.0).has_value());
}

TEST_CASE("bad arguments are named in the error", "[constraint]") {
  const Constraint c = make({{{0, 0}, 0.0}}, 0.0, 1.0, 1.0);
  CHECK_THROWS_WITH(constraint_overlap(c, {0, 0}, 2.0, {1, 0}, 1.0),
                    "constraint_overlap: t1 must be >= t0 (got t0 = 2, t1 = 1)");
  CHECK_THROWS_WITH(constraint_overlap(c, {0, 0}, 0.0, {1, 0}, kInf),
                    "constraint_overlap: t1 = +infinity needs p0 == p1 (a parked body)");
  CHECK_THROWS_WITH(constraint_overlap(c, {0, 0}, kInf, {0, 0}, kInf),
                    "constraint_overlap: t0 must be finite (got inf)");
  Constraint negative = c;
  negative.radius = -1.0;
  CHECK_THROWS_WITH(constraint_overlap(negative, {0, 0}, 0.0, {1, 0}, 1.0),
                    "constraint_overlap: radius must be >= 0 (got -1)");
  Constraint empty = c;
  empty.path = Trajectory();
  CHECK_THROWS_WITH(constraint_overlap(empty, {0, 0}, 0.0, {1, 0}, 1.0),
                    "constraint_overlap: constraint path is empty");
  CHECK_THROWS_WITH(ConstraintIndex(empty), "ConstraintIndex: constraint path: trajectory has no points");
  CHECK_THROWS_WITH(ConstraintIndex(c, std::nan("")), "ConstraintIndex: radius must be >= 0 (got nan)");
  const ConstraintIndex index(c);
  CHECK_THROWS_AS(index.violated({0, 0}, 1.0, {0, 0}, 0.0), std::invalid_argument);
}
