#pragma once
// Distance from a point to a trajectory's polyline, for the tests of thinned schedules.

#include <algorithm>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs::test {

// Distance from p to the nearest segment of tr's polyline (its one point if it has one).
inline double distance_to(const Trajectory& tr, const Vec2& p) {
  double best = (p - tr.front().p).norm();
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    best = std::min(best, point_segment_distance(p, tr[k].p, tr[k + 1].p));
  return best;
}

}  // namespace cecbs::test
