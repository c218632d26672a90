#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "../support/polyline_distance.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/trajectory.hpp"

using namespace cecbs;

// (0,0) --4--> (4,0) --3--> (4,3) at speed 2: times 0, 2, 3.5
TEST_CASE("trajectory evaluation follows the before-start / parked rules", "[trajectory]") {
  const Trajectory tr = Trajectory::from_polyline({{0, 0}, {4, 0}, {4, 3}}, 2.0);
  REQUIRE(tr.size() == 3);
  CHECK(tr[1].t == Approx(2.0));
  CHECK(tr.end_time() == Approx(3.5));
  CHECK(tr.length() == Approx(7.0));
  CHECK(tr.position_at(-5.0) == Vec2(0, 0));
  CHECK(tr.position_at(1.0).isApprox(Vec2(2, 0)));
  CHECK(tr.position_at(2.75).isApprox(Vec2(4, 1.5)));
  CHECK(tr.position_at(100.0) == Vec2(4, 3));
  CHECK(tr.length_until(2.75) == Approx(5.5));
  CHECK_FALSE(tr.check().has_value());
}

TEST_CASE("trajectory check finds decreasing time and jumps", "[trajectory]") {
  Trajectory back({{{0, 0}, 0.0}, {{1, 0}, 1.0}, {{2, 0}, 0.5}});
  REQUIRE(back.check().has_value());
  CHECK(back.check()->find("time decreases at point 2") != std::string::npos);
  Trajectory jump({{{0, 0}, 0.0}, {{1, 0}, 0.0}});
  REQUIRE(jump.check().has_value());
  CHECK(jump.check()->find("zero time") != std::string::npos);
}

// Heading 0 -> pi/2 over [0, 2], then held: the same clamping as the position.
TEST_CASE("heading_at interpolates theta like the position", "[trajectory]") {
  const Trajectory tr({{{0, 0}, 0.0, 0.0}, {{2, 0}, 2.0, 1.5}, {{2, 2}, 4.0, 1.5}});
  CHECK(tr.heading_at(-1.0) == 0.0);
  CHECK(tr.heading_at(1.0) == Approx(0.75));
  CHECK(tr.heading_at(3.0) == Approx(1.5));
  CHECK(tr.heading_at(9.0) == 1.5);
  CHECK_FALSE(tr.check().has_value());
  CHECK_THROWS_WITH(Trajectory().heading_at(0.0), "Trajectory::heading_at: empty trajectory");
}

TEST_CASE("trajectory check wants finite, unwrapped thetas", "[trajectory]") {
  const Trajectory wrapped({{{0, 0}, 0.0, 3.0}, {{1, 0}, 1.0, -3.0}});
  REQUIRE(wrapped.check().has_value());
  CHECK(*wrapped.check() ==
        "heading turns by -6 rad (not less than pi) at point 1 (theta must be unwrapped)");
  const Trajectory nan({{{0, 0}, 0.0, NAN}});
  REQUIRE(nan.check().has_value());
  CHECK(*nan.check() == "point 0 is not finite");
  // A turn in place (same time, same position) is well formed.
  CHECK_FALSE(Trajectory({{{0, 0}, 0.0, 0.0}, {{0, 0}, 0.0, 1.0}}).check().has_value());
}

namespace {

// A plan at `speed` along random arcs and straight legs, with waits between
// some of them; theta is the direction of the step that arrives.
Trajectory random_plan(Rng& rng, double speed) {
  double heading = uniform(rng, -3.0, 3.0);
  std::vector<TimedPoint> pts{{{0.0, 0.0}, 0.0, heading}};
  for (int leg = 0; leg < 6; ++leg) {
    // Turns below 0.05 a step: each chord points within that of its ends' headings.
    const double turn = uniform01(rng) < 0.3 ? 0.0 : uniform(rng, -0.04, 0.04);
    const int steps = 5 + static_cast<int>(uniform_index(rng, 40));
    const double step = uniform(rng, 0.1, 2.0);
    for (int s = 0; s < steps; ++s) {
      heading += turn;
      const TimedPoint& b = pts.back();
      const Vec2 p = b.p + step * Vec2(std::cos(heading), std::sin(heading));
      pts.push_back({p, b.t + (p - b.p).norm() / speed, heading});
    }
    if (uniform01(rng) < 0.4) pts.push_back({pts.back().p, pts.back().t + uniform(rng, 0.5, 5.0), heading});
  }
  return Trajectory(std::move(pts));
}

}  // namespace

