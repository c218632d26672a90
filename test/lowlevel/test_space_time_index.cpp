// The space-time index (space_time_index.hpp): it never leaves out an owner
// that comes near a motion, also after removals, so the validator and the wait
// timing answer exactly as with the linear scan.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../support/disk_agent.hpp"
#include "../support/moving_crowd.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "motion_validator.hpp"
#include "space_time_index.hpp"
#include "wait_timing.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSize = 200.0;

// Every owner whose disk really comes near a motion, instant or parked body
// is among those the index returns (exact ConstraintPath checks as brute force).
void check_complete(const SpaceTimeIndex& index, const std::vector<Constraint>& crowd,
                    const std::vector<bool>& in, double grow, Rng& rng, std::size_t& overlapping,
                    std::size_t& returned) {
  std::vector<std::uint32_t> ids;
  for (int q = 0; q < 1500; ++q) {
    CrowdMotion m = random_motion(rng, kSize);
    if (q % 5 == 1) m.b = m.a, m.t_b = m.t_a;   // an instant
    if (q % 5 == 2) m.b = m.a, m.t_b = kInf;    // parked for ever
    if (q % 5 == 3) m.t_a = m.t_b = 350.0 + q;  // after every walk
    ids.clear();
    index.owners_near(m.a.cwiseMin(m.b), m.a.cwiseMax(m.b), grow, m.t_a, m.t_b, 3, ids);
    std::vector<std::uint32_t> sorted = ids;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());  // each once
    CHECK_FALSE(std::binary_search(sorted.begin(), sorted.end(), 3u));        // never `except`
    returned += ids.size();
    for (std::uint32_t i = 0; i < crowd.size(); ++i) {
      const bool removed = !in[i];
      if (removed) CHECK_FALSE(std::binary_search(sorted.begin(), sorted.end(), i));
      if (removed || i == 3) continue;
      const ConstraintPath path(crowd[i].path, crowd[i].t_from, crowd[i].t_to);
      if (!path.overlap(m.a, m.t_a, m.b, m.t_b, crowd[i].radius + grow)) continue;
      ++overlapping;
      INFO("motion " << q << " owner " << i);
      CHECK(std::binary_search(sorted.begin(), sorted.end(), i));
    }
  }
}

}  // namespace

TEST_CASE("space-time index: a query holds every owner that comes near, also after removals",
          "[space_time_index]") {
  Rng rng(5);
  std::vector<Constraint> crowd = moving_crowd(150, kSize, 4.0, rng);
  // Finite windows, windows that start late, and a few owners that only wait.
  for (std::size_t i = 0; i < crowd.size(); i += 7) {
    crowd[i].t_from = uniform(rng, 0.0, 100.0);
    crowd[i].t_to = crowd[i].t_from + uniform(rng, 0.0, 150.0);
  }
  for (std::size_t i = 2; i < crowd.size(); i += 11) crowd[i].path = Trajectory({crowd[i].path.points()[40]});
  SpaceTimeIndex index(Rect{{0, 0}, {kSize, kSize}}, 8.0, 8.0);
  std::vector<bool> in(crowd.size(), true);
  for (std::uint32_t i = 0; i < crowd.size(); ++i)
    index.insert(i, crowd[i].path.points(), crowd[i].t_from, crowd[i].t_to, crowd[i].radius);
  CHECK_THROWS_WITH(index.insert(0, crowd[0].path.points(), 0.0, 1.0, 1.0),
                    "SpaceTimeIndex::insert: owner 0 is already in the index");
  std::size_t overlapping = 0;
  std::size_t returned = 0;
  check_complete(index, crowd, in, 6.0, rng, overlapping, returned);
  // Random removals and re-insertions (with another window) touch only their owners.
  for (int round = 0; round < 3; ++round) {
    for (std::uint32_t i = 0; i < crowd.size(); ++i) {
      if (uniform(rng, 0.0, 1.0) < 0.3) {
        index.remove(i);
        in[i] = false;
      } else if (!in[i]) {
        crowd[i].t_from = uniform(rng, 0.0, 50.0);
        index.insert(i, crowd[i].path.points(), crowd[i].t_from, crowd[i].t_to, crowd[i].radius);
        in[i] = true;
      }
      CHECK(index.contains(i) == in[i]);
    }
    check_complete(index, crowd, in, 6.0, rng, overlapping, returned);
  }
  // The test means something: motions meet the crowd, and the index leaves most of it out.
  CHECK(overlapping > 300);
  CHECK(returned < 4 * 1500 * 150 / 10);
}

TEST_CASE("space-time index: the validator answers as with the linear scan", "[space_time_index]") {
  const CollisionWorld world(crowd_map(kSize));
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
      const CrowdMotion m = random_motion(rng, kSize);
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

TEST_CASE("space-time index: safe intervals and departures are those of the linear scan",
          "[space_time_index]") {
  const CollisionWorld world(crowd_map(kSize));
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
    const CrowdMotion m = random_motion(rng, kSize);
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

TEST_CASE("space-time index: the validator picks the grid only for many constraints", "[space_time_index]") {
  const CollisionWorld world(crowd_map(kSize));
  Rng rng(3);
  const Agent agent = disk_agent("a", {10, 10}, {100, 100}, 5.0);
  const std::size_t n = MotionValidator::kGridMinConstraints;
  CHECK_FALSE(MotionValidator(world, agent, moving_crowd(n - 1, kSize, 10.0, rng), 0.0).uses_grid());
  CHECK(MotionValidator(world, agent, moving_crowd(n, kSize, 10.0, rng), 0.0).uses_grid());
}
