#include <catch2/catch.hpp>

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
