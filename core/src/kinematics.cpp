#include "cecbs/core/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cecbs {

namespace {

// sin(s x) / sin(x), for |x| < pi / 2; s at x = 0 (its limit).
double sine_ratio(double s, double x) {
  if (x == 0.0) return s;
  return std::sin(s * x) / std::sin(x);
}

// (x) / sin(x), for |x| < pi / 2; 1 at x = 0.
double inverse_sinc(double x) {
  if (x == 0.0) return 1.0;
  return x / std::sin(x);
}

double direction(const Vec2& d) {
  return std::atan2(d.y(), d.x());
}

}  // namespace

Pose arc_pose(const Pose& a, const Pose& b, double s) {
  if (s <= 0.0) return a;
  if (s >= 1.0) return b;
  const double turn = b.theta - a.theta;
  const Vec2 chord = b.p - a.p;
  // The chord from a.p to the point at s subtends the turn s * turn, so its
  // length is |chord| sin(s turn / 2) / sin(turn / 2), and it points
  // (s - 1) turn / 2 off the whole chord's direction.
  const double half = 0.5 * turn;
  const double rot = (s - 1.0) * half;
  const double c = std::cos(rot);
  const double sn = std::sin(rot);
  const Vec2 rotated(c * chord.x() - sn * chord.y(), sn * chord.x() + c * chord.y());
  return Pose{a.p + sine_ratio(s, half) * rotated, a.theta + s * turn};
}

double arc_length(const Vec2& a, const Vec2& b, double turn) {
  return (b - a).norm() * inverse_sinc(0.5 * turn);
}

double arc_bulge(const Pose& a, const Pose& b) {
  return 0.5 * (b.p - a.p).norm() * std::tan(0.25 * std::min(std::abs(b.theta - a.theta), 3.2));
}

double arc_start_direction(const Vec2& a, const Vec2& b, double turn) {
  return direction(b - a) - 0.5 * turn;
}

double arc_end_direction(const Vec2& a, const Vec2& b, double turn) {
  return direction(b - a) + 0.5 * turn;
}

ArcPiece arc_piece(const Pose& a, const Pose& b) {
  if (a.p == b.p) return {};
  const double turn = b.theta - a.theta;
  const double travel = arc_start_direction(a.p, b.p, turn);
  const double ahead = angle_between(travel, a.theta);
  const Gear gear = ahead <= 0.5 * std::numbers::pi ? Gear::Forward : Gear::Reverse;
  const double k = turn / arc_length(a.p, b.p, turn);
  return {gear, gear == Gear::Forward ? k : -k};
}

const char* to_string(Gear gear) {
  switch (gear) {
    case Gear::Forward:
      return "forward";
    case Gear::Reverse:
      return "reverse";
    case Gear::Stop:
      break;
  }
  return "stop";
}

}  // namespace cecbs
