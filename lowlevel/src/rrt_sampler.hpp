#pragma once
// Private to rrt_star*.cpp: what both RRT* searches (no waits, and safe
// intervals) sample and steer with.

#include "cecbs/core/random.hpp"
#include "cecbs/lowlevel/guide.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"

#include "motion_validator.hpp"

namespace cecbs::rrt_detail {

// The region where the reference point is sampled: the bounds shrunk by the
// inflated body's radius (its inscribed radius for a body with a heading, which
// may reach that close to the bounds when aligned with them; the point and edge
// checks decide the rest).
Rect sample_region(const MotionValidator& validator);
// Where both searches draw their samples, and the guide they seed the tree
// with. One draw decides: the goal with probability goal_bias, a point of the
// guide's tube with probability guide_bias (only when there is a guide), else a
// uniform point of the region (x before y, so the sequence is fixed). A tube
// point is a uniform point of the guide by arc length, moved by a uniform
// offset in the disk of half-width kTubeRadii x covering radius x tube, clamped
// into the region.
class Sampler {
 public:
  Sampler(const MotionValidator& validator, const LowLevelSettings& settings, const Guide* guide,
          double tube);
  Vec2 operator()(Rng& rng) const;
  const Rect& region() const { return region_; }
  // The guide to seed the tree with, or null.
  const Guide* guide() const { return guide_; }

 private:
  Rect region_;
  Vec2 goal_;
  double goal_bias_;
  double guide_bias_;
  const Guide* guide_;
  double half_width_;
};
// Why no tree can grow for the validator's agent (the bounds are too small for
// the body, or its start or goal is not clear), or nullptr; logged at Debug by
// the caller with its name.
const char* unplannable(const MotionValidator& validator, const Rect& region);
// `to`, or the point at distance `step` from `from` towards it.
Vec2 steer_towards(const Vec2& from, const Vec2& to, double step);

}  // namespace cecbs::rrt_detail