TEST_CASE("thinned keeps a straight stretch as one segment", "[trajectory]") {
  std::vector<Vec2> line;
  for (int k = 0; k <= 100; ++k) line.emplace_back(0.3 * k, 0.1 * k);
  const Trajectory dense = Trajectory::from_polyline(line, 2.0);
  const Trajectory thin = thinned(dense, 1e-9);
  REQUIRE(thin.size() == 2);
  CHECK(thin.front().p == dense.front().p);
  CHECK(thin.back().p == dense.back().p);
  CHECK(thin.end_time() == dense.end_time());
  // A chord that is refused keeps the points it would replace, and no others.
  const Trajectory split = thinned(dense, 1e-9, std::numeric_limits<double>::infinity(),
                                   [](const TimedPoint& a, const TimedPoint& b) { return b.t - a.t < 1.0; });
  CHECK(split.size() > 2);
  for (std::size_t k = 0; k + 1 < split.size(); ++k) CHECK(split[k + 1].t - split[k].t < 1.0);
}

TEST_CASE("thinned plans stay within the tolerance, keep waits and never speed up",
          "[trajectory][property]") {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const double speed = uniform(rng, 0.5, 3.0);
    const double tol = uniform(rng, 1e-4, 0.05);
    const bool follow = seed % 2 == 0;
    const double max_turn = follow ? 0.05 : std::numeric_limits<double>::infinity();
    const Trajectory dense = random_plan(rng, speed);
    const Trajectory thin = thinned(dense, tol, max_turn);
    INFO("seed " << seed);
    REQUIRE_FALSE(thin.check().has_value());
    CHECK(thin.size() <= dense.size());
    CHECK(thin.front().p == dense.front().p);
    CHECK(thin.front().t == dense.front().t);
    CHECK(thin.back().p == dense.back().p);
    CHECK(thin.end_time() == dense.end_time());
    CHECK(thin.length() <= dense.length() * (1.0 + 1e-12));
    // Every kept point is a point of the plan, at its time.
    int moved = 0;
    for (const TimedPoint& q : thin.points()) {
      bool found = false;
      for (const TimedPoint& d : dense.points()) found = found || (d.p == q.p && d.t == q.t);
      moved += found ? 0 : 1;
    }
    CHECK(moved == 0);
    int far = 0, fast = 0, turned = 0;
    for (const TimedPoint& q : dense.points())
      far += test::distance_to(thin, q.p) > tol * (1.0 + 1e-9) ? 1 : 0;
    for (std::size_t k = 0; k + 1 < thin.size(); ++k) {
      const double d = (thin[k + 1].p - thin[k].p).norm();
      const double dt = thin[k + 1].t - thin[k].t;
      if (d == 0.0) continue;  // a wait
      fast += d > speed * dt * (1.0 + 1e-9) ? 1 : 0;
      const Vec2 u = thin[k + 1].p - thin[k].p;
      const double direction = std::atan2(u.y(), u.x());
      for (const double theta : {thin[k].theta, thin[k + 1].theta})
        turned +=
            follow && std::abs(std::remainder(theta - direction, 2.0 * std::numbers::pi)) > 0.05 + 1e-12;
    }
    CHECK(far == 0);
    CHECK(fast == 0);
    CHECK(turned == 0);
    // Every wait of the plan is kept, start and end.
    int lost = 0;
    for (std::size_t k = 0; k + 1 < dense.size(); ++k) {
      if (dense[k].p != dense[k + 1].p) continue;
      bool found = false;
      for (std::size_t m = 0; m + 1 < thin.size(); ++m)
        found = found || (thin[m].t == dense[k].t && thin[m + 1].t == dense[k + 1].t);
      lost += found ? 0 : 1;
    }
    CHECK(lost == 0);
  }
}

