#pragma once
// Many constraints at once, for the broad-phase tests and benchmarks: agent 0
// must keep clear of `count` others that each drive a random walk (steps of
// one length unit at speed 1, as dense as a low-level trajectory) across a
// `size` x `size` square and then stay parked for ever, as the earlier agents
// of a prioritized plan do.

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs::test {

inline std::vector<Constraint> moving_crowd(std::size_t count, double size, double radius, Rng& rng,
                                            std::size_t steps = 300) {
  std::vector<Constraint> out;
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<TimedPoint> pts;
    Vec2 p(uniform(rng, 0.0, size), uniform(rng, 0.0, size));
    double heading = uniform(rng, 0.0, 6.283185307179586);
    for (std::size_t k = 0; k <= steps; ++k) {
      pts.push_back({p, static_cast<double>(k), 0.0});
      heading += uniform(rng, -0.3, 0.3);
      const Vec2 next = p + Vec2(std::cos(heading), std::sin(heading));
      if (next.x() < 0.0 || next.y() < 0.0 || next.x() > size || next.y() > size)
        heading += 3.14159;  // turn back at the border
      else
        p = next;
    }
    Constraint c;
    c.agent = 0;
    c.other = static_cast<int>(i) + 1;
    c.path = Trajectory(std::move(pts));
    c.t_from = 0.0;
    c.t_to = std::numeric_limits<double>::infinity();
    c.radius = radius;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace cecbs::test
