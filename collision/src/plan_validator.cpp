#include "cecbs/collision/plan_validator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/core/errors.hpp"
#include "heading_rules.hpp"
#include "shaped_world.hpp"

namespace cecbs {

namespace {

std::string fmt_point(const Vec2& p) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

std::string fmt_rect(const Rect& r) {
  std::ostringstream out;
  out.precision(10);
  out << "[[" << r.min.x() << ", " << r.min.y() << "], [" << r.max.x() << ", " << r.max.y() << "]]";
  return out.str();
}

// An obstacle in a message: a box as fmt_rect, any other shape as its
// describe() text.
std::string fmt_obstacle(const Obstacle& o) {
  return o.is_box() ? fmt_rect(o.box()) : o.describe();
}

// Time of the point of segment [a, b] (times ta, tb) closest to obstacle o.
// Distance from a moving point to a convex set is convex in the parameter, so a
// golden-section search finds it; this only locates a reported contact.
double closest_time_to_obstacle(const TimedPoint& a, const TimedPoint& b, const Obstacle& o) {
  double lo = 0.0;
  double hi = 1.0;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  auto f = [&](double u) { return o.distance(a.p + u * (b.p - a.p)); };
  for (int it = 0; it < 100; ++it) {
    const double m1 = hi - g * (hi - lo);
    const double m2 = lo + g * (hi - lo);
    if (f(m1) <= f(m2))
      hi = m2;
    else
      lo = m1;
  }
  const double u = 0.5 * (lo + hi);
  return a.t + u * (b.t - a.t);
}

class Checker {
 public:
  Checker(const Scenario& sc, const Solution& sol, AtGoal at_goal, const ValidationTolerances& tol)
      : sc_(sc), sol_(sol), at_goal_(at_goal), tol_(tol), world_(sc.map) {}

  ValidationReport run() {
    match_agents();
    std::vector<std::shared_ptr<const Trajectory>> trajs(sc_.agents.size());
    bool all_well_formed = true;
    Measured measured;
    for (std::size_t k = 0; k < sc_.agents.size(); ++k) {
      const int idx = plan_of_[k];
      if (idx < 0) {
        all_well_formed = false;
        continue;
      }
      const AgentPlan& plan = sol_.agents[static_cast<std::size_t>(idx)];
      const Trajectory& tr = plan.trajectory;
      if (!check_agent(sc_.agents[k], plan)) {
        all_well_formed = false;
        continue;
      }
      measured.lengths += tr.length();
      measured.arrivals += tr.end_time();
      measured.wait += standing_time(tr);
      measured.slowdown += slowdown_time(tr, sc_.agents[k].speed);
      trajs[k] = std::make_shared<const Trajectory>(tr);
    }
    check_overlaps(trajs);
    if (all_well_formed) check_cost(measured);
    return std::move(report_);
  }

 private:
  void add(Violation::Kind kind, const std::string& agent, double t, const Vec2& p, std::string message) {
    Violation v{kind, agent, "", t, p, -1, std::move(message)};
    report_.violations.push_back(std::move(v));
  }

  void match_agents() {
    plan_of_.assign(sc_.agents.size(), -1);
    for (std::size_t j = 0; j < sol_.agents.size(); ++j) {
      const int k = sc_.find_agent(sol_.agents[j].name);
      if (k < 0) {
        add(Violation::Kind::UnknownAgent, sol_.agents[j].name, 0.0, Vec2::Zero(),
            "schedule for unknown agent '" + sol_.agents[j].name + "'");
        continue;
      }
      plan_of_[static_cast<std::size_t>(k)] = static_cast<int>(j);
    }
    for (std::size_t k = 0; k < sc_.agents.size(); ++k)
      if (plan_of_[k] < 0)
        add(Violation::Kind::MissingAgent, sc_.agents[k].name, 0.0, sc_.agents[k].start,
            "agent '" + sc_.agents[k].name + "' has no schedule");
  }

