#include "cecbs/collision/plan_validator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <utility>

#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/collision/shaped_motion.hpp"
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
      if (!check_segment_kind(sc_.agents[k], tr) || !check_agent(sc_.agents[k], plan)) {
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
    if (ag.is_car())
      check_car_segments(ag, tr);
    else if (ag.body.is_disk())
      check_segments(ag, tr);
    else
      check_shaped_segments(ag, tr);
    return true;
  }

  // A car's schedule must be arcs, and only a car's: the same points mean
  // another path under the other kind.
  bool check_segment_kind(const Agent& ag, const Trajectory& tr) {
    // One point has no segment of either kind (a file cannot tell them apart).
    if (ag.is_car() == tr.follows_arcs() || tr.size() < 2) return true;
    add(Violation::Kind::MalformedSchedule, ag.name, 0.0, ag.start,
        "agent '" + ag.name + "': " +
            (ag.is_car() ? "is a car, but its schedule is straight segments (a car's schedule gives each "
                           "piece's curvature and gear)"
                         : "is not a car, but its schedule is a car's arcs (curvature and gear)"));
    return false;
  }

  void car_problem(const Agent& ag, const TimedPoint& q, const std::string& what) {
    std::ostringstream m;
    m.precision(10);
    m << "agent '" << ag.name << "' (car): " << what << " at " << fmt_point(q.p) << " t=" << q.t;
    add(Violation::Kind::CarMotion, ag.name, q.t, q.p, m.str());
  }

  // The car's rules, segment by segment (plan_validator.hpp), one report of
  // each rule per agent; then its body along each arc against the obstacles.
  void check_car_segments(const Agent& ag, const Trajectory& tr) {
    const double deg = 180.0 / std::numbers::pi;
    if (angle_between(tr.front().theta, ag.start_theta) > tol_.car_heading) {
      std::ostringstream w;
      w.precision(10);
      w << "starts at heading " << tr.front().theta * deg << " deg, not at its start heading "
        << ag.start_theta * deg << " deg";
      car_problem(ag, tr.front(), w.str());
    }
    if (ag.goal_theta && angle_between(tr.back().theta, *ag.goal_theta) > tol_.car_heading) {
      std::ostringstream w;
      w.precision(10);
      w << "ends at heading " << tr.back().theta * deg << " deg, not at its goal heading "
        << *ag.goal_theta * deg << " deg";
      car_problem(ag, tr.back(), w.str());
    }
    const double min_chord = kUndirectedChordRadii * ag.radius();
    bool reported_turn = false, reported_side = false, reported_reverse = false, reported_sharp = false,
         reported_speed = false;
    for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
      const TimedPoint& a = tr[k];
      const TimedPoint& b = tr[k + 1];
      const double turn = b.theta - a.theta;
      const double chord = (b.p - a.p).norm();
      std::ostringstream w;
      w.precision(10);
      if (chord == 0.0) {
        if (turn != 0.0 && !reported_turn) {
          w << "turns in place by " << turn * deg << " deg (a car turns only while it drives)";
          car_problem(ag, a, w.str());
          reported_turn = true;
        }
        continue;
      }
      const double len = tr.segment_length(k);
      const double dt = b.t - a.t;
      if (!reported_speed && len > ag.speed * dt * (1.0 + tol_.speed_rel)) {
        std::ostringstream m;
        m.precision(10);
        m << "agent '" << ag.name << "': drives " << len << " in " << dt << " from t=" << a.t << " at "
          << fmt_point(a.p) << ": speed " << (dt > 0 ? len / dt : INFINITY) << " exceeds " << ag.speed;
        add(Violation::Kind::TooFast, ag.name, a.t, a.p, m.str());
        reported_speed = true;
      }
      if (chord > min_chord) {
        const double travel = arc_start_direction(a.p, b.p, turn);
        const bool forward = angle_between(travel, a.theta) <= tol_.car_heading;
        const bool backward = angle_between(travel, a.theta + std::numbers::pi) <= tol_.car_heading;
        if (!forward && !backward && !reported_side) {
          w << "moves "
            << std::min(angle_between(travel, a.theta), angle_between(travel, a.theta + std::numbers::pi)) *
                   deg
            << " deg off its heading " << a.theta * deg
            << " deg (a kink or a sideways step: a car moves only along its heading)";
          car_problem(ag, a, w.str());
          reported_side = true;
        } else if (backward && !forward && !ag.kinematics.reverse && !reported_reverse) {
          w << "drives backwards, but may not reverse (kinematics: reverse: false)";
          car_problem(ag, a, w.str());
          reported_reverse = true;
        }
      }
      const double limit = 1.0 / ag.kinematics.turning_radius;
      if (!reported_sharp && std::abs(turn) > limit * len * (1.0 + tol_.speed_rel)) {
        w << "turns on a radius of " << len / std::abs(turn) << ", tighter than its turning radius "
          << ag.kinematics.turning_radius;
        car_problem(ag, a, w.str());
        reported_sharp = true;
      }
    }
    report_first_contact(
        ag, tr, "driving",
        [&](const Pose& a, const Pose& b) { return world_.arc_motion_clear(ag.body, a, b); },
        [&](int i, const Pose& a, const Pose& b) {
          if (a.theta != b.theta) return !detail::arc_motion_clear(sc_.map, {i}, ag.body, a, b, false);
          if (ag.body.is_disk())
            return sc_.map.obstacles[static_cast<std::size_t>(i)].segment_distance(a.p, b.p) <=
                   ag.body.radius();
          return !detail::polygon_motion_clear(sc_.map, {i}, ag.body, a, b, false);
        });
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
    report_first_contact(
        ag, tr, "moving", [&](const Pose& a, const Pose& b) { return world_.motion_clear(ag.body, a, b); },
        [&](int i, const Pose& a, const Pose& b) {
          return !detail::polygon_motion_clear(sc_.map, {i}, ag.body, a, b, false);
        });
  }

  // The first segment that `clear` refuses, reported at the lowest obstacle
  // that `touches` alone, else at the bounds; one report per agent is enough
  // to act on.
  template <class Clear, class Touches>
  void report_first_contact(const Agent& ag, const Trajectory& tr, const char* verb, const Clear& clear,
                            const Touches& touches) {
    for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
      const TimedPoint& a = tr[k];
      const TimedPoint& b = tr[k + 1];
      const Pose pa{a.p, a.theta};
      const Pose pb{b.p, b.theta};
      if (clear(pa, pb)) continue;
      std::ostringstream m;
      m.precision(10);
      m << "agent '" << ag.name << "': body (" << ag.body.describe() << ") " << verb << " from "
        << fmt_point(a.p) << " theta=" << a.theta << " t=" << a.t << " to " << fmt_point(b.p)
        << " theta=" << b.theta << " t=" << b.t << " (segment " << k << ")";
      for (int i = 0; i < static_cast<int>(sc_.map.obstacles.size()); ++i) {
        if (!touches(i, pa, pb)) continue;
        m << " touches obstacle " << i << " " << fmt_obstacle(sc_.map.obstacles[static_cast<std::size_t>(i)]);
        report_.violations.push_back({Violation::Kind::ObstacleContact, ag.name, "", a.t, a.p, i, m.str()});
        return;
      }
      m << " comes within the contact tolerance of the bounds " << fmt_rect(sc_.map.bounds);
      add(Violation::Kind::OutOfBounds, ag.name, a.t, a.p, m.str());
      return;
    }
  }

  void check_overlaps(const std::vector<std::shared_ptr<const Trajectory>>& trajs) {
    std::vector<Body> bodies;
    std::vector<int> index;  // detector slot -> scenario agent
    std::vector<int> cars;
    for (std::size_t k = 0; k < sc_.agents.size(); ++k) {
      if (!trajs[k]) continue;
      if (sc_.agents[k].is_car()) {
        cars.push_back(static_cast<int>(k));
        continue;
      }
      bodies.push_back(sc_.agents[k].body);
      index.push_back(static_cast<int>(k));
    }
    ConflictDetector detector(std::move(bodies), at_goal_);
    std::vector<std::shared_ptr<const Trajectory>> present;
    for (int k : index) present.push_back(trajs[static_cast<std::size_t>(k)]);
    detector.set_trajectories(std::move(present));
    std::vector<Conflict> conflicts = detector.all_conflicts();
    for (Conflict& c : conflicts) {
      c.agent_i = index[static_cast<std::size_t>(c.agent_i)];
      c.agent_j = index[static_cast<std::size_t>(c.agent_j)];
    }
    add_car_contacts(trajs, cars, conflicts);
    if (!cars.empty())
      std::stable_sort(conflicts.begin(), conflicts.end(),
                       [](const Conflict& x, const Conflict& y) { return x.t_enter < y.t_enter; });
    for (const Conflict& c : conflicts) {
      if (!report_.first_conflict) report_.first_conflict = c;
      const Agent& ai = sc_.agents[static_cast<std::size_t>(c.agent_i)];
      const Agent& aj = sc_.agents[static_cast<std::size_t>(c.agent_j)];
      std::ostringstream m;
      m.precision(10);
      if (ai.is_car() || aj.is_car()) {
        m << "agents '" << ai.name << "' and '" << aj.name << "' touch at t=" << c.t_enter << ": '" << ai.name
          << "' is at " << fmt_point(c.pos_i) << ", '" << aj.name << "' at " << fmt_point(c.pos_j)
          << " (bodies " << ai.body.describe() << " and " << aj.body.describe() << ")";
      } else {
        m << "agents '" << ai.name << "' and '" << aj.name << "' overlap from t=" << c.t_enter
          << " to t=" << c.t_exit << ": at t=" << c.t_enter << " '" << ai.name << "' is at "
          << fmt_point(c.pos_i) << ", '" << aj.name << "' at " << fmt_point(c.pos_j);
        if (ai.body.is_disk() && aj.body.is_disk())
          m << " (radii " << ai.radius() << " + " << aj.radius() << ")";
        else
          m << " (bodies " << ai.body.describe() << " and " << aj.body.describe()
            << "; the end is where their bounding circles part)";
      }
      Violation v{Violation::Kind::AgentOverlap, ai.name, aj.name, c.t_enter, c.pos_i, -1, m.str()};
      report_.violations.push_back(std::move(v));
    }
  }

  // Every pair with a car: the first contact of their schedules (arcs or
  // straight), pairs whose whole paths' boxes are apart skipped.
  void add_car_contacts(const std::vector<std::shared_ptr<const Trajectory>>& trajs,
                        const std::vector<int>& cars, std::vector<Conflict>& out) const {
    if (cars.empty()) return;
    std::vector<Rect> boxes(sc_.agents.size());
    for (std::size_t k = 0; k < sc_.agents.size(); ++k) {
      if (!trajs[k]) continue;
      const Trajectory& tr = *trajs[k];
      Vec2 lo = tr.front().p;
      Vec2 hi = tr.front().p;
      for (std::size_t s = 0; s + 1 < tr.size(); ++s) {
        const Pose a{tr[s].p, tr[s].theta};
        const Pose b{tr[s + 1].p, tr[s + 1].theta};
        Vec2 l;
        Vec2 h;
        detail::arc_swept_box(sc_.agents[k].body, a, tr.follows_arcs() ? b : Pose{b.p, a.theta}, l, h);
        lo = lo.cwiseMin(l);
        hi = hi.cwiseMax(h);
      }
      boxes[k] = {lo, hi};
    }
    std::vector<char> is_car(sc_.agents.size(), 0);
    for (int c : cars) is_car[static_cast<std::size_t>(c)] = 1;
    for (int c : cars) {
      const std::size_t i = static_cast<std::size_t>(c);
      for (std::size_t j = 0; j < sc_.agents.size(); ++j) {
        if (j == i || !trajs[j] || (is_car[j] && j < i)) continue;
        const Rect& bi = boxes[i];
        const Rect& bj = boxes[j];
        if (bi.min.x() > bj.max.x() || bj.min.x() > bi.max.x() || bi.min.y() > bj.max.y() ||
            bj.min.y() > bi.max.y())
          continue;
        const std::size_t lo = std::min(i, j);
        const std::size_t hi = std::max(i, j);
        const auto t = first_schedule_contact(sc_.agents[lo].body, *trajs[lo], sc_.agents[hi].body,
                                              *trajs[hi], at_goal_);
        if (!t) continue;
        out.push_back({static_cast<int>(lo), static_cast<int>(hi), *t, *t, trajs[lo]->position_at(*t),
                       trajs[hi]->position_at(*t)});
      }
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
      return "wrong_heading";
    case Violation::Kind::CarMotion:
      break;
  }
  return "car_motion";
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
