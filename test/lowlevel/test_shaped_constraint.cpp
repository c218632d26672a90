// ShapedConstraintIndex: constraints whose forbidden region is the other
// agent's moving body, checked with both real shapes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../support/shape_separation.hpp"

#include "shaped_constraint.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

Constraint body_constraint(const Body& other, std::vector<TimedPoint> path, double t_from, double t_to) {
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory(std::move(path));
  c.t_from = t_from;
  c.t_to = t_to;
  c.radius = 0.0;
  c.body = other;
  return c;
}

}  // namespace

TEST_CASE("shaped constraint: the real shapes decide where the bounding circles overlap",
          "[shaped_constraint]") {
  //   y
  //   3  o - - - - - - - - - - - - -> disk (r = 1) along y = 3: clear of the box
  //   1       +------+
  //   0  o ---|- box-|-------------> disk along y = 0: runs into the box
  //  -1       +------+
  //           8     12   (box 4 x 2 parked at (10, 0), bounding radius 2.24)
  const Body box = Body::box(4.0, 2.0);
  const Body disk = Body::disk(1.0);
  const ShapedConstraintIndex parked(body_constraint(box, {{{10.0, 0.0}, 0.0, 0.0}}, 0.0, kInf), disk);
  CHECK(parked.violated({{0.0, 0.0}, 0.0}, 0.0, {{20.0, 0.0}, 0.0}, 20.0));
  // Bounding circles: 3 < 1 + 2.24, so only the shapes keep it clear.
  CHECK_FALSE(parked.violated({{0.0, 3.0}, 0.0}, 0.0, {{20.0, 3.0}, 0.0}, 20.0));
  // Touching counts: along y = 2 the disk touches the box's top side (y = 1).
  CHECK(parked.violated({{0.0, 2.0}, 0.0}, 0.0, {{20.0, 2.0}, 0.0}, 20.0));
  // Parked beside it for ever, with its own body: a box above the box, turned.
  const Body slab = Body::box(6.0, 1.0);
  const ShapedConstraintIndex by_slab(body_constraint(box, {{{10.0, 0.0}, 0.0, 0.0}}, 0.0, kInf), slab);
  CHECK_FALSE(by_slab.violated({{10.0, 1.6}, 0.0}, 5.0, {{10.0, 1.6}, 0.0}, kInf));
  CHECK(by_slab.violated({{10.0, 1.6}, kPi / 2.0}, 5.0, {{10.0, 1.6}, kPi / 2.0}, kInf));
}

TEST_CASE("shaped constraint: a rotating body and the window", "[shaped_constraint]") {
  //   y
  //   5  |   the box (10 x 1) turns about the origin from theta 0 (t = 0)
  //   4  o   to pi/2 (t = 10); the disk (r = 0.5) waits at (0, 4)
  //      |
  //   0  +=====  ->  reaches y = 5 at t = 10
  const Body stick = Body::box(10.0, 1.0);
  const Body disk = Body::disk(0.5);
  const std::vector<TimedPoint> turn{{{0.0, 0.0}, 0.0, 0.0}, {{0.0, 0.0}, 10.0, kPi / 2.0}};
  const Pose wait{{0.0, 4.0}, 0.0};
  CHECK(ShapedConstraintIndex(body_constraint(stick, turn, 0.0, 10.0), disk).violated(wait, 0.0, wait, 20.0));
  // Until t = 3 the stick is at most 0.47 rad up: its near end is far below the disk.
  CHECK_FALSE(
      ShapedConstraintIndex(body_constraint(stick, turn, 0.0, 3.0), disk).violated(wait, 0.0, wait, 20.0));
  // The same window, but the disk comes only after it.
  CHECK_FALSE(
      ShapedConstraintIndex(body_constraint(stick, turn, 0.0, 10.0), disk).violated(wait, 10.5, wait, 20.0));
  // Two disks are checked in closed form as well (first_contact's exact case).
  const ShapedConstraintIndex disks(body_constraint(disk, {{{0.0, 0.0}, 0.0, 0.0}}, 0.0, kInf), disk);
  CHECK(disks.violated({{-5.0, 0.99}, 0.0}, 0.0, {{5.0, 0.99}, 0.0}, 10.0));
  CHECK_FALSE(disks.violated({{-5.0, 1.01}, 0.0}, 0.0, {{5.0, 1.01}, 0.0}, 10.0));
}