  // Returns false if the schedule is too malformed for the later checks.
  bool check_agent(const Agent& ag, const AgentPlan& plan) {
    const Trajectory& tr = plan.trajectory;
    if (auto problem = tr.check()) {
      add(Violation::Kind::MalformedSchedule, ag.name, 0.0, ag.start,
          "agent '" + ag.name + "': malformed schedule: " + *problem);
      return false;
    }
    std::ostringstream msg;
    msg.precision(10);
    if (tr.front().t != 0.0 || (tr.front().p - ag.start).norm() > tol_.position) {
      msg << "agent '" << ag.name << "': schedule starts at " << fmt_point(tr.front().p)
          << " t=" << tr.front().t << ", not at its start " << fmt_point(ag.start) << " t=0";
      add(Violation::Kind::WrongStart, ag.name, tr.front().t, tr.front().p, msg.str());
    }
    if ((tr.back().p - ag.goal).norm() > tol_.position) {
      std::ostringstream m;
      m.precision(10);
      m << "agent '" << ag.name << "': schedule ends at " << fmt_point(tr.back().p) << " t=" << tr.back().t
        << ", not at its goal " << fmt_point(ag.goal);
      add(Violation::Kind::WrongGoal, ag.name, tr.back().t, tr.back().p, m.str());
    }
    if (auto heading = detail::find_heading_problem(ag, plan, tol_))
      add(Violation::Kind::WrongHeading, ag.name, heading->t, heading->p, heading->message);
    check_points(ag, tr);
    if (ag.body.is_disk())
      check_segments(ag, tr);
    else
      check_shaped_segments(ag, tr);
    return true;
  }

  bool inside_bounds(const Agent& ag, const TimedPoint& q) const {
    if (ag.body.is_disk()) return world_.inside_bounds(ag.body, q.p);
    const std::vector<Vec2> outline = ag.body.outline(q.p, q.theta);
    return std::all_of(outline.begin(), outline.end(),
                       [&](const Vec2& v) { return sc_.map.bounds.contains(v); });
  }

  void check_points(const Agent& ag, const Trajectory& tr) {
    for (std::size_t k = 0; k < tr.size(); ++k) {
      if (inside_bounds(ag, tr[k])) continue;
      std::ostringstream m;
      m.precision(10);
      m << "agent '" << ag.name << "': body (" << ag.body.describe() << ") leaves the bounds "
        << fmt_rect(sc_.map.bounds) << " at " << fmt_point(tr[k].p) << " t=" << tr[k].t;
      add(Violation::Kind::OutOfBounds, ag.name, tr[k].t, tr[k].p, m.str());
      return;  // one report per agent is enough to act on
    }
  }

  void check_segments(const Agent& ag, const Trajectory& tr) {
    bool reported_speed = false;
    for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
      const TimedPoint& a = tr[k];
      const TimedPoint& b = tr[k + 1];
      const double len = (b.p - a.p).norm();
      const double dt = b.t - a.t;
      if (!reported_speed && len > 0.0 && len > ag.speed * dt * (1.0 + tol_.speed_rel)) {
        std::ostringstream m;
        m.precision(10);
        m << "agent '" << ag.name << "': moves " << len << " in " << dt << " from t=" << a.t << " at "
          << fmt_point(a.p) << ": speed " << (dt > 0 ? len / dt : INFINITY) << " exceeds " << ag.speed;
        add(Violation::Kind::TooFast, ag.name, a.t, a.p, m.str());
        reported_speed = true;
      }
      if (auto hit = world_.first_obstacle_hit(ag.body, a.p, b.p)) {
        const Obstacle& o = sc_.map.obstacles[static_cast<std::size_t>(*hit)];
        const double t = closest_time_to_obstacle(a, b, o);
        const Vec2 p = tr.position_at(t);
        std::ostringstream m;
        m.precision(10);
        m << "agent '" << ag.name << "': body (" << ag.body.describe() << ") touches obstacle " << *hit << " "
          << fmt_obstacle(o) << " at " << fmt_point(p) << " t=" << t << " (segment " << k << ")";
        Violation v{Violation::Kind::ObstacleContact, ag.name, "", t, p, *hit, m.str()};
        report_.violations.push_back(std::move(v));
      }
    }
  }

