#pragma once
// A constraint on agent 0 built in code: keep clear of agent 1's disk of
// `radius` moving along `pts` over [t_from, t_to].

#include <utility>
#include <vector>

#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs::test {

inline Constraint moving_disk(std::vector<TimedPoint> pts, double t_from, double t_to, double radius) {
  Constraint c;
  c.agent = 0;
  c.other = 1;
  c.path = Trajectory(std::move(pts));
  c.t_from = t_from;
  c.t_to = t_to;
  c.radius = radius;
  return c;
}

}  // namespace cecbs::test
