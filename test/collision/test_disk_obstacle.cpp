#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../support/random_obstacles.hpp"
#include "cecbs/collision/disk_box.hpp"
#include "cecbs/collision/disk_obstacle.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

// The least obstacle distance over n + 1 evenly spaced points of [a, b]: no
// less than the exact segment distance, and no more than it plus |b - a| / 2n
// (the distance to a set moves no faster than the point).
double sampled_segment_distance(const Vec2& a, const Vec2& b, const Obstacle& obstacle, int n) {
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) least = std::min(least, obstacle.distance(a + (double(k) / n) * (b - a)));
  return least;
}

}  // namespace

// A disk of radius 2 sweeping the line y = 55 passes the circle of radius 3
// about (50, 50) at exactly 5 = R + r; so does the 3-4-5 diagonal (61,48) ->
// (45,60), whose closest point to the centre is (53, 54).
//        (45,60)
//   ------*-------   y = 55, touching at (50, 55)
//        / ( o )     the circle, centre (50, 50), R = 3
//       (61,48)
TEST_CASE("a capsule tangent to a circle at exactly R + r touches it", "[disk_obstacle]") {
  const Obstacle circle = Obstacle::circle(Vec2(50, 50), 3.0);
  for (const auto& [a, b] : {std::pair{Vec2(40, 55), Vec2(60, 55)}, std::pair{Vec2(61, 48), Vec2(45, 60)}}) {
    CHECK(capsule_touches_obstacle(a, b, 2.0, circle));
    CHECK(capsule_obstacle_distance(a, b, 2.0, circle) == 0.0);
    CHECK_FALSE(capsule_touches_obstacle(a, b, 2.0 - 0x1p-20, circle));
    CHECK(capsule_obstacle_distance(a, b, 2.0 - 0x1p-20, circle) == 0x1p-20);
  }
  // A disk at the centre is inside: distance 0, touching.
  CHECK(capsule_touches_obstacle(Vec2(50, 50), Vec2(50, 50), 0.0, circle));
  CHECK(capsule_obstacle_distance(Vec2(50, 50), Vec2(50, 50), 0.5, circle) == 0.0);
}

// The line y = 25 passes the triangle's apex (15, 20) at exactly 5.
//   a-------*-------b   y = 25
//          /\           apex (15, 20)
//         /  \          the triangle
//        +----+         (10, 10), (20, 10)
TEST_CASE("a capsule passing a polygon's vertex at exactly r touches it", "[disk_obstacle]") {
  const Obstacle triangle = Obstacle::polygon({{10, 10}, {20, 10}, {15, 20}});
  CHECK(capsule_touches_obstacle(Vec2(0, 25), Vec2(30, 25), 5.0, triangle));
  CHECK(capsule_obstacle_distance(Vec2(0, 25), Vec2(30, 25), 5.0, triangle) == 0.0);
  CHECK_FALSE(capsule_touches_obstacle(Vec2(0, 25), Vec2(30, 25), 5.0 - 0x1p-20, triangle));
  CHECK(capsule_obstacle_distance(Vec2(0, 25), Vec2(30, 25), 4.0, triangle) == 1.0);
  // A point (a == b) inside, and a segment through the triangle.
  CHECK(capsule_touches_obstacle(Vec2(15, 12), Vec2(15, 12), 0.0, triangle));
  CHECK(capsule_obstacle_distance(Vec2(0, 12), Vec2(30, 12), 1.0, triangle) == 0.0);
  CHECK(capsule_obstacle_distance(Vec2(23, 10), Vec2(23, 10), 1.0, triangle) == 2.0);
}

TEST_CASE("a box obstacle takes the box closed form unchanged", "[disk_obstacle]") {
  Rng rng(5);
  for (int k = 0; k < 2000; ++k) {
    const Obstacle box = test::random_box(rng, 0, 90, 20);
    const Vec2 a(uniform(rng, 0, 100), uniform(rng, 0, 100));
    const Vec2 b = k % 4 == 0 ? a : Vec2(uniform(rng, 0, 100), uniform(rng, 0, 100));
    const double r = uniform(rng, 0, 10);
    REQUIRE(capsule_obstacle_distance(a, b, r, box) == capsule_rect_distance(a, b, r, box.box()));
    REQUIRE(capsule_touches_obstacle(a, b, r, box) == capsule_touches_rect(a, b, r, box.box()));
  }
}

// Random circles and polygons, random segments (a quarter of them points) and
// radii: the distance lies between the densely sampled one minus the sampling
// gap and the sampled one, and touching is exactly distance 0.
TEST_CASE("capsule distances to circles and polygons agree with dense sampling",
          "[disk_obstacle][property]") {
  Rng rng(17);
  const int n = 4000;
  int touching = 0;
  int apart = 0;
  for (int k = 0; k < 3000; ++k) {
    const Obstacle o =
        k % 2 == 0 ? test::random_circle(rng, 20, 80, 30) : test::random_polygon(rng, 20, 80, 30);
    const Vec2 a(uniform(rng, 0, 100), uniform(rng, 0, 100));
    const Vec2 b = k % 4 < 2 ? a : Vec2(uniform(rng, 0, 100), uniform(rng, 0, 100));
    const double r = uniform(rng, 0, 10);
    const double exact = capsule_obstacle_distance(a, b, r, o);
    const double sampled = std::max(0.0, sampled_segment_distance(a, b, o, n) - r);
    INFO("obstacle " << o.describe() << " a " << a.transpose() << " b " << b.transpose() << " r " << r);
    REQUIRE(exact <= sampled + 1e-9);
    REQUIRE(exact >= sampled - (b - a).norm() / (2 * n) - 1e-9);
    REQUIRE(capsule_touches_obstacle(a, b, r, o) == (exact == 0.0));
    (exact == 0.0 ? touching : apart) += 1;
  }
  CHECK(touching > 300);
  CHECK(apart > 500);
}