  // A polygon's segment that is not motion_clear: the lowest obstacle it
  // touches alone, else (turning too near the boundary) the bounds.
  void check_shaped_segments(const Agent& ag, const Trajectory& tr) {
    for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
      const TimedPoint& a = tr[k];
      const TimedPoint& b = tr[k + 1];
      const Pose pa{a.p, a.theta};
      const Pose pb{b.p, b.theta};
      if (world_.motion_clear(ag.body, pa, pb)) continue;
      std::ostringstream m;
      m.precision(10);
      m << "agent '" << ag.name << "': body (" << ag.body.describe() << ") moving from " << fmt_point(a.p)
        << " theta=" << a.theta << " t=" << a.t << " to " << fmt_point(b.p) << " theta=" << b.theta
        << " t=" << b.t << " (segment " << k << ")";
      for (int i = 0; i < static_cast<int>(sc_.map.obstacles.size()); ++i) {
        if (detail::polygon_motion_clear(sc_.map, {i}, ag.body, pa, pb, false)) continue;
        m << " touches obstacle " << i << " " << fmt_obstacle(sc_.map.obstacles[static_cast<std::size_t>(i)]);
        report_.violations.push_back({Violation::Kind::ObstacleContact, ag.name, "", a.t, a.p, i, m.str()});
        return;  // one report per agent is enough to act on
      }
      m << " comes within the contact tolerance of the bounds " << fmt_rect(sc_.map.bounds);
      add(Violation::Kind::OutOfBounds, ag.name, a.t, a.p, m.str());
      return;
    }
  }

  void check_overlaps(const std::vector<std::shared_ptr<const Trajectory>>& trajs) {
    std::vector<Body> bodies;
    std::vector<int> index;  // detector slot -> scenario agent
    for (std::size_t k = 0; k < sc_.agents.size(); ++k) {
      if (!trajs[k]) continue;
      bodies.push_back(sc_.agents[k].body);
      index.push_back(static_cast<int>(k));
    }
    ConflictDetector detector(std::move(bodies), at_goal_);
    std::vector<std::shared_ptr<const Trajectory>> present;
    for (int k : index) present.push_back(trajs[static_cast<std::size_t>(k)]);
    detector.set_trajectories(std::move(present));
    for (Conflict c : detector.all_conflicts()) {
      c.agent_i = index[static_cast<std::size_t>(c.agent_i)];
      c.agent_j = index[static_cast<std::size_t>(c.agent_j)];
      if (!report_.first_conflict) report_.first_conflict = c;
      const Agent& ai = sc_.agents[static_cast<std::size_t>(c.agent_i)];
      const Agent& aj = sc_.agents[static_cast<std::size_t>(c.agent_j)];
      std::ostringstream m;
      m.precision(10);
      m << "agents '" << ai.name << "' and '" << aj.name << "' overlap from t=" << c.t_enter
        << " to t=" << c.t_exit << ": at t=" << c.t_enter << " '" << ai.name << "' is at "
        << fmt_point(c.pos_i) << ", '" << aj.name << "' at " << fmt_point(c.pos_j);
      if (ai.body.is_disk() && aj.body.is_disk())
        m << " (radii " << ai.radius() << " + " << aj.radius() << ")";
      else
        m << " (bodies " << ai.body.describe() << " and " << aj.body.describe() << "; the end is where their "
          << "bounding circles part)";
      Violation v{Violation::Kind::AgentOverlap, ai.name, aj.name, c.t_enter, c.pos_i, -1, m.str()};
      report_.violations.push_back(std::move(v));
    }
  }

  struct Measured {
    double lengths = 0.0;
    double arrivals = 0.0;
    double wait = 0.0;
    double slowdown = 0.0;
  };

  bool same(double reported, double measured) const {
    return std::abs(reported - measured) <= tol_.cost_rel * std::max(1.0, std::abs(measured));
  }

  void mismatch(const std::string& key, double reported, const std::string& what, double measured) {
    std::ostringstream m;
    m.precision(12);
    m << "reported " << key << " " << reported << " differs from the measured " << what << " " << measured;
    add(Violation::Kind::CostMismatch, "", 0.0, Vec2::Zero(), m.str());
  }

