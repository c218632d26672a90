#include "cecbs/free_space/car_curve.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

namespace cecbs {

namespace ob = ompl::base;

double CarCurve::length() const {
  double s = 0.0;
  for (const CurvePiece& piece : pieces) s += piece.length;
  return s;
}

Pose drive(const Pose& from, const CurvePiece& piece, double distance) {
  const double sigma = piece.reverse ? -distance : distance;
  const double k = piece.curvature;
  if (k == 0.0) return {from.p + sigma * Vec2(std::cos(from.theta), std::sin(from.theta)), from.theta};
  const double theta = from.theta + k * sigma;
  return {from.p + Vec2((std::sin(theta) - std::sin(from.theta)) / k,
                        (std::cos(from.theta) - std::cos(theta)) / k),
          theta};
}

Pose CarCurve::at(double s) const {
  Pose q = start;
  for (const CurvePiece& piece : pieces) {
    if (s <= 0.0) break;
    const double d = std::min(s, piece.length);
    q = drive(q, piece, d);
    s -= d;
  }
  return q;
}

bool CarCurve::reverses() const {
  for (const CurvePiece& piece : pieces)
    if (piece.reverse) return true;
  return false;
}

namespace {

void require(const Pose& from, const Pose& to, double turning_radius) {
  if (turning_radius > 0.0 && std::isfinite(turning_radius) && from.p.allFinite() && to.p.allFinite() &&
      std::isfinite(from.theta) && std::isfinite(to.theta))
    return;
  std::ostringstream msg;
  msg << "shortest_car_curve: need finite poses and a turning radius > 0 (got " << turning_radius << ")";
  throw std::invalid_argument(msg.str());
}

template <class Space>
ob::ScopedState<ob::SE2StateSpace> state(const std::shared_ptr<Space>& space, const Pose& q) {
  ob::ScopedState<ob::SE2StateSpace> s(space);
  s->setXY(q.p.x(), q.p.y());
  s->setYaw(q.theta);
  return s;
}

void add(CarCurve& curve, double length, double curvature, bool reverse) {
  if (length > 0.0) curve.pieces.push_back({length, curvature, reverse});
}

}  // namespace

CarCurve shortest_car_curve(const Pose& from, const Pose& to, double turning_radius, bool reverse) {
  require(from, to, turning_radius);
  CarCurve curve{from, {}};
  const double rho = turning_radius;
  // OMPL's path lengths are in units of the turning radius.
  if (!reverse) {
    const auto space = std::make_shared<ob::DubinsStateSpace>(rho);
    const auto path = space->dubins(state(space, from).get(), state(space, to).get());
    for (int i = 0; i < 3; ++i) {
      const double k = path.type_[i] == ob::DubinsStateSpace::DUBINS_LEFT    ? 1.0 / rho
                       : path.type_[i] == ob::DubinsStateSpace::DUBINS_RIGHT ? -1.0 / rho
                                                                             : 0.0;
      add(curve, path.length_[i] * rho, k, false);
    }
    return curve;
  }
  const auto space = std::make_shared<ob::ReedsSheppStateSpace>(rho);
  const auto path = space->reedsShepp(state(space, from).get(), state(space, to).get());
  for (int i = 0; i < 5; ++i) {
    if (path.type_[i] == ob::ReedsSheppStateSpace::RS_NOP) break;
    const double k = path.type_[i] == ob::ReedsSheppStateSpace::RS_LEFT    ? 1.0 / rho
                     : path.type_[i] == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / rho
                                                                           : 0.0;
    add(curve, std::abs(path.length_[i]) * rho, k, path.length_[i] < 0.0);
  }
  return curve;
}

double car_distance(const Pose& from, const Pose& to, double turning_radius, bool reverse) {
  return shortest_car_curve(from, to, turning_radius, reverse).length();
}

Trajectory car_trajectory(const CarCurve& curve, double speed, double t0) {
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("car_trajectory: speed must be > 0");
  std::vector<TimedPoint> points{{curve.start.p, t0, curve.start.theta}};
  Pose q = curve.start;
  double t = t0;
  for (const CurvePiece& piece : curve.pieces) {
    const double turn = std::abs(piece.curvature) * piece.length;
    const int parts = std::max(1, static_cast<int>(std::ceil(turn / (0.5 * std::numbers::pi) - 1e-12)));
    for (int k = 1; k <= parts; ++k) {
      // Each part from the piece's start, so that rounding does not add up along it.
      const Pose next = drive(q, piece, piece.length * k / parts);
      const double end_t = t + piece.length * k / parts / speed;
      points.push_back({next.p, end_t, next.theta});
    }
    q = drive(q, piece, piece.length);
    t += piece.length / speed;
  }
  return Trajectory(std::move(points), Trajectory::Segments::Arcs);
}

}  // namespace cecbs
