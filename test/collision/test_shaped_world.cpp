#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "../../collision/src/shaped_world.hpp"
#include "../support/random_obstacles.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = std::numbers::pi;

Map make_map(std::vector<Rect> obstacles, Rect bounds = Rect{{0, 0}, {100, 100}}) {
  Map map;
  map.bounds = bounds;
  map.obstacles.assign(obstacles.begin(), obstacles.end());
  return map;
}

std::vector<CollisionWorldOptions> broadphases() {
  return {{Narrowphase::ClosedForm, Broadphase::FclTree},
          {Narrowphase::ClosedForm, Broadphase::BruteForce},
          {Narrowphase::ClosedForm, Broadphase::Grid}};
}

// The least distance of the body at q from the obstacles and from outside the
// bounds (negative-free: 0 when touching or overlapping either).
double clearance_at(const Map& map, const Body& body, const Pose& q) {
  const std::vector<Vec2> o = body.outline(q.p, q.theta);
  double d = std::numeric_limits<double>::infinity();
  for (const Vec2& v : o) {
    d = std::min({d, v.x() - map.bounds.min.x(), map.bounds.max.x() - v.x(), v.y() - map.bounds.min.y(),
                  map.bounds.max.y() - v.y()});
  }
  d = std::max(d, 0.0);
  for (const Obstacle& obstacle : map.obstacles) {
    if (obstacle.is_circle())
      d = std::min(d, std::max(0.0, convex_point_distance(o, obstacle.center()) - obstacle.radius()));
    else
      d = std::min(
          d, convex_distance(o, obstacle.is_box() ? rect_polygon(obstacle.box()) : obstacle.vertices()));
  }
  return d;
}

}  // namespace

TEST_CASE("a box longer than a corridor is wide passes it only lengthwise", "[shaped_world]") {
  // A corridor 4 wide (y in [48, 52]) between two walls; a 10 x 2 box.
  //   ######################    y = 52 .. 100
  //   ====>                     the box, lengthwise: fits
  //   ######################    y = 0 .. 48
  const Map map = make_map({Rect{{30, 52}, {70, 100}}, Rect{{30, 0}, {70, 48}}});
  const Body box = Body::box(10, 2);
  for (const CollisionWorldOptions& options : broadphases()) {
    const CollisionWorld world(map, options);
    CHECK(world.pose_clear(box, {{10, 50}, 0.0}));
    CHECK(world.motion_clear(box, {{10, 50}, 0.0}, {{90, 50}, 0.0}));
    // Crosswise it hits the walls.
    CHECK_FALSE(world.motion_clear(box, {{10, 50}, kPi / 2}, {{90, 50}, kPi / 2}));
    CHECK_FALSE(world.pose_clear(box, {{50, 50}, kPi / 2}));
    // Turning in place outside the corridor is free; inside it is not.
    CHECK(world.motion_clear(box, {{15, 50}, 0.0}, {{15, 50}, kPi / 2}));
    CHECK_FALSE(world.motion_clear(box, {{50, 50}, 0.0}, {{50, 50}, 0.3}));
    // A turn of one and a half turns checks every heading on the way.
    CHECK(world.motion_clear(box, {{15, 50}, 0.0}, {{15, 50}, 3 * kPi}));
    // Turning while moving into the corridor catches the corner.
    CHECK_FALSE(world.motion_clear(box, {{20, 50}, kPi / 2}, {{40, 50}, 0.0}));
  }
}

TEST_CASE("polygons stay inside the bounds: touching from inside only while translating", "[shaped_world]") {
  const CollisionWorld world(make_map({}));
  const Body box = Body::box(10, 2);
  CHECK(world.pose_clear(box, {{5, 50}, 0.0}));  // touches x = 0
  CHECK(world.motion_clear(box, {{5, 20}, 0.0}, {{5, 80}, 0.0}));
  CHECK_FALSE(world.pose_clear(box, {{4.9, 50}, 0.0}));
  CHECK_FALSE(world.motion_clear(box, {{50, 50}, 0.0}, {{4.9, 50}, 0.0}));
  // Turning in place near the side: lying along x it reaches 5 from its
  // centre, but a corner swings out to sqrt(26) = 5.099 on the way up.
  CHECK_FALSE(world.motion_clear(box, {{5.05, 50}, 0.0}, {{5.05, 50}, kPi / 2}));
  CHECK(world.motion_clear(box, {{5.1, 50}, 0.0}, {{5.1, 50}, kPi / 2}));
  // Standing up (x extent +-1) a small turn keeps it well inside.
  CHECK(world.motion_clear(box, {{5.2, 50}, kPi / 2}, {{5.2, 50}, kPi / 2 + 0.01}));
  CHECK_FALSE(world.pose_clear(box, {{NAN, 50}, 0.0}));
  CHECK_FALSE(world.motion_clear(box, {{50, 50}, 0.0}, {{50, 50}, INFINITY}));
  // Disks keep their exact closed form.
  CHECK(world.motion_clear(Body::disk(5), {{5, 20}, 1.0}, {{5, 80}, 2.0}));
}

