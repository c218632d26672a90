// The broad phase over many constraints (constraint_grid.hpp): it never leaves
// out a constraint that a motion overlaps, so the validator and the wait timing
// answer exactly as with the linear scan.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../support/disk_agent.hpp"
#include "../support/moving_crowd.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/lowlevel/motion_validator.hpp"
#include "cecbs/lowlevel/wait_timing.hpp"
#include "constraint_grid.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSize = 200.0;

Map open_map() {
  Map m;
  m.bounds = {{0, 0}, {kSize, kSize}};
  return m;
}

struct Motion {
  Vec2 a;
  Vec2 b;
  double t_a;
  double t_b;
};

// A short straight motion somewhere in the square, during the crowd's walks or
// after them (when everybody is parked).
Motion random_motion(Rng& rng) {
  const Vec2 a(uniform(rng, 0.0, kSize), uniform(rng, 0.0, kSize));
  const double len = uniform(rng, 0.0, 25.0);
  const double h = uniform(rng, 0.0, 6.283185307179586);
  const double t_a = uniform(rng, 0.0, 400.0);
  return {a, a + len * Vec2(std::cos(h), std::sin(h)), t_a, t_a + len};
}

bool same_intervals(const std::vector<TimeInterval>& x, const std::vector<TimeInterval>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (x[k].lo != y[k].lo || x[k].hi != y[k].hi) return false;
  return true;
}

}  // namespace

TEST_CASE("constraint grid: a query holds every constraint the motion overlaps", "[constraint_grid]") {
  Rng rng(5);
  const std::vector<Constraint> crowd = moving_crowd(150, kSize, 10.0, rng);
  std::vector<ConstraintIndex> index;
  for (const Constraint& c : crowd) index.emplace_back(c);
  std::vector<const ConstraintIndex*> disks;
  for (const ConstraintIndex& ci : index) disks.push_back(&ci);
  const ConstraintGrid grid(disks);
  CHECK(grid.size() == 150);
  std::size_t overlapping = 0;
  std::size_t returned = 0;
  std::vector<std::uint32_t> ids;
  for (int q = 0; q < 3000; ++q) {
    const Motion m = random_motion(rng);
    grid.query(m.a.cwiseMin(m.b), m.a.cwiseMax(m.b), m.t_a, m.t_b, ids);
    CHECK(std::is_sorted(ids.begin(), ids.end()));
    CHECK(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
    returned += ids.size();
    for (std::uint32_t i = 0; i < index.size(); ++i) {
      if (!index[i].overlap(m.a, m.t_a, m.b, m.t_b)) continue;
      ++overlapping;
      INFO("motion " << q << " constraint " << i);
      CHECK(std::binary_search(ids.begin(), ids.end(), i));
    }
  }
  // The test means something: motions meet the crowd, and the grid leaves most of it out.
  CHECK(overlapping > 100);
  CHECK(returned < 3000 * 150 / 5);
}

TEST_CASE("constraint grid: the validator answers as with the linear scan", "[constraint_grid]") {
  const CollisionWorld world(open_map());
  Rng rng(11);
  std::vector<Constraint> crowd = moving_crowd(150, kSize, 10.0, rng);
  // A few finite windows too, and some constraints with bodies (checked as shapes by a box agent).
  for (std::size_t i = 0; i < crowd.size(); i += 7) {
    crowd[i].t_from = uniform(rng, 0.0, 100.0);
    crowd[i].t_to = crowd[i].t_from + uniform(rng, 0.0, 150.0);
  }
  for (const bool box : {false, true}) {
    INFO((box ? "box agent" : "disk agent"));
    Agent agent = disk_agent("a", {10, 10}, {100, 100}, 5.0);
    std::vector<Constraint> cs = crowd;
    if (box) {
      agent.body = Body::box(10.0, 4.0);
      agent.heading = HeadingMode::Fixed;
      agent.theta = 0.3;
      for (std::size_t i = 0; i < cs.size(); i += 2) cs[i].body = Body::disk(5.0);
    }
    const MotionValidator grid(world, agent, cs, 0.1, AtGoal::Park, ConstraintLookup::Grid);
    const MotionValidator linear(world, agent, cs, 0.1, AtGoal::Park, ConstraintLookup::Linear);
    REQUIRE(grid.uses_grid());
    REQUIRE_FALSE(linear.uses_grid());
    std::size_t blocked = 0;
    for (int q = 0; q < 2000; ++q) {
      const Motion m = random_motion(rng);
      const bool free_grid = grid.motion_constraint_free(m.a, m.t_a, m.b, m.t_b);
      CHECK(free_grid == linear.motion_constraint_free(m.a, m.t_a, m.b, m.t_b));
      CHECK(grid.motion_constraint_free(m.a, m.t_a, m.a, kInf) ==
            linear.motion_constraint_free(m.a, m.t_a, m.a, kInf));
      blocked += free_grid ? 0 : 1;
    }
    CHECK(blocked > 50);
    CHECK(blocked < 1950);
    for (double t = 0.0; t < 400.0; t += 13.0) CHECK(grid.arrival_valid(t) == linear.arrival_valid(t));
  }
}

TEST_CASE("constraint grid: safe intervals and departures are those of the linear scan",
          "[constraint_grid]") {
  const CollisionWorld world(open_map());
  Rng rng(23);
  const std::vector<Constraint> crowd = moving_crowd(150, kSize, 10.0, rng);
  const Agent agent = disk_agent("a", {10, 10}, {100, 100}, 5.0);
  const MotionValidator grid(world, agent, crowd, 0.1, AtGoal::Park, ConstraintLookup::Grid);
  const MotionValidator linear(world, agent, crowd, 0.1, AtGoal::Park, ConstraintLookup::Linear);
  const WaitTiming timing_grid(grid);
  const WaitTiming timing_linear(linear);
  std::size_t interrupted = 0;
  std::size_t waits = 0;
  for (int q = 0; q < 300; ++q) {
    const Motion m = random_motion(rng);
    const std::vector<TimeInterval> safe = timing_grid.safe_intervals(m.a);
    CHECK(same_intervals(safe, timing_linear.safe_intervals(m.a)));
    interrupted += safe.size() > 1 ? 1 : 0;
    const std::optional<double> y =
        timing_grid.earliest_departure({m.a, 0.0}, {m.b, 0.0}, m.t_a, kInf, 0.0, kInf);
    const std::optional<double> y_linear =
        timing_linear.earliest_departure({m.a, 0.0}, {m.b, 0.0}, m.t_a, kInf, 0.0, kInf);
    CHECK(y.has_value() == y_linear.has_value());
    if (y && y_linear) CHECK(*y == *y_linear);
    waits += y && *y > m.t_a ? 1 : 0;
  }
  CHECK(interrupted > 20);  // points the crowd passes over
  CHECK(waits >= 1);        // motions that must wait for somebody to pass
}

TEST_CASE("constraint grid: the validator picks the grid only for many constraints", "[constraint_grid]") {
  const CollisionWorld world(open_map());
  Rng rng(3);
  const Agent agent = disk_agent("a", {10, 10}, {100, 100}, 5.0);
  const std::size_t n = MotionValidator::kGridMinConstraints;
  CHECK_FALSE(MotionValidator(world, agent, moving_crowd(n - 1, kSize, 10.0, rng), 0.0).uses_grid());
  CHECK(MotionValidator(world, agent, moving_crowd(n, kSize, 10.0, rng), 0.0).uses_grid());
}
