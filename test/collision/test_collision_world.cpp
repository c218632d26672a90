#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "../support/random_obstacles.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/disk_box.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

Rect rect(double x0, double y0, double x1, double y1) {
  return Rect{Vec2(x0, y0), Vec2(x1, y1)};
}

Map make_map(std::vector<Rect> obstacles, Rect bounds = rect(0, 0, 100, 100)) {
  Map map;
  map.bounds = bounds;
  map.obstacles.assign(obstacles.begin(), obstacles.end());
  return map;
}

Map mixed_map(std::vector<Obstacle> obstacles, Rect bounds = rect(0, 0, 100, 100)) {
  Map map;
  map.bounds = bounds;
  map.obstacles = std::move(obstacles);
  return map;
}

// Every variant of the world; the exact (closed-form) ones first.
std::vector<CollisionWorldOptions> exact_variants() {
  return {{Narrowphase::ClosedForm, Broadphase::FclTree},
          {Narrowphase::ClosedForm, Broadphase::BruteForce},
          {Narrowphase::ClosedForm, Broadphase::Grid}};
}
std::vector<CollisionWorldOptions> all_variants() {
  std::vector<CollisionWorldOptions> variants = exact_variants();
  for (Broadphase b : {Broadphase::FclTree, Broadphase::BruteForce, Broadphase::Grid}) {
    variants.push_back({Narrowphase::Fcl, b});
  }
  return variants;
}

std::vector<Rect> random_rects(Rng& rng, int n, double extent, double max_side) {
  std::vector<Rect> rects;
  for (int i = 0; i < n; ++i) {
    const Vec2 lo(uniform(rng, 0, extent - max_side), uniform(rng, 0, extent - max_side));
    rects.push_back(Rect{lo, lo + Vec2(uniform(rng, 1, max_side), uniform(rng, 1, max_side))});
  }
  return rects;
}

}  // namespace

TEST_CASE("bad maps are rejected with the rectangle named", "[collision_world]") {
  CHECK_THROWS_WITH(CollisionWorld(make_map({rect(0, 0, 1, 1), rect(5, 1, 4, 2)})),
                    "CollisionWorld: obstacle 1 has min (5, 1) > max (4, 2)");
  CHECK_THROWS_WITH(CollisionWorld(make_map({}, rect(0, 0, std::numeric_limits<double>::infinity(), 10))),
                    "CollisionWorld: bounds has a non-finite coordinate: min (0, 0), max (inf, 10)");
  CHECK_THROWS_AS(CollisionWorld(make_map({rect(0, 0, 1, 1), rect(5, 1, 4, 2)})), std::invalid_argument);
}

// bounds [0,100]^2, disk r = 5: its centre may range over [5,95]^2
//   +-----------+ 100
//   | +-------+ |
//   | | ok    | |  95
//   | +-------+ |   5
//   +-----------+ 0
TEST_CASE("inside_bounds allows boundary contact, nothing beyond", "[collision_world]") {
  const CollisionWorld world(make_map({}));
  const Body body = Body::disk(5.0);
  CHECK(world.inside_bounds(body, Vec2(5, 5)));
  CHECK(world.inside_bounds(body, Vec2(95, 50)));
  CHECK_FALSE(world.inside_bounds(body, Vec2(4.9999999, 50)));
  CHECK_FALSE(world.inside_bounds(body, Vec2(50, 95.0000001)));
  CHECK_FALSE(world.inside_bounds(body, Vec2(std::nan(""), 50)));
  CHECK(world.segment_clear(body, Vec2(5, 5), Vec2(95, 95)));
  CHECK_FALSE(world.segment_clear(body, Vec2(5, 5), Vec2(96, 95)));
  CHECK_FALSE(world.point_clear(Body::disk(60.0), Vec2(50, 50)));  // larger than the map
}