// Random maps (six boxes, or with `mixed` six boxes, circles or polygons),
// bodies and motions (turns in place, translations, both): motion_clear is
// never clear where a dense sample touches, and never blocked unless some
// sample comes within `band(lipschitz)` (plus the sampling gap).
template <class Band>
void check_random_motions(Narrowphase narrowphase, std::uint64_t seed, const Band& band, bool mixed = false) {
  Rng rng(seed);
  int clear = 0;
  int blocked = 0;
  for (int round = 0; round < 300; ++round) {
    std::vector<Rect> obstacles;
    for (int i = 0; i < 6 && !mixed; ++i) {
      const Vec2 lo(uniform(rng, 0, 90), uniform(rng, 0, 90));
      obstacles.push_back(Rect{lo, lo + Vec2(uniform(rng, 1, 15), uniform(rng, 1, 15))});
    }
    Map map = make_map(obstacles);
    if (mixed) map.obstacles = test::random_obstacles(rng, 6, 0, 90, 15);
    CollisionWorldOptions options = broadphases()[uniform_index(rng, 3)];
    options.narrowphase = narrowphase;
    const CollisionWorld world(map, options);
    const Body body =
        uniform01(rng) < 0.5
            ? Body::box(uniform(rng, 2, 12), uniform(rng, 1, 4))
            : Body::polygon({{uniform(rng, 2, 6), 0}, {-2, uniform(rng, 1, 4)}, {-2, -uniform(rng, 1, 4)}});
    const Pose a{{uniform(rng, 5, 95), uniform(rng, 5, 95)}, uniform(rng, -kPi, kPi)};
    const double pick = uniform01(rng);
    const Vec2 step(uniform(rng, -20, 20), uniform(rng, -20, 20));
    const Pose b = pick < 0.3   ? Pose{a.p, a.theta + uniform(rng, -7, 7)}  // turn in place
                   : pick < 0.6 ? Pose{a.p + step, a.theta}                 // translate
                                : Pose{a.p + step, a.theta + uniform(rng, -3, 3)};
    const bool ok = world.motion_clear(body, a, b);
    // Dense samples: the motion bound L says consecutive samples differ by at
    // most L / n in distance, so a touch anywhere shows as <= L / n somewhere.
    const int n = 20000;
    const double lipschitz = (b.p - a.p).norm() + std::abs(b.theta - a.theta) * body.bounding_radius();
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= n; ++k)
      least = std::min(least, clearance_at(map, body, interpolate(a, b, double(k) / n)));
    INFO("round " << round << " least " << least);
    if (ok) {
      REQUIRE(least > 0.0);
      if (a.theta != b.theta) REQUIRE(least >= kShapedClearance * body.bounding_radius() * (1 - 1e-9));
      ++clear;
    } else {
      REQUIRE(least <= band(body, lipschitz) + lipschitz / n + 1e-9);
      ++blocked;
    }
  }
  CHECK(clear > 50);
  CHECK(blocked > 50);
}

TEST_CASE("motion_clear never reports clear where a dense sample touches", "[shaped_world][slow]") {
  // Blocked means a sample within 2 eps: the contract of shaped_motion.hpp.
  check_random_motions(Narrowphase::ClosedForm, 61, [](const Body& body, double) {
    return 2 * kShapedClearance * body.bounding_radius();
  });
}

TEST_CASE("FCL's conservative advancement agrees with dense sampling, to 1e-4 of the motion",
          "[shaped_world][fcl][slow]") {
  // FCL stops at a time step of 1e-4 (fcl_settings.cpp): a distance of at most
  // 1e-4 of the motion bound counts as contact there.
  check_random_motions(Narrowphase::Fcl, 61, [](const Body& body, double lipschitz) {
    return 1e-4 * lipschitz + 2 * kShapedClearance * body.bounding_radius();
  });
}

TEST_CASE("motion_clear near circles and polygons never reports clear where a dense sample touches",
          "[shaped_world][slow]") {
  check_random_motions(
      Narrowphase::ClosedForm, 62,
      [](const Body& body, double) { return 2 * kShapedClearance * body.bounding_radius(); }, true);
}

TEST_CASE("FCL's advancement near circles and polygons agrees with dense sampling, to 1e-4 of the motion",
          "[shaped_world][fcl][slow]") {
  check_random_motions(
      Narrowphase::Fcl, 62,
      [](const Body& body, double lipschitz) {
        return 1e-4 * lipschitz + 2 * kShapedClearance * body.bounding_radius();
      },
      true);
}

