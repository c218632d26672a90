#include "conflict_constraint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cecbs {

Trajectory trajectory_piece(const Trajectory& trajectory, double t_from, double t_to) {
  if (trajectory.empty()) throw std::invalid_argument("trajectory_piece: empty trajectory");
  if (std::isnan(t_from) || std::isnan(t_to) || t_from > t_to) {
    std::ostringstream msg;
    msg << "trajectory_piece: bad window [" << t_from << ", " << t_to << "]";
    throw std::invalid_argument(msg.str());
  }
  const double lo = std::max(t_from, trajectory.start_time());
  const double hi = std::min(t_to, trajectory.end_time());
  if (lo >= hi) {
    // The window lies before the start, after the arrival, or is one instant:
    // the body stands at one point throughout it.
    const double at = std::clamp(t_from, trajectory.start_time(), trajectory.end_time());
    return Trajectory(
        {{trajectory.position_at(at), std::max(t_from, trajectory.start_time()), trajectory.heading_at(at)}},
        trajectory.segments());
  }
  return between(trajectory, lo, hi);
}

Constraint constraint_for(int agent, double r_agent, int other, double r_other, const Trajectory& other_traj,
                          double t_enter, double t_exit, double unsafe_margin, AtGoal at_goal) {
  if (!(unsafe_margin >= 0.0)) {
    std::ostringstream msg;
    msg << "constraint_for: unsafe margin must be >= 0 (got " << unsafe_margin << ")";
    throw std::invalid_argument(msg.str());
  }
  if (std::isnan(t_enter) || std::isnan(t_exit) || t_exit < t_enter) {
    std::ostringstream msg;
    msg << "constraint_for: bad conflict interval [" << t_enter << ", " << t_exit << "]";
    throw std::invalid_argument(msg.str());
  }
  if (other_traj.empty()) throw std::invalid_argument("constraint_for: empty trajectory of the other agent");
  const double arrival = other_traj.end_time();
  Constraint c;
  c.agent = agent;
  c.other = other;
  c.radius = r_agent + r_other;
  c.t_from = std::max(0.0, t_enter - unsafe_margin);
  c.t_to = t_exit + unsafe_margin;
  if (at_goal == AtGoal::Park && c.t_to >= arrival) {
    c.t_to = std::numeric_limits<double>::infinity();
  } else if (at_goal == AtGoal::Vanish) {
    c.t_to = std::min(c.t_to, arrival);
    c.t_from = std::min(c.t_from, c.t_to);
  }
  c.path = trajectory_piece(other_traj, c.t_from, c.t_to);
  return c;
}

Constraint constraint_for(int agent, const Body& body_agent, int other, const Body& body_other,
                          const Trajectory& other_traj, double t_enter, double t_exit, double unsafe_margin,
                          AtGoal at_goal) {
  Constraint c = constraint_for(agent, body_agent.bounding_radius(), other, body_other.bounding_radius(),
                                other_traj, t_enter, t_exit, unsafe_margin, at_goal);
  c.body = body_other;
  return c;
}

Constraint trajectory_constraint(int agent, const Body& body_agent, int other, const Body& body_other,
                                 const Trajectory& other_traj, AtGoal at_goal) {
  if (other_traj.empty())
    throw std::invalid_argument("trajectory_constraint: empty trajectory of the other agent");
  return constraint_for(agent, body_agent, other, body_other, other_traj, other_traj.start_time(),
                        other_traj.end_time(), 0.0, at_goal);
}

double min_distance(const Trajectory& a, const Trajectory& b, double t0, double t1) {
  if (a.empty() || b.empty()) throw std::invalid_argument("min_distance: empty trajectory");
  if (std::isnan(t0) || std::isnan(t1) || t1 < t0) {
    std::ostringstream msg;
    msg << "min_distance: bad window [" << t0 << ", " << t1 << "]";
    throw std::invalid_argument(msg.str());
  }
  // After both arrivals nothing moves any more, so the window can end there.
  t1 = std::min(t1, std::max({a.end_time(), b.end_time(), t0}));
  std::vector<double> times{t0, t1};
  for (const Trajectory* tr : {&a, &b})
    for (const TimedPoint& q : tr->points())
      if (q.t > t0 && q.t < t1) times.push_back(q.t);
  std::sort(times.begin(), times.end());
  double best = (a.position_at(t0) - b.position_at(t0)).norm();
  // Between merged breakpoints both centres move linearly: one closed-form minimum per piece.
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double lo = times[k];
    const double hi = times[k + 1];
    if (hi <= lo) continue;
    const Vec2 d0 = a.position_at(lo) - b.position_at(lo);
    const Vec2 d1 = a.position_at(hi) - b.position_at(hi);
    best = std::min(best, linear_min_distance(d0, (d1 - d0) / (hi - lo), lo, hi));
  }
  return best;
}

Constraint relaxed_constraint_for(int agent, double r_agent, const Trajectory& own_traj, int other,
                                  double r_other, const Trajectory& other_traj, double t_enter, double t_exit,
                                  double unsafe_margin) {
  if (!(unsafe_margin >= 0.0)) {
    std::ostringstream msg;
    msg << "relaxed_constraint_for: unsafe margin must be >= 0 (got " << unsafe_margin << ")";
    throw std::invalid_argument(msg.str());
  }
  if (std::isnan(t_enter) || std::isnan(t_exit) || t_exit < t_enter) {
    std::ostringstream msg;
    msg << "relaxed_constraint_for: bad conflict interval [" << t_enter << ", " << t_exit << "]";
    throw std::invalid_argument(msg.str());
  }
  if (own_traj.empty()) throw std::invalid_argument("relaxed_constraint_for: empty trajectory of the agent");
  const double r_sum = r_agent + r_other;
  const double d_min = min_distance(own_traj, other_traj, t_enter, t_exit);
  Constraint c;
  c.agent = agent;
  c.other = other;
  c.radius = 0.5 * std::max(0.0, r_sum - d_min) + kRelaxSlack * r_sum;
  c.t_from = std::max(0.0, t_enter - unsafe_margin);
  // The agent's own goal can never be forbidden for ever: the window stays finite.
  c.t_to = std::max(c.t_from, std::min(t_exit + unsafe_margin, own_traj.end_time()));
  c.path = trajectory_piece(own_traj, c.t_from, c.t_to);
  return c;
}

}  // namespace cecbs