// The segment (5,20)-(21,8) passes the corner (10,10) of the box [0,10]^2 at
// exactly 5 (closest point (13,14), offset (3,4)).
//   (5,20)
//       .
//          *  (13,14)
//   +----+    .
//   |box |       .
//   +----+          (21,8)
TEST_CASE("a body passing a box corner at exactly r collides, at r + 1e-7 is clear", "[collision_world]") {
  for (const CollisionWorldOptions& options : exact_variants()) {
    const CollisionWorld world(make_map({rect(0, 0, 10, 10)}), options);
    const Vec2 a(5, 20);
    const Vec2 b(21, 8);
    CHECK_FALSE(world.segment_clear(Body::disk(5.0), a, b));
    CHECK(world.first_obstacle_hit(Body::disk(5.0), a, b) == 0);
    CHECK(world.clearance(Body::disk(5.0), a, b) == 0.0);
    CHECK(world.segment_clear(Body::disk(5.0 - 1e-7), a, b));
    CHECK_FALSE(world.first_obstacle_hit(Body::disk(5.0 - 1e-7), a, b));
    CHECK(world.clearance(Body::disk(5.0 - 1e-7), a, b) == Approx(1e-7).epsilon(1e-6));
  }
}

// A corridor between two boxes; a horizontal segment along y = 50.
//   100 +--------------------+
//       |   [ box 1: y>=60 ] |
//       |  a--------------b  |  y = 50: 10 from each box
//       |   [ box 0: y<=40 ] |
//     0 +--------------------+
TEST_CASE("clearance in a corridor and the touching threshold", "[collision_world]") {
  for (const CollisionWorldOptions& options : all_variants()) {
    const CollisionWorld world(make_map({rect(20, 10, 80, 40), rect(20, 60, 80, 90)}), options);
    const Vec2 a(10, 50);
    const Vec2 b(90, 50);
    CHECK(world.clearance(Body::disk(3.0), a, b) == Approx(7.0).margin(1e-9));
    CHECK(world.segment_clear(Body::disk(9.9), a, b));
    CHECK_FALSE(world.segment_clear(Body::disk(10.1), a, b));
    CHECK(world.clearance(Body::disk(10.1), a, b) == 0.0);
    // The segment stops 5 before the boxes begin (x = 20): the end disk decides.
    CHECK(world.clearance(Body::disk(1.0), Vec2(5, 25), Vec2(15, 25)) == Approx(4.0).margin(1e-9));
    CHECK(world.first_obstacle_hit(Body::disk(6.0), Vec2(5, 25), Vec2(15, 25)) == 0);
  }
}

// A degenerate segment is the disk at that point.
//   +------+
//   | box  |  o   p = (13, 5), r = 3: touching the edge x = 10
//   +------+
TEST_CASE("degenerate segments are disks", "[collision_world]") {
  for (const CollisionWorldOptions& options : exact_variants()) {
    const CollisionWorld world(make_map({rect(0, 0, 10, 10)}), options);
    const Vec2 p(13, 5);
    CHECK_FALSE(world.point_clear(Body::disk(3.0), p));
    CHECK_FALSE(world.segment_clear(Body::disk(3.0), p, p));
    CHECK(world.point_clear(Body::disk(2.9), p));
    CHECK(world.clearance(Body::disk(2.0), p, p) == 1.0);
  }
}

// Exact touching along an axis on random coordinates: the disk's centre sits
// exactly r to the right of a box, so the disk touches and must never be
// reported clear, whatever the broadphase's own rounding of the boxes (FCL
// stores centre +- half side, which need not reproduce max.x).
//   +------+
//   | box  |o    centre at max.x + r
//   +------+
TEST_CASE("exact touching survives the broadphase's rounding", "[collision_world]") {
  Rng rng(99);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec2 lo(uniform(rng, 10, 400), uniform(rng, 10, 400));
    const Rect box{lo, lo + Vec2(uniform(rng, 0.1, 90), uniform(rng, 0.1, 90))};
    const double r = std::round(uniform(rng, 0.1, 20) * 1024) / 1024;  // few bits: max.x + r is exact
    const Vec2 p(box.max.x() + r, uniform(rng, box.min.y(), box.max.y()));
    // p.x - max.x is exact (Sterbenz), so this keeps the exactly touching cases.
    if (p.x() - box.max.x() != r) continue;
    ++checked;
    for (const CollisionWorldOptions& options : exact_variants()) {
      const CollisionWorld world(make_map({box}, rect(0, 0, 540, 540)), options);
      INFO("broadphase " << static_cast<int>(options.broadphase) << " box max.x " << box.max.x() << " r "
                         << r);
      REQUIRE_FALSE(world.point_clear(Body::disk(r), p));
      REQUIRE(world.clearance(Body::disk(r), p, p) == 0.0);
    }
  }
  CHECK(checked > 1900);
}