// A 10 x 2 box at (50, 50) turning from 0 to pi / 2: its corner (5, 1) swings
// through straight up at sqrt(26) from the centre, above both end outlines
// (y <= 51 lying, y <= 55 standing). A circle (R = 2) or a triangle's apex
// just above that point is missed, just below it is hit, and only mid-turn.
//        (o)  or  \/      at 50 + sqrt(26) + gap (+ R)
//         .
//     +---.---+   the box lying; the corner's arc
TEST_CASE("a box turning in place sweeps its corner past a circle or a polygon above it", "[shaped_world]") {
  const Body box = Body::box(10, 2);
  const double reach = 50.0 + std::sqrt(26.0);
  for (const double gap : {0.01, -0.01}) {
    const std::vector<Obstacle> obstacles = {
        Obstacle::circle(Vec2(50, reach + gap + 2.0), 2.0),
        Obstacle::polygon({{50, reach + gap}, {53, reach + gap + 4}, {47, reach + gap + 4}})};
    for (const Obstacle& obstacle : obstacles) {
      Map map = make_map({});
      map.obstacles = {obstacle};
      for (const CollisionWorldOptions& options : broadphases()) {
        const CollisionWorld world(map, options);
        INFO("obstacle " << obstacle.describe() << " broadphase " << static_cast<int>(options.broadphase));
        CHECK(world.pose_clear(box, {{50, 50}, 0.0}));
        CHECK(world.pose_clear(box, {{50, 50}, kPi / 2}));
        CHECK(world.motion_clear(box, {{50, 50}, 0.0}, {{50, 50}, kPi / 2}) == (gap > 0));
        // The same turn while moving up by a hair: conservative advancement.
        CHECK(world.motion_clear(box, {{50, 50}, 0.0}, {{50, 50 + 1e-9}, kPi / 2}) == (gap > 0));
        // Translating up, standing: the top edge (y = 55 at the start) meets
        // the obstacle's lowest point exactly when moved by its height.
        const double lowest = reach + gap - 55.0;
        CHECK_FALSE(world.motion_clear(box, {{50, 50}, kPi / 2}, {{50, 50 + lowest}, kPi / 2}));
        CHECK(world.motion_clear(box, {{50, 50}, kPi / 2}, {{50, 50 + 0.9 * lowest}, kPi / 2}));
      }
    }
  }
}

// The closed form of a turn in place against dense sampling of the exact
// polygon distance: never above the least sample, never below it by more than
// the sampling gap (the farthest vertex moves |dtheta| rho_max / n per sample).
TEST_CASE("turn_distance: the least distance over a turn, against dense sampling",
          "[shaped_world][property]") {
  Rng rng(23);
  int touching = 0;
  int apart = 0;
  for (int round = 0; round < 300; ++round) {
    const Body body =
        uniform01(rng) < 0.5
            ? Body::box(uniform(rng, 2, 12), uniform(rng, 1, 4))
            : Body::polygon({{uniform(rng, 2, 6), 0}, {-2, uniform(rng, 1, 4)}, {-2, -uniform(rng, 1, 4)}});
    const Vec2 p(uniform(rng, 20, 40), uniform(rng, 20, 40));
    const double theta = uniform(rng, -kPi, kPi);
    const std::vector<Vec2> outline = body.outline(p, theta);
    // The reference point, or any pivot near it.
    const Vec2 pivot = round % 3 == 0 ? Vec2(p + Vec2(uniform(rng, -3, 3), uniform(rng, -3, 3))) : p;
    const double dtheta = uniform(rng, -7, 7);
    const Vec2 lo(uniform(rng, 15, 45), uniform(rng, 15, 45));
    const std::vector<Vec2> rect =
        rect_polygon(Rect{lo, lo + Vec2(uniform(rng, 0.5, 10), uniform(rng, 0.5, 10))});
    const double closed = detail::turn_distance(outline, pivot, dtheta, rect);
    const int n = 20000;
    double rho_max = 0.0;
    for (const Vec2& v : outline) rho_max = std::max(rho_max, (v - pivot).norm());
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= n; ++k) {
      const double phi = dtheta * k / n;
      std::vector<Vec2> turned;
      for (const Vec2& v : outline) {
        const Vec2 r = v - pivot;
        turned.push_back(pivot + Vec2(std::cos(phi) * r.x() - std::sin(phi) * r.y(),
                                      std::sin(phi) * r.x() + std::cos(phi) * r.y()));
      }
      least = std::min(least, convex_distance(turned, rect));
    }
    INFO("round " << round << " closed " << closed << " sampled " << least);
    CHECK(closed <= least + 1e-9);
    CHECK(closed >= least - std::abs(dtheta) * rho_max / n - 1e-9);
    (least == 0.0 ? touching : apart) += 1;
  }
  CHECK(touching > 50);
  CHECK(apart > 50);
}
