#include "heading_rules.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace cecbs::detail {

namespace {

std::string where(const TimedPoint& q) {
  std::ostringstream out;
  out.precision(10);
  out << "at (" << q.p.x() << ", " << q.p.y() << ") t=" << q.t;
  return out.str();
}

HeadingProblem problem(const Agent& agent, const TimedPoint& q, const std::string& what) {
  return {q.t, q.p, "agent '" + agent.name + "': " + what + " " + where(q)};
}

std::string degrees(double rad) {
  std::ostringstream out;
  out.precision(6);
  out << rad * 180.0 / std::numbers::pi << " deg";
  return out.str();
}

}  // namespace

std::optional<HeadingProblem> find_heading_problem(const Agent& agent, const AgentPlan& plan,
                                                   const ValidationTolerances& tol) {
  // A car's heading is its direction of travel: plan_validator.cpp checks its own rules.
  if (!agent.has_heading() || agent.is_car()) return std::nullopt;
  const std::vector<TimedPoint>& pts = plan.trajectory.points();
  if (!plan.has_heading)
    return problem(agent, pts.front(),
                   "body (" + agent.body.describe() + ") has a heading, but the schedule carries no theta,");
  if (agent.heading == HeadingMode::Fixed) {
    for (const TimedPoint& q : pts)
      if (!(std::abs(q.theta - agent.theta) <= tol.fixed_heading))
        return problem(agent, q,
                       "heading is fixed at " + degrees(agent.theta) + " but theta is " + degrees(q.theta));
    return std::nullopt;
  }
  const double limit = tol.heading_deg * std::numbers::pi / 180.0;
  const double undirected = kUndirectedChordRadii * agent.body.bounding_radius();
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const TimedPoint& a = pts[k];
    const TimedPoint& b = pts[k + 1];
    if (a.t == b.t && a.theta != b.theta)
      return problem(agent, a, "turns by " + degrees(b.theta - a.theta) + " in zero time");
    const Vec2 d = b.p - a.p;
    if (d.norm() <= undirected) continue;
    const double dir = std::atan2(d.y(), d.x());
    const double off = std::max(angle_between(dir, a.theta), angle_between(dir, b.theta));
    if (off > limit)
      return problem(agent, a,
                     "moves at " + degrees(dir) + " while heading " + degrees(a.theta) + " .. " +
                         degrees(b.theta) + " (tangent heading: off by " + degrees(off) + " > " +
                         degrees(limit) + ")");
  }
  return std::nullopt;
}

}  // namespace cecbs::detail