// The disk of radius 2 on the line y = 55 passes the circle of radius 3 about
// (50, 50) at exactly 5 = R + r; the line y = 25 passes the triangle's apex
// (15, 20) at exactly 5.
//   ---*---  y = 55         ----*----  y = 25
//     (o)    circle             /\     triangle (10,10) (20,10) (15,20)
TEST_CASE("a body grazing a circle or a polygon at exactly r collides, a hair less is clear",
          "[collision_world]") {
  const Map map = mixed_map(std::vector<Obstacle>{Obstacle::circle(Vec2(50, 50), 3.0),
                                                  Obstacle::polygon({{10, 10}, {20, 10}, {15, 20}})});
  const double hair = 0x1p-20;
  for (const CollisionWorldOptions& options : exact_variants()) {
    const CollisionWorld world(map, options);
    INFO("broadphase " << static_cast<int>(options.broadphase));
    for (const auto& [a, b, r, hit] :
         {std::tuple{Vec2(40, 55), Vec2(60, 55), 2.0, 0}, std::tuple{Vec2(6, 25), Vec2(30, 25), 5.0, 1}}) {
      CHECK_FALSE(world.segment_clear(Body::disk(r), a, b));
      CHECK(world.first_obstacle_hit(Body::disk(r), a, b) == hit);
      CHECK(world.clearance(Body::disk(r), a, b) == 0.0);
      CHECK(world.segment_clear(Body::disk(r - hair), a, b));
      CHECK_FALSE(world.first_obstacle_hit(Body::disk(r - hair), a, b));
      CHECK(world.clearance(Body::disk(r - hair), a, b) == hair);
    }
    CHECK_FALSE(world.point_clear(Body::disk(2.0), Vec2(50, 55)));
    CHECK(world.point_clear(Body::disk(2.0 - hair), Vec2(50, 55)));
  }
}

// As above for circles: a disk exactly R + r to the right of a circle's
// centre (coordinates of few bits, so that the distance is exact) touches it
// whatever FCL's rounding of the cylinder's bounding box.
//   ( o )o    centre at c.x + R + r
TEST_CASE("exact touching of a circle survives the broadphase's rounding", "[collision_world]") {
  Rng rng(98);
  const auto few_bits = [&](double lo, double hi) { return std::round(uniform(rng, lo, hi) * 1024) / 1024; };
  for (int k = 0; k < 2000; ++k) {
    const Obstacle circle = Obstacle::circle(Vec2(few_bits(50, 400), few_bits(50, 400)), few_bits(0.1, 40));
    const double r = few_bits(0.1, 20);
    const Vec2 p = circle.center() + Vec2(circle.radius() + r, 0.0);
    for (const CollisionWorldOptions& options : exact_variants()) {
      const CollisionWorld world(mixed_map({circle}, rect(0, 0, 540, 540)), options);
      INFO("broadphase " << static_cast<int>(options.broadphase) << " circle " << circle.describe() << " r "
                         << r);
      REQUIRE_FALSE(world.point_clear(Body::disk(r), p));
      REQUIRE(world.clearance(Body::disk(r), p, p) == 0.0);
      REQUIRE(world.point_clear(Body::disk(r - 0x1p-20), p));
    }
  }
}

TEST_CASE("an empty world is clear everywhere inside the bounds", "[collision_world]") {
  for (const CollisionWorldOptions& options : all_variants()) {
    const CollisionWorld world(make_map({}), options);
    CHECK(world.segment_clear(Body::disk(1.0), Vec2(1, 1), Vec2(99, 99)));
    CHECK(std::isinf(world.clearance(Body::disk(1.0), Vec2(1, 1), Vec2(99, 99))));
    CHECK_FALSE(world.first_obstacle_hit(Body::disk(1.0), Vec2(1, 1), Vec2(99, 99)));
  }
}

