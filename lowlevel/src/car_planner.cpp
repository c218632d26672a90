#include "car_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>

#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/free_space/car_curve.hpp"

#include "car_search.hpp"
#include "car_timing.hpp"

namespace cecbs::car_detail {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The waits tried step by this share of the body's covering radius crossed at
// speed, or by the time until nothing moves over kWaitSteps when that is longer
// (so that waiting it all out stays within the timing's checks).
constexpr double kWaitStepRadii = 0.25;
constexpr double kWaitSteps = 400.0;

double unwrapped_near(double theta, double ref) {
  return theta + kTwoPi * std::round((ref - theta) / kTwoPi);
}

// The curves one after another as the agent's schedule at its speed, from t = 0.
// A point within kUndirectedChordRadii of the covering radius of the last one
// kept is dropped: on so short a piece the heading's rounding is a turn in
// place or a curvature beyond any bound.
Trajectory car_schedule(const Agent& agent, const std::vector<CarCurve>& curves) {
  const double tiny = kUndirectedChordRadii * agent.body.bounding_radius();
  std::vector<TimedPoint> pts{{agent.start, 0.0, agent.start_theta}};
  for (const CarCurve& c : curves) {
    const Trajectory tr = car_trajectory(c, agent.speed);
    const double shift = unwrapped_near(tr.front().theta, pts.back().theta) - tr.front().theta;
    for (std::size_t k = 1; k < tr.size(); ++k)
      if ((tr[k].p - pts.back().p).norm() > tiny) pts.push_back({tr[k].p, 0.0, tr[k].theta + shift});
  }
  // The goal exactly, and a final straight drive at the goal's heading exactly
  // (a car parked square against the bounds touches them only then; a
  // final turn keeps the heading it reaches the goal at, within rounding).
  if (pts.size() > 1) {
    pts.back().p = agent.goal;
    if (agent.goal_theta) {
      const double reached = pts.back().theta;
      const double exact = unwrapped_near(*agent.goal_theta, reached);
      for (std::size_t k = pts.size(); k-- > 0 && pts[k].theta == reached;) pts[k].theta = exact;
    }
  }
  const Trajectory shape(pts, Trajectory::Segments::Arcs);
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    pts[k + 1].t = arrival(pts[k].t, shape.segment_length(k), agent.speed);
  return Trajectory(std::move(pts), Trajectory::Segments::Arcs);
}

// The largest covering radius among the bodies the car is checked against.
double largest_other_radius(const std::vector<Constraint>& constraints, const MovingBodies* others) {
  double r = 0.0;
  for (const Constraint& c : constraints) r = std::max(r, c.body ? c.body->bounding_radius() : c.radius);
  if (others)
    for (std::size_t j = 0; j < others->size(); ++j)
      r = std::max(r, others->body(static_cast<int>(j)).bounding_radius());
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Map spread(const Map& map) {
  Map out = map;
  const Vec2 grow = Vec2::Constant(4.0 * (map.bounds.width() + map.bounds.height()));
  out.bounds = {map.bounds.min - grow, map.bounds.max + grow};
  return out;
}

}  // namespace

CarWorlds::CarWorlds(const CollisionWorld& world)
    : obstacles_(spread(world.map()), world.options()),
      bounds_(Map{world.map().bounds, {}}, world.options()) {}

LowLevelResult plan_car(const CarWorlds& worlds, const LowLevelSettings& settings, AtGoal at_goal,
                        const Agent& agent, const std::vector<Constraint>& constraints,
                        const MovingBodies* others, int self, Rng& rng, const TerminationCondition& stop) {
  if (!agent.is_car()) throw std::invalid_argument("plan_car: agent '" + agent.name + "' is not a car");
  const double r_self = agent.body.bounding_radius();
  const double margin = std::max(
      settings.margin(), 4.0 * kShapedClearance * (r_self + largest_other_radius(constraints, others)));
  const Body body = agent.body.inflated(margin);
  const CarObstacles obstacles(body, constraints, others, self, at_goal);
  const StaticBlock parked = obstacles.parked_block();
  bool use_parked = false;
  const MotionCheck clear = [&](const Pose& a, const Pose& b) {
    return worlds.clear(body, agent.body, a, b) && !(use_parked && parked(a, b));
  };
  const bool waits = settings.waiting == Waiting::Allowed && !obstacles.empty();
  const double delta = std::max(kWaitStepRadii * r_self / agent.speed, obstacles.quiet_after() / kWaitSteps);

  LowLevelResult result;
  const auto finish = [&](Status status) {
    result.status = status;
    if (status != Status::Solved) result.trajectory = Trajectory();
    return result;
  };
  const Pose start{agent.start, agent.start_theta};
  if (!worlds.clear(body, agent.body, start, start)) return finish(Status::Infeasible);

  const Rect& region = worlds.region();
  CarSearchSettings search;
  search.nodes = settings.eta_max;
  search.step = std::max(settings.step_length(), agent.kinematics.turning_radius);
  search.radius_cap = std::max(settings.neighbour_cap(), search.step);
  search.goal_bias = settings.goal_bias;
  const std::size_t searches = std::max<std::size_t>(1, std::min(settings.max_replans + 1, kCarSearches));
  std::size_t timed_failures = 0;
  for (std::size_t attempt = 0; attempt < searches; ++attempt) {
    if (stop.should_stop()) return finish(*stop.reason());
    use_parked = parked && timed_failures % 2 == 1;
    search.direct = timed_failures < 2;
    const auto t0 = std::chrono::steady_clock::now();
    CarSearchResult found = car_search(agent, region, search, clear, rng, stop);
    ++result.stats.rrt_runs;
    if (attempt > 0) ++result.stats.replans;
    result.stats.nodes_sampled += found.nodes;
    result.stats.rrt_time_s += seconds_since(t0);
    if (found.curves.empty()) {
      if (stop.should_stop()) return finish(*stop.reason());
      if (use_parked) {
        ++timed_failures;  // the parked bodies close the way: search without them again
        continue;
      }
      const std::size_t cap = std::min(settings.budget_cap(), 2 * settings.eta_max);
      if (search.nodes >= cap) break;
      search.nodes = std::min(cap, 2 * search.nodes);
      ++result.stats.budget_growths;
      continue;
    }
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<CarCurve> curves = shortcut_curves(agent, std::move(found.curves), clear, stop);
    const Trajectory base = car_schedule(agent, curves);
    result.stats.repair_time_s += seconds_since(t1);
    std::optional<Trajectory> timed;
    if (obstacles.empty())
      timed = base;
    else if (waits)
      timed = time_schedule(base, agent.speed, obstacles, delta, r_self, kTimingChecks, stop);
    else if (obstacles.schedule_clear(base))
      timed = base;
    if (!timed) {
      ++timed_failures;
      continue;
    }
    result.trajectory = std::move(*timed);
    result.length = result.trajectory.length();
    for (const TimedPoint& q : result.trajectory.points())
      if (result.raw_path.empty() || result.raw_path.back() != q.p) result.raw_path.push_back(q.p);
    return finish(Status::Solved);
  }
  if (stop.should_stop()) return finish(*stop.reason());
  return finish(Status::Infeasible);
}

}  // namespace cecbs::car_detail
