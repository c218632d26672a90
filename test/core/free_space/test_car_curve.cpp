#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "cecbs/core/kinematics.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/car_curve.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = std::numbers::pi;

Pose random_pose(Rng& rng, double size) {
  const auto [x, y] = uniform_xy(rng, -size, size, -size, size);
  return {Vec2(x, y), uniform(rng, -kPi, kPi)};
}

// An admissible curve of random pieces (curvature within 1 / rho; reverse
// pieces only when allowed), for the optimality property.
CarCurve random_admissible(Rng& rng, const Pose& start, double rho, bool reverse) {
  CarCurve c{start, {}};
  const int pieces = 1 + static_cast<int>(uniform_index(rng, 6));
  for (int k = 0; k < pieces; ++k) {
    const double kind = uniform01(rng);
    const double curvature = kind < 0.3 ? 0.0 : uniform(rng, -1.0, 1.0) / rho;
    c.pieces.push_back({uniform(rng, 0.0, 4.0 * rho), curvature, reverse && uniform01(rng) < 0.4});
  }
  return c;
}

}  // namespace

TEST_CASE("car curves reach the end pose with curvature at most 1 / rho", "[car_curve]") {
  Rng rng(7);
  for (const bool reverse : {false, true}) {
    for (int trial = 0; trial < 400; ++trial) {
      const double rho = uniform(rng, 0.2, 5.0);
      const Pose a = random_pose(rng, 20.0);
      const Pose b = random_pose(rng, 20.0);
      const CarCurve c = shortest_car_curve(a, b, rho, reverse);
      const Pose end = c.end();
      INFO("reverse " << reverse << " trial " << trial);
      CHECK((end.p - b.p).norm() <= 1e-9 * (1.0 + b.p.norm() + c.length()));
      CHECK(angle_between(end.theta, b.theta) <= 1e-9);
      for (const CurvePiece& piece : c.pieces) {
        CHECK(std::abs(piece.curvature) <= (1.0 + 1e-12) / rho);
        CHECK(piece.length > 0.0);
        if (!reverse) CHECK_FALSE(piece.reverse);
      }
      CHECK(c.length() >= (b.p - a.p).norm() * (1.0 - 1e-12));
      CHECK(car_distance(a, b, rho, reverse) == c.length());
    }
  }
}

TEST_CASE("the shortest car curve is never longer than another admissible curve to the same pose",
          "[car_curve]") {
  Rng rng(11);
  for (const bool reverse : {false, true}) {
    for (int trial = 0; trial < 600; ++trial) {
      const double rho = uniform(rng, 0.5, 3.0);
      const Pose a = random_pose(rng, 10.0);
      const CarCurve other = random_admissible(rng, a, rho, reverse);
      const CarCurve best = shortest_car_curve(a, other.end(), rho, reverse);
      INFO("reverse " << reverse << " trial " << trial << " other " << other.length());
      CHECK(best.length() <= other.length() * (1.0 + 1e-9) + 1e-9);
    }
  }
}

TEST_CASE("Reeds-Shepp curves are never longer than Dubins curves and reverse where that pays",
          "[car_curve]") {
  Rng rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Pose a = random_pose(rng, 10.0);
    const Pose b = random_pose(rng, 10.0);
    CHECK(car_distance(a, b, 1.0, true) <= car_distance(a, b, 1.0, false) * (1.0 + 1e-12));
  }
  // Straight behind the car: reversing is the whole curve.
  const CarCurve back = shortest_car_curve({Vec2(0, 0), 0.0}, {Vec2(-5, 0), 0.0}, 1.0, true);
  REQUIRE(back.pieces.size() == 1);
  CHECK(back.pieces[0].reverse);
  CHECK(back.length() == Approx(5.0));
  // A quarter turn to the left, exactly.
  const CarCurve left = shortest_car_curve({Vec2(0, 0), 0.0}, {Vec2(2, 2), kPi / 2}, 2.0, false);
  REQUIRE(left.pieces.size() == 1);
  CHECK(left.pieces[0].curvature == Approx(0.5));
  CHECK(left.length() == Approx(kPi));
}

TEST_CASE("curves scale with the turning radius", "[car_curve]") {
  Rng rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose a = random_pose(rng, 10.0);
    const Pose b = random_pose(rng, 10.0);
    for (const bool reverse : {false, true}) {
      const double unit = car_distance(a, b, 1.5, reverse);
      const double scaled = car_distance({a.p * 1000.0, a.theta}, {b.p * 1000.0, b.theta}, 1500.0, reverse);
      CHECK(scaled == Approx(unit * 1000.0).epsilon(1e-9));
    }
  }
}

TEST_CASE("a car curve becomes a schedule of arcs that follows it", "[car_curve]") {
  Rng rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose a = random_pose(rng, 10.0);
    const Pose b = random_pose(rng, 10.0);
    const CarCurve c = shortest_car_curve(a, b, 1.0, trial % 2 == 1);
    const Trajectory tr = car_trajectory(c, 2.0, 1.0);
    REQUIRE(tr.follows_arcs());
    CHECK_FALSE(tr.check().has_value());
    CHECK(tr.length() == Approx(c.length()).epsilon(1e-9));
    CHECK(tr.end_time() == Approx(1.0 + c.length() / 2.0).epsilon(1e-12));
    // The schedule's position at each time is the curve's at that distance.
    for (int k = 0; k <= 50; ++k) {
      const double s = c.length() * k / 50.0;
      const Vec2 p = tr.position_at(1.0 + s / 2.0);
      CHECK((p - c.at(s).p).norm() <= 1e-9 * (1.0 + c.length()));
      CHECK(angle_between(tr.heading_at(1.0 + s / 2.0), c.at(s).theta) <= 1e-9);
    }
    // Every segment is an arc tangent to the headings at its ends.
    for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
      const TimedPoint& p = tr[k];
      const TimedPoint& q = tr[k + 1];
      const double turn = q.theta - p.theta;
      const double start = arc_start_direction(p.p, q.p, turn);
      CHECK(std::min(angle_between(start, p.theta), angle_between(start, p.theta + kPi)) <= 1e-7);
      CHECK(std::abs(turn) < kPi / 2 + 1e-9);
    }
  }
}

TEST_CASE("car curves refuse a radius that is not positive", "[car_curve]") {
  CHECK_THROWS_AS(shortest_car_curve({}, {Vec2(1, 0), 0.0}, 0.0, false), std::invalid_argument);
  CHECK_THROWS_AS(shortest_car_curve({}, {Vec2(NAN, 0), 0.0}, 1.0, true), std::invalid_argument);
}