//   boxes 0 and 2 both cross the path, box 1 is away from it
//   a ---[0]-----[2]--- b        [1]
TEST_CASE("first_obstacle_hit is the lowest index hit, in every variant", "[collision_world]") {
  for (const CollisionWorldOptions& options : all_variants()) {
    const CollisionWorld world(make_map({rect(70, 45, 75, 55), rect(40, 80, 45, 90), rect(30, 45, 35, 55)}),
                               options);
    CHECK(world.first_obstacle_hit(Body::disk(1.0), Vec2(10, 50), Vec2(90, 50)) == 0);
    CHECK(world.first_obstacle_hit(Body::disk(1.0), Vec2(10, 50), Vec2(50, 50)) == 2);
    CHECK_FALSE(world.first_obstacle_hit(Body::disk(1.0), Vec2(10, 20), Vec2(90, 20)));
  }
}

TEST_CASE("non-finite points are never clear, and measuring them throws", "[collision_world]") {
  const CollisionWorld world(make_map({rect(0, 0, 10, 10)}));
  const double nan = std::nan("");
  CHECK_FALSE(world.segment_clear(Body::disk(1.0), Vec2(nan, 50), Vec2(50, 50)));
  CHECK_FALSE(world.point_clear(Body::disk(1.0), Vec2(50, nan)));
  CHECK_THROWS_WITH(world.clearance(Body::disk(1.0), Vec2(nan, 50), Vec2(50, 50)),
                    "CollisionWorld::clearance: a = (nan, 50) is not finite");
  CHECK_THROWS_WITH(world.first_obstacle_hit(Body::disk(1.0), Vec2(50, 50), Vec2(50, INFINITY)),
                    "CollisionWorld::first_obstacle_hit: b = (50, inf) is not finite");
}

TEST_CASE("Auto picks the loop for small maps and FCL's tree for large ones", "[collision_world]") {
  Rng rng(3);
  const int small = CollisionWorld::kBruteForceMaxObstacles;
  CHECK(CollisionWorld(make_map(random_rects(rng, small, 100, 5))).broadphase() == Broadphase::BruteForce);
  CHECK(CollisionWorld(make_map(random_rects(rng, small + 1, 100, 5))).broadphase() == Broadphase::FclTree);
  const CollisionWorld pinned(make_map({}), {Narrowphase::ClosedForm, Broadphase::FclTree});
  CHECK(pinned.broadphase() == Broadphase::FclTree);
}

TEST_CASE("a moved world answers as the original did", "[collision_world]") {
  CollisionWorld original(make_map({rect(40, 40, 60, 60)}));
  CollisionWorld moved(std::move(original));
  CHECK_FALSE(moved.segment_clear(Body::disk(1.0), Vec2(10, 50), Vec2(90, 50)));
  CollisionWorld assigned(make_map({}));
  assigned = std::move(moved);
  CHECK(assigned.map().obstacles.size() == 1);
  CHECK(assigned.clearance(Body::disk(1.0), Vec2(10, 10), Vec2(20, 10)) ==
        Approx(std::hypot(20.0, 30.0) - 1.0));
}

