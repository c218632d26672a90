#pragma once
// Private to cecbs_collision: conservative advancement over s in [0, 1] with a
// proven Lipschitz bound (shaped_motion.hpp has the contract and the proof).

#include <algorithm>
#include <cmath>
#include <optional>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/kinematics.hpp"

namespace cecbs::detail {

// How far the turn from a to b moves any point of `body` about its reference
// point (none of a disk).
inline double turning_bound(const Body& body, const Pose& a, const Pose& b) {
  return body.is_disk() ? 0.0 : std::abs(b.theta - a.theta) * body.bounding_radius();
}

// How far any point of `body` can move per unit of s on the motion a -> b.
inline double motion_bound(const Body& body, const Pose& a, const Pose& b) {
  return (b.p - a.p).norm() + turning_bound(body, a, b);
}

// The same along a car's arc a -> b (kinematics.hpp): its length, not its chord's.
inline double arc_motion_bound(const Body& body, const Pose& a, const Pose& b) {
  return arc_length(a.p, b.p, b.theta - a.theta) + turning_bound(body, a, b);
}

// The first s in [0, 1] at which distance(s) <= contact, stepping from s by
// (distance(s) - keep) / lipschitz, or nullopt: then distance >= keep on all
// of [0, 1]. Requires 0 <= keep < contact. After max_steps steps the current
// s is returned (contact assumed: the safe answer).
template <class Distance>
std::optional<double> advance(const Distance& distance, double lipschitz, double keep, double contact,
                              int max_steps = kShapedMaxSteps) {
  double s = 0.0;
  for (int step = 0; step < max_steps; ++step) {
    const double d = distance(s);
    if (!(d > contact)) return s;  // NaN counts as contact
    if (s >= 1.0 || lipschitz <= 0.0) return std::nullopt;
    s = std::min(1.0, s + (d - keep) / lipschitz);
  }
  return s;
}

}  // namespace cecbs::detail
