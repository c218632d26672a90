#pragma once
// The minimum-angle rule of CE-CBS and its repair (Janovska & Surynek, section
// "Path validation"): every interior angle between consecutive raw path
// segments, theta = acos(v.w / (|v||w|)) with 180 = straight on
// (core/geometry.hpp interior_angle_deg), must be at least alpha. A vertex
// whose angle is below alpha is repaired as the paper does:
//   (1) it is removed when the segment between its neighbours is valid;
//   (2) otherwise it is moved along the perpendicular from it to the line
//       through its neighbours, towards that line: as far as needed for its
//       angle to reach alpha (bisection on the move distance against the angle,
//       which grows monotonically along the perpendicular), then as far along as
//       stays valid: the first of the needed move and three further steps
//       towards the foot that passes the exact validation of both new segments
//       with their times and of the rest of the path with its new times
//       (path_shortcut.hpp retimed_tail_valid);
//   (3) otherwise the repair fails and the caller replans (RRT* with a smaller
//       node budget, low_level_planner.hpp).
// A move changes the angles at the two neighbours; they are repaired in turn by
// the same loop, which scans the path from the start again after each change.
//
// When the foot of the perpendicular lies outside the segment between the
// neighbours (the triangle is obtuse at a neighbour), moving onto that line
// would make the angle 0, not 180; the vertex is then moved towards the
// midpoint of that segment instead, where the angle is 180.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/termination.hpp"

#include "motion_validator.hpp"

namespace cecbs {

struct AngleRepairResult {
  bool ok = false;          // every interior angle of `path` is >= alpha
  std::vector<Vec2> path;   // the repaired path (valid whenever the input was), or the last attempt
  std::size_t removed = 0;  // vertices removed by rule (1)
  std::size_t moved = 0;    // vertices moved by rule (2)
  std::optional<std::size_t> failed_vertex;  // the vertex neither rule could repair, if any
};

// True if every interior angle of `path` is at least `min_angle_deg`.
bool satisfies_min_angle(const std::vector<Vec2>& path, double min_angle_deg);

// Repairs the path as above. `path` must be valid under `validator`
// (MotionValidator::polyline_valid); the result path is valid too. `accept`,
// when given, must also hold for the whole path after each change (e.g. "it
// can still be timed with waits", which no segment check tells). Gives up
// (ok = false) after 8 n + 32 changes for an n-vertex path (moves that keep
// breaking each other's neighbours), or when `stop` fires. Throws
// std::invalid_argument unless 0 <= min_angle_deg < 180.
using PathCheck = std::function<bool(const std::vector<Vec2>&)>;
AngleRepairResult repair_angles(const std::vector<Vec2>& path, double min_angle_deg,
                                const MotionValidator& validator, const TerminationCondition& stop,
                                const PathCheck& accept = nullptr);

// The position of vertex b moved a fraction `lambda` in [0, 1] of the way from b
// to its target (the foot of the perpendicular onto line a-c, or the midpoint of
// [a, c] when the foot lies outside it), as described above.
Vec2 moved_vertex(const Vec2& a, const Vec2& b, const Vec2& c, double lambda);

}  // namespace cecbs