namespace {

// Random segments (short, long, degenerate, grazing an obstacle) on `map`:
// every variant agrees with a loop over all obstacles with the definition of
// d(seg, O) (the box closed form for boxes, Obstacle::segment_distance for the
// other shapes). The FCL narrowphase is held to its measured accuracy
// (test_disk_box.cpp): booleans equal except within 1e-8 of the extent of
// touching, clearances to 1e-9 except within 1e-6 of the extent of contact.
// Returns how many queries touched an obstacle.
int check_random_queries(const Map& map, Rng& rng, int queries, double extent) {
  std::vector<CollisionWorld> worlds;
  for (const CollisionWorldOptions& options : all_variants()) worlds.emplace_back(map, options);
  int hits = 0;
  for (int k = 0; k < queries; ++k) {
    const Body body = Body::disk(uniform(rng, 0.5, 15.0));
    const double r = body.radius();
    const Vec2 a(uniform(rng, 0, extent), uniform(rng, 0, extent));
    const double len = std::array<double, 4>{0.0, 20.0, 100.0, 400.0}[uniform_index(rng, 4)];
    const double angle = uniform(rng, 0, 6.283185307179586);
    const Vec2 b = a + len * Vec2(std::cos(angle), std::sin(angle));
    double exact = std::numeric_limits<double>::infinity();
    double gap = std::numeric_limits<double>::infinity();  // signed distance to touching
    bool any_near = false;                                 // some obstacle within FCL's band
    int lowest = -1;
    for (int i = 0; i < static_cast<int>(map.obstacles.size()); ++i) {
      const Obstacle& o = map.obstacles[i];
      const double d = o.is_box() ? segment_rect_distance(a, b, o.box()) : o.segment_distance(a, b);
      const bool touching = o.is_box() ? capsule_touches_rect(a, b, r, o.box()) : d <= r;
      exact = std::min(exact, std::max(0.0, d - r));
      gap = std::min(gap, d - r);
      any_near = any_near || std::abs(d - r) <= 1e-8 * extent;
      if (lowest < 0 && touching) lowest = i;
    }
    hits += lowest >= 0;
    const bool in_bounds = worlds[0].inside_bounds(body, a) && worlds[0].inside_bounds(body, b);
    for (std::size_t v = 0; v < worlds.size(); ++v) {
      const bool is_exact = worlds[v].options().narrowphase == Narrowphase::ClosedForm;
      INFO("variant " << v << " query " << k << " a " << a.transpose() << " b " << b.transpose() << " r "
                      << r);
      if (is_exact || std::abs(gap) > 1e-8 * extent) {
        REQUIRE(worlds[v].segment_clear(body, a, b) == (in_bounds && lowest < 0));
      }
      if (is_exact || !any_near) REQUIRE(worlds[v].first_obstacle_hit(body, a, b).value_or(-1) == lowest);
      if (is_exact || std::abs(gap) > 1e-6 * extent) {
        REQUIRE(worlds[v].clearance(body, a, b) == Approx(exact).margin(1e-9).epsilon(0));
      }
    }
  }
  return hits;
}

}  // namespace

// Maps of 540 x 540 with 20 rectangles, as the planner's, and with 300.
TEST_CASE("all variants agree on random queries", "[collision_world][fcl]") {
  constexpr double kExtent = 540.0;
  for (int n_rects : {20, 300}) {
    Rng rng(1000 + n_rects);
    const Map map =
        make_map(random_rects(rng, n_rects, kExtent, n_rects == 20 ? 80 : 30), rect(0, 0, kExtent, kExtent));
    check_random_queries(map, rng, n_rects == 20 ? 3000 : 1500, kExtent);
  }
}

// As above on maps of boxes, circles and polygons (the FCL narrowphase: box,
// cylinder, convex prism), held to the same bands.
TEST_CASE("all variants agree on random maps of mixed shapes", "[collision_world][fcl]") {
  constexpr double kExtent = 540.0;
  for (int n_obstacles : {20, 300}) {
    Rng rng(2000 + n_obstacles);
    const double size = n_obstacles == 20 ? 80 : 30;
    const Map map = mixed_map(test::random_obstacles(rng, n_obstacles, 0, kExtent - size, size),
                              rect(0, 0, kExtent, kExtent));
    const int queries = n_obstacles == 20 ? 3000 : 1500;
    const int hits = check_random_queries(map, rng, queries, kExtent);
    CHECK(hits > queries / 10);
    CHECK(hits < queries * 9 / 10);
  }
}

// Properties of the measure itself: clearance is 0 exactly when an obstacle is
// hit, and a sub-segment is never nearer to the obstacles than its segment.
TEST_CASE("clearance is consistent with hits and monotone under sub-segments", "[collision_world]") {
  Rng rng(77);
  const Map map = make_map(random_rects(rng, 60, 540, 60), rect(0, 0, 540, 540));
  const CollisionWorld world(map);
  for (int k = 0; k < 3000; ++k) {
    const Body body = Body::disk(uniform(rng, 0.5, 10.0));
    const Vec2 a(uniform(rng, 0, 540), uniform(rng, 0, 540));
    const Vec2 b(uniform(rng, 0, 540), uniform(rng, 0, 540));
    const double c = world.clearance(body, a, b);
    REQUIRE((c == 0.0) == world.first_obstacle_hit(body, a, b).has_value());
    const double u0 = uniform01(rng);
    const double u1 = uniform(rng, u0, 1.0);
    REQUIRE(world.clearance(body, a + u0 * (b - a), a + u1 * (b - a)) >= c - 1e-9);  // rounding of the ends
  }
}
