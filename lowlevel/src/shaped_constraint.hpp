#pragma once
// A constraint whose forbidden region is the other agent's moving body
// (constraint.hpp, is_shaped): the constrained agent's body, moving linearly in
// position and heading from pose a (at t_a) to pose b (at t_b), must not touch
// the other's body moving along the constraint's path with its headings during
// [t_from, t_to] (before the path's first time the other body stands at its
// first pose, after its last time at its last pose).
//
// Between the merged breakpoints of the motion and of the path both bodies move
// linearly in position and heading, so each piece is one first_contact call
// (collision/, exact in closed form for two disks, FCL's continuous collision
// otherwise, with its stated tolerance: "touch" means within it). Two cheaper
// rejects come first, both with the bounding circles (Body::bounding_radius(),
// radius r_self + r_other plus a relative slack of kBoundingSlack so that a
// contact exactly at the circles' distance is never rejected): the whole motion
// against the prepared window (ConstraintIndex), then each piece in closed form
// (linear_overlap). Bodies whose bounding circles stay apart cannot touch.

#include <memory>
#include <vector>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

class ShapedConstraintIndex {
 public:
  static constexpr double kBoundingSlack = 1e-6;

  // `self` is the constrained agent's body as checked (the validator's, with
  // its margin); c.body must be set. Throws std::invalid_argument as
  // ConstraintIndex does, and when c.body is not set.
  ShapedConstraintIndex(const Constraint& c, const Body& self);
  // The same for the body `other` moving along a prepared path (not null).
  ShapedConstraintIndex(std::shared_ptr<const ConstraintPath> path, const Body& other, const Body& self);

  double t_from() const { return bounding_.t_from(); }
  double t_to() const { return bounding_.t_to(); }
  // The bounding circle's positions over the window (see ConstraintIndex).
  const ConstraintIndex::Box& window_box() const { return bounding_.window_box(); }
  // The disk of both bounding circles (with slack) moving with the other body:
  // it contains every pose at which the two bodies could touch.
  const ConstraintIndex& bounding() const { return bounding_; }

  // True if the motion touches the other body within the window. t_b may be
  // +infinity only with a == b (a parked body). A motion of zero duration is
  // checked at both of its poses. Throws std::invalid_argument as
  // ConstraintIndex::violated does.
  bool violated(const Pose& a, double t_a, const Pose& b, double t_b) const;

 private:
  // Whether the bodies touch on [s0, s1] (s0 < s1, both finite, or s0 == s1:
  // the static check at s0), the agent moving linearly from pose i0 to i1.
  bool piece_touches(const Pose& i0, const Pose& i1, double s0, double s1) const;
  // The other body's pose at time t (wait before the path, park after it).
  Pose other_at(double t) const;

  ConstraintIndex bounding_;
  Body self_;
  Body other_;
  double r_reject_;
};

}  // namespace cecbs
