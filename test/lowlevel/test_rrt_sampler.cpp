#include <catch2/catch.hpp>

#include <string>

#include "cecbs/collision/collision_world.hpp"
#include "motion_validator.hpp"
#include "rrt_sampler.hpp"

using namespace cecbs;
using namespace cecbs::rrt_detail;

namespace {

constexpr double kMargin = 1e-6;

Agent make_agent(const Vec2& start, const Vec2& goal) {
  return Agent{.name = "a", .start = start, .goal = goal, .body = Body::disk(5.0), .speed = 1.0};
}

// (0, 0) - (100, 60) with one box (40, 20) - (60, 40):
//
//   +---------------------+ (100, 60)
//   |        +---+        |
//   |        |box|        |
//   |        +---+        |
//   +---------------------+
// (0, 0)
Map boxed_map() {
  Map m;
  m.bounds = {{0, 0}, {100, 60}};
  m.obstacles.push_back({{40, 20}, {60, 40}});
  return m;
}

}  // namespace

TEST_CASE("steer_towards returns the target within one step, else the point one step towards it") {
  // (0, 0) to (3, 4) is 5 long.
  CHECK(steer_towards({0, 0}, {3, 4}, 5.0) == Vec2(3, 4));
  CHECK(steer_towards({0, 0}, {3, 4}, 10.0) == Vec2(3, 4));
  const Vec2 p = steer_towards({0, 0}, {3, 4}, 2.5);
  CHECK(p.x() == Approx(1.5));
  CHECK(p.y() == Approx(2.0));
}

TEST_CASE("the sample region is the bounds shrunk by the disk's radius, and every sample lies in it") {
  const CollisionWorld world(boxed_map());
  const MotionValidator mv(world, make_agent({10, 10}, {90, 50}), {}, kMargin);
  const Rect region = sample_region(mv);
  CHECK(region.min.x() == Approx(5.0));
  CHECK(region.min.y() == Approx(5.0));
  CHECK(region.max.x() == Approx(95.0));
  CHECK(region.max.y() == Approx(55.0));

  LowLevelSettings settings;
  settings.goal_bias = 0.1;
  const Sampler sampler(mv, settings, nullptr, 1.0);
  CHECK(sampler.guide() == nullptr);
  Rng rng(7);
  for (int k = 0; k < 1000; ++k) {
    const Vec2 p = sampler(rng);
    CHECK(region.min.x() <= p.x());
    CHECK(p.x() <= region.max.x());
    CHECK(region.min.y() <= p.y());
    CHECK(p.y() <= region.max.y());
  }
}

TEST_CASE("a goal bias of 1 draws the goal every time") {
  const CollisionWorld world(boxed_map());
  const MotionValidator mv(world, make_agent({10, 10}, {90, 50}), {}, kMargin);
  LowLevelSettings settings;
  settings.goal_bias = 1.0;
  const Sampler sampler(mv, settings, nullptr, 1.0);
  Rng rng(7);
  for (int k = 0; k < 10; ++k) CHECK(sampler(rng) == Vec2(90, 50));
}

TEST_CASE("unplannable says why no tree can grow, and nothing when one can") {
  const CollisionWorld world(boxed_map());
  const MotionValidator clear(world, make_agent({10, 10}, {90, 50}), {}, kMargin);
  CHECK(unplannable(clear, sample_region(clear)) == nullptr);

  // The goal (50, 30) is inside the box.
  const MotionValidator blocked(world, make_agent({10, 10}, {50, 30}), {}, kMargin);
  REQUIRE(unplannable(blocked, sample_region(blocked)) != nullptr);
  CHECK(std::string(unplannable(blocked, sample_region(blocked))) ==
        "start or goal is not clear of obstacles and bounds");

  // A region turned inside out: the bounds are narrower than the body.
  const Rect inside_out{{5, 5}, {3, 3}};
  REQUIRE(unplannable(clear, inside_out) != nullptr);
  CHECK(std::string(unplannable(clear, inside_out)) == "the bounds are too small for the body");
}
