// The low level with shaped agents (issue 6): the body's real shape and heading
// decide where it fits.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "../support/shape_scenes.hpp"
#include "../support/shape_separation.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"
#include "cecbs/smoothing/path_smoother.hpp"

#include "motion_validator.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = 3.14159265358979323846;

LowLevelResult plan_once(const CollisionWorld& world, const Agent& agent, LowLevelSettings settings,
                         std::uint64_t seed) {
  const LowLevelPlanner planner(world, settings, SmoothingSettings{});
  Rng rng(seed);
  return planner.plan(agent, {}, rng, TerminationCondition());
}

// Independent checks of a solved plan of a shaped agent: from start to goal,
// every point's body clear of every obstacle (outlines only, no FCL), and the
// heading as the mode says: Fixed -> theta everywhere; Tangent -> each chord
// points along the headings of its ends.
void check_shaped_plan(const LowLevelResult& res, const Map& map, const Agent& agent) {
  REQUIRE(res.status == Status::Solved);
  const Trajectory& tr = res.trajectory;
  REQUIRE(tr.size() >= 2);
  CHECK_FALSE(tr.check().has_value());
  CHECK(tr.front().p == agent.start);
  CHECK(tr.back().p == agent.goal);
  if (agent.heading == HeadingMode::Tangent) CHECK(res.spline.has_value());  // never the raw fallback
  int hits = 0, off_heading = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    for (const Rect& r : bounding_boxes(map.obstacles))
      hits += test::separation(agent.body, tr[k].p, tr[k].theta, r) > 0.0 ? 0 : 1;
    if (agent.heading == HeadingMode::Fixed) {
      off_heading += tr[k].theta == agent.theta ? 0 : 1;
    } else if (k > 0 && (tr[k].p - tr[k - 1].p).norm() > 1e-9) {
      const Vec2 d = tr[k].p - tr[k - 1].p;
      const double mid = 0.5 * (tr[k].theta + tr[k - 1].theta);
      const double off = std::abs(std::remainder(std::atan2(d.y(), d.x()) - mid, 2.0 * kPi));
      worst = std::max(worst, off);
    }
  }
  CHECK(hits == 0);
  CHECK(off_heading == 0);
  CHECK(worst <= 2.0 * kHeadingTurnPerChord);
}

// The gap and the box of shape_scenes.hpp, the box from (20, 20) below the
// wall to (80, 80) above it.
Map gap_map() {
  return test::gap_wall_map();
}

Agent box_agent(HeadingMode mode, double theta = 0.0) {
  return test::gap_box({20, 20}, {80, 80}, mode, theta);
}

}  // namespace

TEST_CASE("shapes: a box longer than the gap is wide gets through only by turning into it",
          "[low_level_planner][shapes]") {
  const Map map = gap_map();
  const CollisionWorld world(map);
  LowLevelSettings settings;
  settings.max_replans = 4;
  const Agent turning = box_agent(HeadingMode::Tangent);
  const LowLevelResult res = plan_once(world, turning, settings, 1);
  check_shaped_plan(res, map, turning);
  // Halfway up the gap the box points up it: only its middle is in the 10-thick
  // wall band, which leaves room for a tilt, but far less than across (0.7 rad
  // here; the test measured up to 0.53).
  // The schedule has points only where the curve turns: sample its motion.
  int in_gap = 0;
  const Trajectory& tr = res.trajectory;
  for (int i = 0; i <= 2000; ++i) {
    const double t = tr.start_time() + (tr.end_time() - tr.start_time()) * i / 2000.0;
    const Vec2 p = tr.position_at(t);
    if (p.y() < 48.0 || p.y() > 52.0) continue;
    ++in_gap;
    CHECK(std::abs(std::remainder(tr.heading_at(t) - kPi / 2.0, 2.0 * kPi)) < 0.7);
  }
  CHECK(in_gap > 0);
  CHECK(MotionValidator(world, turning, {}, settings.resolved(turning.body.bounding_radius()).margin())
            .trajectory_valid(res.trajectory));

  // Held across the gap (fixed heading 0) it cannot pass; held along it, it can.
  LowLevelSettings quick = settings;
  quick.eta_max = 1000;
  quick.eta_min = 500;
  quick.max_replans = 1;
  CHECK(plan_once(world, box_agent(HeadingMode::Fixed, 0.0), quick, 1).status == Status::Infeasible);
  const Agent upright = box_agent(HeadingMode::Fixed, kPi / 2.0);
  check_shaped_plan(plan_once(world, upright, settings, 1), map, upright);
}

TEST_CASE("shapes: a 64-gon plans within 2% of the cost of its disk", "[low_level_planner][shapes]") {
  // A few boxes between start and goal, a disk of radius 5 and the regular
  // 64-gon with the same circumscribed circle (inscribed radius 4.994).
  Map map;
  map.bounds = {{0, 0}, {200, 200}};
  map.obstacles = {{{40, 30}, {70, 120}}, {{100, 80}, {130, 180}}, {{150, 20}, {170, 90}}};
  const CollisionWorld world(map);
  Agent disk{.name = "d", .start = {15, 15}, .goal = {185, 185}, .body = Body::disk(5.0), .speed = 1.0};
  std::vector<Vec2> ring;
  for (int k = 0; k < 64; ++k)
    ring.emplace_back(5.0 * std::cos(2.0 * kPi * k / 64), 5.0 * std::sin(2.0 * kPi * k / 64));
  Agent gon = disk;
  gon.name = "g";
  gon.body = Body::polygon(ring);
  double disk_sum = 0.0, gon_sum = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const LowLevelResult d = plan_once(world, disk, LowLevelSettings{}, seed);
    const LowLevelResult g = plan_once(world, gon, LowLevelSettings{}, seed);
    REQUIRE(d.status == Status::Solved);
    check_shaped_plan(g, map, gon);
    INFO("seed " << seed << ": disk " << d.length << ", 64-gon " << g.length);
    CHECK(std::abs(g.length - d.length) <= 0.02 * d.length);
    disk_sum += d.length;
    gon_sum += g.length;
  }
  CHECK(std::abs(gon_sum - disk_sum) <= 0.02 * disk_sum);
}