  // sum_of_costs is the objective of the plan's `waiting` setting: arrival
  // times (allowed) or path lengths (never); without the setting, either.
  void check_cost(const Measured& measured) {
    std::optional<std::string> waiting;
    for (const auto& [key, value] : sol_.settings)
      if (key == "waiting") waiting = value;
    // A plan that reports no sum_of_costs (another planner's) has none to compare.
    if (sol_.sum_of_costs) {
      const double reported = *sol_.sum_of_costs;
      if (waiting == "allowed") {
        if (!same(reported, measured.arrivals))
          mismatch("sum_of_costs", reported, "arrival times", measured.arrivals);
      } else if (waiting == "never") {
        if (!same(reported, measured.lengths))
          mismatch("sum_of_costs", reported, "path lengths", measured.lengths);
      } else if (!same(reported, measured.lengths) && !same(reported, measured.arrivals)) {
        mismatch("sum_of_costs", reported, "path lengths (or arrival times)", measured.lengths);
      }
    }
    if (sol_.flowtime && !same(*sol_.flowtime, measured.arrivals))
      mismatch("flowtime", *sol_.flowtime, "arrival times", measured.arrivals);
    if (sol_.sum_of_lengths && !same(*sol_.sum_of_lengths, measured.lengths))
      mismatch("sum_of_lengths", *sol_.sum_of_lengths, "path lengths", measured.lengths);
    if (sol_.total_wait && !same(*sol_.total_wait, measured.wait))
      mismatch("total_wait", *sol_.total_wait, "time standing still", measured.wait);
    if (sol_.total_slowdown && !same(*sol_.total_slowdown, measured.slowdown))
      mismatch("total_slowdown", *sol_.total_slowdown, "time lost below full speed", measured.slowdown);
  }

  const Scenario& sc_;
  const Solution& sol_;
  AtGoal at_goal_;
  ValidationTolerances tol_;
  CollisionWorld world_;
  std::vector<int> plan_of_;
  ValidationReport report_;
};

}  // namespace

ValidationReport validate_plan(const Scenario& scenario, const Solution& solution, AtGoal at_goal,
                               const ValidationTolerances& tol) {
  return Checker(scenario, solution, at_goal, tol).run();
}

AtGoal solution_at_goal(const Solution& solution, const std::string& source) {
  for (const auto& [key, value] : solution.settings) {
    if (key != "at_goal") continue;
    if (value == "park") return AtGoal::Park;
    if (value == "vanish") return AtGoal::Vanish;
    throw InputError(SourceMark{source, 0, 0}, "settings.at_goal",
                     "unknown at_goal value '" + value + "' (expected park or vanish)");
  }
  return AtGoal::Park;
}

const char* to_string(Violation::Kind kind) {
  switch (kind) {
    case Violation::Kind::MissingAgent:
      return "missing_agent";
    case Violation::Kind::UnknownAgent:
      return "unknown_agent";
    case Violation::Kind::MalformedSchedule:
      return "malformed_schedule";
    case Violation::Kind::WrongStart:
      return "wrong_start";
    case Violation::Kind::WrongGoal:
      return "wrong_goal";
    case Violation::Kind::TooFast:
      return "too_fast";
    case Violation::Kind::OutOfBounds:
      return "out_of_bounds";
    case Violation::Kind::ObstacleContact:
      return "obstacle_contact";
    case Violation::Kind::AgentOverlap:
      return "agent_overlap";
    case Violation::Kind::CostMismatch:
      return "cost_mismatch";
    case Violation::Kind::WrongHeading:
      break;
  }
  return "wrong_heading";
}

bool has_place(Violation::Kind kind) {
  switch (kind) {
    case Violation::Kind::MissingAgent:
    case Violation::Kind::UnknownAgent:
    case Violation::Kind::MalformedSchedule:
    case Violation::Kind::CostMismatch:
      return false;
    default:
      return true;
  }
}

}  // namespace cecbs