// A quarter circle of radius 2 about (0, 2), from (0, 0) heading +x to (2, 2)
// heading +y, in 4 time units; and its straight twin over the same points.
TEST_CASE("a car's trajectory follows the arc between its points", "[trajectory]") {
  const double pi = std::numbers::pi;
  const std::vector<TimedPoint> pts{{{0, 0}, 0.0, 0.0}, {{2, 2}, 4.0, pi / 2}};
  const Trajectory arc(pts, Trajectory::Segments::Arcs);
  const Trajectory chord(pts);
  CHECK(arc.follows_arcs());
  CHECK_FALSE(chord.follows_arcs());
  CHECK(arc.length() == Approx(pi));
  CHECK(chord.length() == Approx(std::sqrt(8.0)));
  for (int k = 0; k <= 8; ++k) {
    const double t = 0.5 * k;
    const double phi = pi / 2 * t / 4.0;
    CHECK((arc.position_at(t) - Vec2(2 * std::sin(phi), 2 - 2 * std::cos(phi))).norm() < 1e-12);
    CHECK(arc.heading_at(t) == Approx(phi).margin(1e-15));
    CHECK(arc.length_until(t) == Approx(2 * phi).margin(1e-12));
  }
  CHECK(arc.position_at(-1.0) == Vec2(0, 0));
  CHECK(arc.position_at(9.0) == Vec2(2, 2));
  // Drawn as chords that turn by at most 0.05 rad, on the arc.
  const Trajectory drawn = drawn_path(arc);
  CHECK_FALSE(drawn.follows_arcs());
  CHECK(drawn.size() == 33);  // ceil((pi / 2) / 0.05) = 32 chords
  for (const TimedPoint& q : drawn.points()) CHECK((q.p - Vec2(0, 2)).norm() == Approx(2.0));
  CHECK(drawn_path(chord).points().size() == 2);
  // Chords within each tolerance of the arc at every time, the headings as on the arc.
  for (const double tol : {1e-3, 0.1, 5.0}) {
    const Trajectory ch = chorded(arc, tol);
    CHECK_FALSE(ch.follows_arcs());
    for (int k = 0; k <= 800; ++k) {
      const double t = 0.01 * k;
      CHECK((ch.position_at(t) - arc.position_at(t)).norm() <= tol * (1 + 1e-9));
      CHECK(ch.heading_at(t) == Approx(arc.heading_at(t)).margin(1e-12));
    }
    // Radius 2, a quarter turn: 2 (1 - cos(pi / 4)) = 0.586 from its one chord.
    if (tol == 5.0) CHECK(ch.size() == 2);
  }
  CHECK(chorded(chord, 1e-3).points().size() == 2);
  // Its motion over [1, 3]: the arc's poses at both ends, still an arc.
  const Trajectory mid = between(arc, 1.0, 3.0);
  REQUIRE(mid.size() == 2);
  CHECK(mid.follows_arcs());
  for (const double t : {1.0, 2.0, 3.0}) CHECK((mid.position_at(t) - arc.position_at(t)).norm() < 1e-12);
  CHECK(between(arc, -2.0, -1.0).front().p == Vec2(0, 0));
  CHECK_THROWS_WITH(between(arc, 3.0, 1.0), "between: bad window [3, 1]");
  CHECK_THROWS_WITH(chorded(arc, 0.0), "chorded: tolerance must be finite and > 0 (got 0)");
  // Thinning keeps a car's points: they are its pieces' ends.
  CHECK(thinned(Trajectory({pts[0], {{std::sqrt(2.0), 2 - std::sqrt(2.0)}, 2.0, pi / 4}, pts[1]},
                           Trajectory::Segments::Arcs),
                1.0)
            .size() == 3);
}
