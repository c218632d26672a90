#pragma once
// How an agent may move, and the motion of a car between two poses.
//
// Holonomic (the default): the reference point moves in any direction, and the
// heading follows the body's heading rule (agent.hpp). Car: the reference point
// moves at the agent's speed, or stands still, along a path whose curvature is
// at most 1 / turning_radius, and the body's heading is the path's tangent
// (forward) or its opposite (reverse, allowed only with `reverse`); the
// direction of travel changes only where the car stands (a cusp). Any body
// shape can be a car.
//
// A car's schedule (trajectory.hpp, Segments::Arcs) moves between two poses a
// and b along one piece of constant curvature: the circular arc from a.p to
// b.p along which the direction of travel turns by b.theta - a.theta (a
// straight segment when that is 0), traversed at constant speed, the heading
// turning linearly with it. The arc through both ends is fixed by the ends and
// the turn alone, so a schedule carries it exactly; whether the arc is tangent
// to the headings at its ends (a car's motion, not a sideways step) is the
// validator's check, by arc_start_direction and arc_end_direction.

#include "cecbs/core/geometry.hpp"

namespace cecbs {

struct Kinematics {
  enum class Kind { Holonomic, Car };
  Kind kind = Kind::Holonomic;
  double turning_radius = 0.0;  // Car: > 0 [length units]
  bool reverse = false;         // Car: it may also drive backwards

  bool is_car() const { return kind == Kind::Car; }
  static Kinematics car(double turning_radius, bool reverse) { return {Kind::Car, turning_radius, reverse}; }
  friend bool operator==(const Kinematics&, const Kinematics&) = default;
};

// The pose at s in [0, 1] of the arc motion from a to b described above
// (|b.theta - a.theta| < pi). Exactly a.p at s = 0 and b.p at s = 1.
Pose arc_pose(const Pose& a, const Pose& b, double s);

// Length of the arc from a to b along which the direction turns by `turn`
// (|turn| < pi): the chord length times (turn / 2) / sin(turn / 2).
double arc_length(const Vec2& a, const Vec2& b, double turn);

// How far the arc from a to b strays from its chord at most, at its middle:
// chord / 2 * tan(|turn| / 4) (the turn taken below 3.2, so near pi it stays
// finite and above the true bulge of a turn < pi).
double arc_bulge(const Pose& a, const Pose& b);

// The direction of travel [rad] at the start and at the end of that arc: the
// chord's direction minus, and plus, turn / 2. For a car, the start direction
// equals a.theta driving forward and a.theta + pi in reverse (modulo 2 pi), and
// the end direction then equals b.theta (or b.theta + pi) by construction.
double arc_start_direction(const Vec2& a, const Vec2& b, double turn);
double arc_end_direction(const Vec2& a, const Vec2& b, double turn);

// How a car's schedule segment from a to b is driven, as its file states it:
// standing (the same position; a turn in place is no car's motion, the
// validator says so), forward (the direction of travel nearer the heading than
// its opposite) or in reverse; and its signed curvature, the heading's turn
// per unit of signed distance (negative in reverse; 0 for Stop).
enum class Gear { Stop, Forward, Reverse };
struct ArcPiece {
  Gear gear = Gear::Stop;
  double curvature = 0.0;
};
ArcPiece arc_piece(const Pose& a, const Pose& b);
const char* to_string(Gear gear);

}  // namespace cecbs