TEST_CASE("shaped constraint: never clear where a dense sample overlaps", "[shaped_constraint]") {
  // Random boxes moving (position and heading) against a random moving box
  // path of a few pieces: a motion reported free has no sample at which the
  // shapes overlap by more than 1e-6.
  std::mt19937_64 gen(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto rnd = [&](double lo, double hi) { return lo + (hi - lo) * u(gen); };
  int violated = 0, free = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Body self = Body::box(rnd(1.0, 6.0), rnd(0.5, 3.0));
    const Body other = Body::box(rnd(1.0, 6.0), rnd(0.5, 3.0));
    std::vector<TimedPoint> path;
    double t = rnd(0.0, 2.0);
    Vec2 p(rnd(-5.0, 5.0), rnd(-5.0, 5.0));
    double h = rnd(-kPi, kPi);
    for (int k = 0; k < 4; ++k) {
      path.push_back({p, t, h});
      t += rnd(0.5, 3.0);
      p += Vec2(rnd(-4.0, 4.0), rnd(-4.0, 4.0));
      h += rnd(-1.5, 1.5);
    }
    const double t_from = rnd(0.0, 4.0);
    const double t_to = u(gen) < 0.3 ? kInf : t_from + rnd(1.0, 8.0);
    const Constraint c = body_constraint(other, path, t_from, t_to);
    const ShapedConstraintIndex index(c, self);
    const Pose a{{rnd(-8.0, 8.0), rnd(-8.0, 8.0)}, rnd(-kPi, kPi)};
    const Pose b{{rnd(-8.0, 8.0), rnd(-8.0, 8.0)}, a.theta + rnd(-2.0, 2.0)};
    const double t_a = rnd(0.0, 4.0);
    const double t_b = t_a + rnd(1.0, 8.0);
    const bool hit = index.violated(a, t_a, b, t_b);
    (hit ? violated : free) += 1;
    if (hit) continue;
    const Trajectory other_tr(path);
    for (int s = 0; s <= 2000; ++s) {
      const double ts = t_a + (t_b - t_a) * s / 2000.0;
      if (ts < t_from || ts > t_to) continue;
      const double w = (ts - t_a) / (t_b - t_a);
      const Vec2 ps = a.p + w * (b.p - a.p);
      const double hs = a.theta + w * (b.theta - a.theta);
      const double sep =
          test::separation(self, ps, hs, other, other_tr.position_at(ts), other_tr.heading_at(ts));
      INFO("trial " << trial << " sample " << s);
      REQUIRE(sep > -1e-6);
    }
  }
  // Both outcomes occur often enough for the property to mean something.
  CHECK(violated > 50);
  CHECK(free > 50);
}

TEST_CASE("shaped constraint: bad input is named", "[shaped_constraint]") {
  Constraint c = body_constraint(Body::disk(1.0), {{{0.0, 0.0}, 0.0, 0.0}}, 0.0, 1.0);
  c.body.reset();
  CHECK_THROWS_WITH(ShapedConstraintIndex(c, Body::disk(1.0)),
                    "ShapedConstraintIndex: the constraint has no body");
  const ShapedConstraintIndex ok(body_constraint(Body::disk(1.0), {{{0.0, 0.0}, 0.0, 0.0}}, 0.0, 1.0),
                                 Body::box(2.0, 1.0));
  CHECK_THROWS_WITH(ok.violated({{0.0, 0.0}, 0.0}, 1.0, {{1.0, 0.0}, 0.0}, 0.5),
                    Catch::Contains("t1 must be >= t0"));
}
