#pragma once
// The shortest curves of a car (kinematics.hpp) in the open plane: Dubins
// curves when it drives forward only, Reeds-Shepp curves when it may reverse,
// for a given turning radius. They come from OMPL's Dubins and Reeds-Shepp
// state spaces (well tested, after Shkel & Lumelsky 2001 and Reeds & Shepp
// 1990), read out as pieces of constant curvature. Obstacles and other agents
// are not considered: these are a car's steering curves and the distance the
// lower bound may use.
//
// Conventions: a pose's theta is the body's heading; a piece driven in reverse
// moves the reference point backwards along it. Along a piece the heading
// changes at the signed rate `curvature` per unit of signed distance (negative
// while reversing), so a left turn (curvature > 0) driven backwards turns the
// heading clockwise.

#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/trajectory.hpp"

namespace cecbs {

struct CurvePiece {
  double length = 0.0;     // >= 0 [length units]
  double curvature = 0.0;  // signed [1 / length units]; 0: a straight piece
  bool reverse = false;    // driven backwards
};

struct CarCurve {
  Pose start;
  std::vector<CurvePiece> pieces;

  double length() const;
  // The pose after driving s along the curve, s clamped to [0, length()].
  Pose at(double s) const;
  Pose end() const { return at(length()); }
  bool reverses() const;
};

// The pose after driving `piece` from `from`.
Pose drive(const Pose& from, const CurvePiece& piece, double distance);

// The shortest curve from `from` to `to` whose curvature is at most
// 1 / turning_radius: Dubins (forward only) or Reeds-Shepp (with reverse).
// Pieces of zero length are dropped. Requires turning_radius > 0 and finite
// poses (std::invalid_argument otherwise).
CarCurve shortest_car_curve(const Pose& from, const Pose& to, double turning_radius, bool reverse);

// Its length alone.
double car_distance(const Pose& from, const Pose& to, double turning_radius, bool reverse);

// The curve as a car's schedule (Trajectory::Segments::Arcs) driven at `speed`
// from time t0: one point per piece end, pieces that turn by pi / 2 or more
// split into equal parts (a schedule's segment turns by less than pi), each
// point's theta the heading there, unwrapped from curve.start.theta.
Trajectory car_trajectory(const CarCurve& curve, double speed, double t0 = 0.0);

}  // namespace cecbs
