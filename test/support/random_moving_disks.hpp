#pragma once
// Shared by the low-level benchmarks: their scenes (one agent among 20 random
// rectangles on core's generator's map) and random moving disks as constraints.

#include <vector>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs::test {

// One agent among 20 random rectangles, with room for a 16 x 8 box's bounding circle.
inline GeneratorSettings one_agent_scene() {
  GeneratorSettings gen;
  gen.obstacles = 20;
  gen.agents = 1;
  gen.radius_min = gen.radius_max = 9.0;
  return gen;
}

// N moving disks of radius 5 on agent 0: straight drives between random free
// points of the world, over random windows in [0, 600] that end before
// t = 800, none overlapping the agent's start at t = 0 (as a disk of its
// covering radius). With `shaped` each carries its body (the shaped check).
inline std::vector<Constraint> moving_disks(int n, const Agent& agent, const CollisionWorld& world, Rng& rng,
                                            bool shaped) {
  std::vector<Constraint> out;
  const Rect& b = world.map().bounds;
  const Body other = Body::disk(5.0);
  while (static_cast<int>(out.size()) < n) {
    const Vec2 p0(uniform(rng, b.min.x() + 5, b.max.x() - 5), uniform(rng, b.min.y() + 5, b.max.y() - 5));
    const Vec2 p1(uniform(rng, b.min.x() + 5, b.max.x() - 5), uniform(rng, b.min.y() + 5, b.max.y() - 5));
    if (!world.point_clear(other, p0) || !world.point_clear(other, p1)) continue;
    const double t0 = uniform(rng, 0.0, 600.0);
    const double t1 = t0 + (p1 - p0).norm();
    if (t1 > 800.0) continue;
    Constraint c;
    c.agent = 0;
    c.other = static_cast<int>(out.size()) + 1;
    c.path = Trajectory({{p0, t0}, {p1, t1}});
    c.t_from = t0;
    c.t_to = t1;
    c.radius = agent.radius() + 5.0;
    if (shaped) c.body = other;
    if (constraint_overlap(c, agent.start, 0.0, agent.start, 0.0)) continue;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace cecbs::test
