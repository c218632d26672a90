#include "cecbs/lowlevel/low_level_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "cecbs/core/logger.hpp"
#include "cecbs/smoothing/path_smoother.hpp"

#include "angle_repair.hpp"
#include "car_planner.hpp"
#include "motion_validator.hpp"
#include "path_shortcut.hpp"
#include "rrt_star.hpp"
#include "timed_shortcut.hpp"
#include "wait_timing.hpp"

namespace cecbs {

LowLevelStats& LowLevelStats::operator+=(const LowLevelStats& o) {
  rrt_runs += o.rrt_runs;
  replans += o.replans;
  nodes_sampled += o.nodes_sampled;
  smoothing_tries += o.smoothing_tries;
  angle_repairs += o.angle_repairs;
  raw_fallbacks += o.raw_fallbacks;
  budget_growths += o.budget_growths;
  guide_plans += o.guide_plans;
  rrt_time_s += o.rrt_time_s;
  repair_time_s += o.repair_time_s;
  smoothing_time_s += o.smoothing_time_s;
  return *this;
}

struct CarWorldCache {
  std::once_flag once;
  std::unique_ptr<car_detail::CarWorlds> worlds;
};

namespace {

using Clock = std::chrono::steady_clock;

// The most ulps a point's time is moved up by speed_kept: shortfalls of
// rounding are a few; anything larger is not rounding.
constexpr int kSpeedRoundingUlps = 64;
// A schedule is rounded only when some segment is faster than its speed by more
// than this share (the last bits of ordinary sums are left as they are; the
// validator allows 1e-9).
constexpr double kSpeedRoundingSlack = 1e-12;

// The guide is taken without sampling when its fastest timing arrives within
// this share of its time without waits (clear_guide): a wait that short
// costs less than the detours and smoothing slack of a sampled path.
constexpr double kGuideDelay = 0.01;

// Searches after the first that found a valid raw path (the fallback) but no
// curve that validates: then the fallback is taken.
constexpr std::size_t kReplansWithFallback = 3;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The polyline with points inserted so that consecutive points are at most
// 1 / samples_per_unit apart (the dense schedule of the raw fallback).
std::vector<Vec2> resampled(const std::vector<Vec2>& path, double samples_per_unit) {
  std::vector<Vec2> out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Vec2 d = path[k] - path[k - 1];
    const double pieces = std::max(1.0, std::ceil(d.norm() * samples_per_unit));
    for (double i = 1.0; i < pieces; i += 1.0) out.push_back(path[k - 1] + (i / pieces) * d);
    out.push_back(path[k]);
  }
  return out;
}

// The timed trajectory with points inserted on each motion, at the times the
// motion passes them, so that consecutive points are at most
// 1 / samples_per_unit apart: the same motion, densely sampled.
Trajectory densified(const Trajectory& tr, double samples_per_unit) {
  std::vector<TimedPoint> out{tr.front()};
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const TimedPoint& a = tr[k - 1];
    const TimedPoint& b = tr[k];
    const double pieces = std::max(1.0, std::ceil((b.p - a.p).norm() * samples_per_unit));
    for (double i = 1.0; i < pieces; i += 1.0) {
      const double s = i / pieces;
      out.push_back({a.p + s * (b.p - a.p), a.t + s * (b.t - a.t), a.theta});
    }
    out.push_back(b);
  }
  return Trajectory(std::move(out));
}

// The dense polyline time-stamped at `speed`, with headings for an agent that
// has one: the smoothed curve's tangent headings (HeadingMode::Tangent, when
// given) or the agent's fixed theta. Disks keep theta = 0.
Trajectory timed(const MotionValidator& v, const std::vector<Vec2>& polyline,
                 const std::vector<double>* tangent_headings) {
  Trajectory plain = Trajectory::from_polyline(polyline, v.speed());
  if (!v.has_heading()) return plain;
  std::vector<TimedPoint> pts = plain.points();
  for (std::size_t k = 0; k < pts.size(); ++k) {
    pts[k].theta = v.agent().heading == HeadingMode::Fixed ? v.agent().theta
                   : tangent_headings                      ? (*tangent_headings)[k]
                                                           : 0.0;
  }
  return Trajectory(std::move(pts));
}

// The same points and headings, timed at `speed` from the first point's time.
Trajectory at_speed(const Trajectory& tr, double speed) {
  std::vector<TimedPoint> pts = tr.points();
  for (std::size_t k = 1; k < pts.size(); ++k)
    pts[k].t = pts[k - 1].t + (pts[k].p - pts[k - 1].p).norm() / speed;
  return Trajectory(std::move(pts));
}

// One accepted plan: the raw path, its dense trajectory and the spline (if smoothed).
struct Candidate {
  std::vector<Vec2> raw;
  Trajectory trajectory;
  std::optional<SplineData> spline;
};

// What one call of LowLevelPlanner::plan works with. `exact` validates with the
// safety margin only (the guarantee); `roomy` adds the smoothing clearance and
// is what the raw path is planned and repaired with while `use_roomy` holds.
//
// With waits (`waits`: waiting allowed and the agent has constraints), a path is
// a geometric guide that fastest_timing (wait_timing.hpp) times: the raw path is
// shortcut and angle-repaired against obstacles only (`free_exact` /
// `free_roomy`) and kept only if it can still be timed, and each smoothed
// curve is timed the same way before it is validated.
struct Call {
  const LowLevelSettings& settings;
  const SmoothingSettings& smoothing;
  const MotionValidator& exact;
  const MotionValidator& roomy;
  const MotionValidator& free_exact;
  const MotionValidator& free_roomy;
  const WaitTiming& exact_timing;
  const WaitTiming& roomy_timing;
  const PathSmoother& smoother;
  const TerminationCondition& stop;
  LowLevelStats& stats;
  std::optional<Candidate>& fallback;  // shortest valid raw path whose smoothing failed
  bool waits = false;
  bool use_roomy = true;

  const MotionValidator& raw_validator() const { return use_roomy ? roomy : exact; }
  const MotionValidator& raw_free() const { return use_roomy ? free_roomy : free_exact; }
  const WaitTiming& raw_timing() const { return use_roomy ? roomy_timing : exact_timing; }
};

// The poses of a polyline for timing with waits: each point with the heading
// the body has there (none for disks, Agent::theta when fixed, the given
// tangent headings or else the heading of the edge it leaves on).
std::vector<Pose> poses_of(const MotionValidator& v, const std::vector<Vec2>& polyline,
                           const std::vector<double>* tangent_headings) {
  std::vector<Pose> out(polyline.size());
  for (std::size_t k = 0; k < polyline.size(); ++k) {
    out[k].p = polyline[k];
    if (!v.has_heading()) continue;
    if (v.agent().heading == HeadingMode::Fixed)
      out[k].theta = v.agent().theta;
    else if (tangent_headings)
      out[k].theta = (*tangent_headings)[k];
    else
      out[k].theta =
          k + 1 < polyline.size() ? v.edge_heading(polyline[k], polyline[k + 1]) : v.final_heading(polyline);
  }
  return out;
}

// A timing whose time stamps cannot separate two points (a jump in zero time:
// points 1e-14 apart at t = 400 get the same stamp) is no plan: nullopt, so
// the caller tries its next candidate instead of validating an ill-formed
// trajectory (fastest_timing makes none such itself).
std::optional<Trajectory> well_formed(std::optional<Trajectory> tr) {
  if (!tr) return tr;
  if (const std::optional<std::string> problem = tr->check()) {
    log(LogLevel::Debug, "low level: timing dropped: " + *problem);
    return std::nullopt;
  }
  return tr;
}

// The dense polyline as a plan for `v`: at the agent's speed throughout, or
// with waits (fastest_timing) when call.waits; nullopt if it cannot be timed.
std::optional<Trajectory> schedule(const Call& call, const MotionValidator& v, const WaitTiming& timing,
                                   const std::vector<Vec2>& polyline, const std::vector<double>* headings) {
  if (call.waits) return fastest_timing(poses_of(v, polyline, headings), timing);
  return well_formed(timed(v, polyline, headings));
}

// Steps 2-3: shortcutting and the minimum-angle repair; nullopt if the repair fails.
std::optional<std::vector<Vec2>> repaired_path(const Call& call, const std::vector<Vec2>& rrt_path,
                                               Rng& rng) {
  const Clock::time_point t0 = Clock::now();
  const MotionValidator& v = call.raw_validator();
  const std::vector<Vec2> path = shortcut_path(rrt_path, v, call.settings, rng, call.stop);
  AngleRepairResult rep = repair_angles(path, call.settings.min_angle_deg, v, call.stop);
  call.stats.angle_repairs += rep.removed + rep.moved;
  call.stats.repair_time_s += seconds_since(t0);
  if (!rep.ok) return std::nullopt;
  return std::move(rep.path);
}

// The raw path as a dense trajectory, if it validates exactly (it should: it is
// valid with at least the safety margin; the check guards the time stamps'
// rounding).
std::optional<Candidate> raw_candidate(const Call& call, const std::vector<Vec2>& raw) {
  const double density = *call.smoothing.samples_per_unit;
  // With waits the path itself is timed and its motions then sampled densely:
  // timing the dense polyline instead would need a safe interval at every
  // sample, and a point crossed by many trajectories has more than any cap.
  std::optional<Trajectory> tr =
      call.waits ? fastest_timing(poses_of(call.exact, raw, nullptr), call.exact_timing)
                 : schedule(call, call.exact, call.exact_timing, resampled(raw, density), nullptr);
  if (tr && call.waits) tr = well_formed(densified(*tr, density));
  if (!tr || !call.exact.trajectory_valid(*tr)) return std::nullopt;
  return Candidate{raw, std::move(*tr), std::nullopt};
}

// Steps 2-3 with waits: the path shortcut against obstacles alone (often best:
// the agent waits instead of detouring) and the path shortcut with timing
// (timed_shortcut.hpp), each angle-repaired against obstacles and kept if it
// can still be timed (with the raw path's validator); the earlier arrival wins.
// A shortest path (the guide, clear of the others) skips the timed shortcut:
// it cannot arrive sooner by a shorter path, and each of that shortcut's
// candidates is timed in full; the shortcut against obstacles alone is kept
// (it takes up the slack of the guide's arcs drawn as polylines).
std::optional<std::vector<Vec2>> repaired_timed_path(const Call& call, const std::vector<Vec2>& rrt_path,
                                                     Rng& rng, bool shortest = false) {
  const Clock::time_point t0 = Clock::now();
  const MotionValidator& free = call.raw_free();
  const auto timing = [&](const std::vector<Vec2>& path) {
    return fastest_timing(poses_of(call.raw_validator(), path, nullptr), call.raw_timing());
  };
  // Each change of the angle repair keeps the path timeable: a vertex whose
  // removal is clear of obstacles may still be where the agent dodges a body.
  const PathCheck timeable = [&](const std::vector<Vec2>& path) { return timing(path).has_value(); };
  std::optional<std::vector<Vec2>> best;
  double best_arrival = std::numeric_limits<double>::infinity();
  const auto consider = [&](const std::vector<Vec2>& path) {
    AngleRepairResult rep = repair_angles(path, call.settings.min_angle_deg, free, call.stop, timeable);
    call.stats.angle_repairs += rep.removed + rep.moved;
    if (!rep.ok) return;
    const std::optional<Trajectory> tr = timing(rep.path);
    if (tr && tr->end_time() < best_arrival) {
      best_arrival = tr->end_time();
      best = std::move(rep.path);
    }
  };
  consider(shortcut_path(rrt_path, free, call.settings, rng, call.stop));
  if (!shortest)
    consider(shortcut_timed_path(rrt_path, free, call.raw_timing(), call.settings, rng, call.stop));
  // The search's own path (it is timed): where both shortcuts straighten it
  // into a motion that no wait makes clear.
  if (!best) consider(rrt_path);
  call.stats.repair_time_s += seconds_since(t0);
  return best;
}

// Step 4: the smoothing attempts in turn; the first valid dense trajectory wins.
// With waits a valid curve may still arrive later than its raw path (a curve
// that cuts a corner into a constraint's way is timed with a wait there): it
// wins at once only if it arrives no later than the raw path would, else the
// tighter attempts are tried and the earliest valid one wins.
// A raw path of one point (start == goal) has no curve: its trajectory is itself.
std::optional<Candidate> smoothed(const Call& call, const std::vector<Vec2>& raw) {
  if (raw.size() < 2) return raw_candidate(call, raw);
  const Clock::time_point t0 = Clock::now();
  double good_enough = std::numeric_limits<double>::infinity();
  if (call.waits) {
    if (const std::optional<Trajectory> tr =
            fastest_timing(poses_of(call.exact, raw, nullptr), call.exact_timing))
      good_enough = tr->end_time() * (1.0 + 1e-9);
  }
  std::optional<Candidate> found;
  bool done = false;
  for (std::size_t a = 0; a < call.smoother.attempts() && !done && !call.stop.should_stop(); ++a) {
    ++call.stats.smoothing_tries;
    // A heading that follows the tangent turns at most kHeadingTurnPerChord per chord.
    const double max_turn =
        call.exact.turns() ? kHeadingTurnPerChord : std::numeric_limits<double>::infinity();
    // Chords the validator's heading rule skips are not split for their turn,
    // with a factor of 2 for the rounding of a plan mapped to other units.
    const double min_chord = 0.5 * kUndirectedChordRadii * call.exact.body().bounding_radius();
    SmoothedPath sm = call.smoother.smooth(raw, a, max_turn, min_chord);
    // A curve that cannot be timed fails like an invalid one (the next attempt).
    std::optional<Trajectory> tr = schedule(call, call.exact, call.exact_timing, sm.polyline, &sm.headings);
    if (!tr || !call.exact.trajectory_valid(*tr)) continue;
    const double arrival = tr->end_time();
    done = !call.waits || arrival <= good_enough;
    if (!found || arrival < found->trajectory.end_time())
      found = Candidate{raw, std::move(*tr), std::move(sm.spline)};
  }
  // A raw path turns in place at its vertices (in zero time) when the agent
  // turns: never a timed plan for it, so no fallback.
  // The best fallback is the shortest raw path, or with waits the earliest arrival.
  const bool may_fall_back = call.settings.accept_raw_fallback && !call.exact.turns();
  const bool shorter = !call.fallback || call.waits || path_length(raw) < path_length(call.fallback->raw);
  if (!found && may_fall_back && shorter && !call.stop.should_stop()) {
    std::optional<Candidate> c = raw_candidate(call, raw);
    if (c && call.waits && call.fallback &&
        !(c->trajectory.end_time() < call.fallback->trajectory.end_time()))
      c.reset();
    if (c) call.fallback = std::move(c);
  }
  call.stats.smoothing_time_s += seconds_since(t0);
  return found;
}

// The accepted plan with the points its curve needs (thinned, trajectory.hpp),
// within the dense sampling's own chord error of it, so that the schedule keeps
// the curve's accuracy but not the unit's density. With waits the kept points
// keep their times (a departure after a wait is often timed to the instant) and
// a chord that is not clear keeps the points it would replace. Without waits
// the agent moves at its speed throughout, so the thinned path is timed anew;
// it arrives a little earlier, and is kept only if it still validates.
Candidate with_needed_points(const Call& call, Candidate plan) {
  const MotionValidator& v = call.exact;
  const double tolerance = kChordDeviationShare / *call.smoothing.samples_per_unit;
  const double max_turn = v.turns() ? kHeadingTurnPerChord : std::numeric_limits<double>::infinity();
  const auto pose = [](const TimedPoint& q) { return Pose{q.p, q.theta}; };
  Trajectory thin = call.waits ? thinned(plan.trajectory, tolerance, max_turn,
                                         [&](const TimedPoint& a, const TimedPoint& b) {
                                           return v.motion_obstacle_free(pose(a), pose(b)) &&
                                                  v.motion_constraint_free(pose(a), a.t, pose(b), b.t);
                                         })
                               : at_speed(thinned(plan.trajectory, tolerance, max_turn), v.speed());
  if (thin.size() == plan.trajectory.size()) return plan;
  if (!thin.check() && v.trajectory_valid(thin))
    plan.trajectory = std::move(thin);
  else
    log(LogLevel::Debug, "low level: the thinned schedule does not validate; the dense one is kept");
  return plan;
}

LowLevelResult finish(Status status, std::optional<Candidate> plan, const LowLevelStats& stats,
                      std::vector<std::pair<Vec2, Vec2>> tree, double speed) {
  LowLevelResult res;
  res.status = status;
  res.stats = stats;
  res.tree_edges = std::move(tree);
  if (status == Status::Solved && plan) {
    res.trajectory = speed_kept(std::move(plan->trajectory), speed);
    res.raw_path = std::move(plan->raw);
    res.spline = std::move(plan->spline);
    res.length = res.trajectory.length();
  }
  return res;
}

// The cheapest plan first: the guide itself, when the raw validator passes it
// as it is (at full speed without waits) or, with waits, when its fastest
// timing arrives within kGuideDelay of its free time. An agent's own shortest
// path, clear of the others in time, is what RRT* would converge to; most
// agents of a large fleet have one, and sampling them costs the most. The
// guide then goes through the same repair and smoothing as an RRT* path.
std::optional<std::vector<Vec2>> clear_guide(const Call& call, const Guide& guide) {
  const MotionValidator& v = call.raw_validator();
  if (!call.waits) {
    if (v.polyline_valid(guide.points)) return guide.points;
    return std::nullopt;
  }
  const std::vector<Pose> poses = poses_of(v, guide.points, nullptr);
  const double free_time = guide.length() / v.speed();
  const std::optional<Trajectory> tr =
      fastest_timing(poses, call.raw_timing(), kTimingIntervals, free_time * (1.0 + kGuideDelay));
  if (!tr) return std::nullopt;
  return guide.points;
}

std::size_t next_budget(std::size_t eta, const LowLevelSettings& s) {
  const double shrunk = std::floor(static_cast<double>(eta) * s.eta_step);
  return std::max(s.eta_min, static_cast<std::size_t>(shrunk));
}

}  // namespace

Trajectory speed_kept(Trajectory trajectory, double speed) {
  const std::vector<TimedPoint>& in = trajectory.points();
  auto too_fast = [speed](const TimedPoint& a, const TimedPoint& b, double slack) {
    return (b.p - a.p).norm() > speed * (b.t - a.t) * (1.0 + slack);
  };
  bool any = false;
  for (std::size_t k = 1; k < in.size() && !any; ++k) any = too_fast(in[k - 1], in[k], kSpeedRoundingSlack);
  if (!any) return trajectory;
  std::vector<TimedPoint> out = in;
  double shift = 0.0;
  for (std::size_t k = 1; k < out.size(); ++k) {
    const double t0 = out[k].t + shift;
    double t = t0;
    for (int ulps = 0;
         ulps < kSpeedRoundingUlps && too_fast(out[k - 1], TimedPoint{out[k].p, t, out[k].theta}, 0.0);
         ++ulps)
      t = std::nextafter(t, std::numeric_limits<double>::infinity());
    if (too_fast(out[k - 1], TimedPoint{out[k].p, t, out[k].theta}, 0.0)) t = t0;  // not rounding: leave it
    shift = t - in[k].t;
    out[k].t = t;
  }
  return Trajectory(std::move(out), trajectory.segments());
}

LowLevelPlanner::LowLevelPlanner(const CollisionWorld& world, LowLevelSettings settings,
                                 SmoothingSettings smoothing, AtGoal at_goal)
    : world_(&world),
      settings_(std::move(settings)),
      smoothing_(std::move(smoothing)),
      at_goal_(at_goal),
      guides_(std::make_shared<GuideCache>(world.map())),
      car_worlds_(std::make_shared<CarWorldCache>()) {
  settings_.validate();
  smoothing_.validate();
}

LowLevelPlanner LowLevelPlanner::with_settings(LowLevelSettings settings) const {
  LowLevelPlanner other = *this;
  other.settings_ = std::move(settings);
  other.settings_.validate();
  return other;
}

LowLevelResult LowLevelPlanner::plan(const Agent& agent, const std::vector<Constraint>& constraints, Rng& rng,
                                     const TerminationCondition& stop) const {
  return plan(agent, constraints, nullptr, -1, rng, stop);
}

LowLevelResult LowLevelPlanner::plan(const Agent& agent, const std::vector<Constraint>& constraints,
                                     const MovingBodies* others, int self, Rng& rng,
                                     const TerminationCondition& stop) const {
  if (!std::isfinite(agent.speed) || agent.speed <= 0.0) {
    std::ostringstream msg;
    msg << "LowLevelPlanner::plan: agent '" << agent.name << "' speed must be finite and > 0 (got "
        << agent.speed << ")";
    throw std::invalid_argument(msg.str());
  }
  // The lengths of this agent's scale (the `auto` settings).
  const double scale = agent.body.bounding_radius();
  const LowLevelSettings settings = settings_.resolved(scale);
  if (agent.is_car()) {
    std::call_once(car_worlds_->once,
                   [&] { car_worlds_->worlds = std::make_unique<car_detail::CarWorlds>(*world_); });
    return car_detail::plan_car(*car_worlds_->worlds, settings, at_goal_, agent, constraints, others, self,
                                rng, stop);
  }
  const SmoothingSettings smoothing = smoothing_.resolved(scale);
  const double margin = settings.margin();
  const double roomy_margin = margin + settings.clearance();
  const MotionValidator exact(*world_, agent, constraints, margin, at_goal_, ConstraintLookup::Auto, others,
                              self);
  const MotionValidator roomy(*world_, agent, constraints, roomy_margin, at_goal_, ConstraintLookup::Auto,
                              others, self);
  const MotionValidator free_exact(*world_, agent, {}, margin, at_goal_);
  const MotionValidator free_roomy(*world_, agent, {}, roomy_margin, at_goal_);
  const WaitTiming exact_timing(exact);
  const WaitTiming roomy_timing(roomy);
  const PathSmoother smoother(smoothing);
  LowLevelStats stats;
  std::optional<Candidate> fallback;
  Call call{settings,     smoothing,    exact,    roomy, free_exact, free_roomy,
            exact_timing, roomy_timing, smoother, stop,  stats,      fallback};
  call.waits = settings.waiting == Waiting::Allowed && exact.has_constraints();
  call.use_roomy =
      settings.clearance() > 0.0 && roomy.point_clear(agent.start) && roomy.point_clear(agent.goal);
  std::optional<RrtStar> rrt;  // built for the validator in use (it derives gamma from the free area)
  bool rrt_roomy = false;
  std::vector<std::pair<Vec2, Vec2>> tree;
  std::size_t eta = settings.eta_max;
  std::size_t floor = settings.eta_min;  // no budget below one at which RRT* found no path
  double tube = 1.0;                     // widens with every search that found no path
  std::size_t replans_at_min = 0;
  std::size_t replans_with_fallback = 0;  // RRT* runs since a valid raw path was found
  // Under constraints a search without a path mostly means they leave no way
  // in time (a child of the constraint tree to drop), so the budget doubles
  // once at most there; alone, up to the cap.
  const std::size_t cap =
      exact.has_constraints() ? std::min(settings.budget_cap(), 2 * settings.eta_max) : settings.budget_cap();
  // The guide without sampling, when it is clear (clear_guide).
  if (settings.guide && !stop.should_stop()) {
    const MotionValidator& v = call.raw_validator();
    const std::shared_ptr<const Guide> guide =
        guides_->guide(v.body().bounding_radius() + v.margin(), agent.start, agent.goal);
    const Clock::time_point t0 = Clock::now();
    std::optional<std::vector<Vec2>> raw = guide ? clear_guide(call, *guide) : std::nullopt;
    if (raw) raw = call.waits ? repaired_timed_path(call, *raw, rng, true) : repaired_path(call, *raw, rng);
    stats.rrt_time_s += seconds_since(t0);
    if (raw) {
      if (std::optional<Candidate> done = smoothed(call, *raw)) {
        ++stats.guide_plans;
        // No tree was grown: the guide stands for it in pictures.
        std::vector<std::pair<Vec2, Vec2>> edges;
        if (settings.keep_tree)
          for (std::size_t k = 1; k < guide->points.size(); ++k)
            edges.emplace_back(guide->points[k - 1], guide->points[k]);
        return finish(Status::Solved, with_needed_points(call, std::move(*done)), stats, std::move(edges),
                      exact.speed());
      }
    }
  }
  while (!stop.should_stop()) {
    if (!rrt || rrt_roomy != call.use_roomy) {
      const MotionValidator& v = call.raw_validator();
      std::shared_ptr<const Guide> guide;
      if (settings.guide)
        guide = guides_->guide(v.body().bounding_radius() + v.margin(), agent.start, agent.goal);
      rrt.emplace(v, settings, RrtOptions{}, std::move(guide));
      rrt_roomy = call.use_roomy;
    }
    const Clock::time_point t0 = Clock::now();
    RrtResult r = rrt->plan(eta, rng, stop, tube);
    stats.rrt_time_s += seconds_since(t0);
    ++stats.rrt_runs;
    stats.nodes_sampled += r.nodes;
    tree = std::move(r.tree_edges);
    if (r.status == Status::Solved) {
      std::optional<std::vector<Vec2>> raw =
          call.waits ? repaired_timed_path(call, r.path, rng) : repaired_path(call, r.path, rng);
      if (raw) {
        if (std::optional<Candidate> done = smoothed(call, *raw))
          return finish(Status::Solved, with_needed_points(call, std::move(*done)), stats, std::move(tree),
                        exact.speed());
      }
    } else if (r.status != Status::Infeasible || stop.should_stop()) {
      break;  // stop fired inside the search
    }
    // A valid raw path is in hand: a few more searches may give one that
    // smooths, but where the curve keeps meeting bodies, more are wasted.
    if (fallback && replans_with_fallback++ >= kReplansWithFallback) break;
    if (r.status == Status::Infeasible && call.use_roomy) {
      call.use_roomy = false;  // maybe only the clearance blocks it: same budget without it
    } else if (r.status == Status::Infeasible) {
      // No path at all: a smaller tree would do worse, so the budget doubles.
      if (eta >= cap) break;
      eta = std::min(cap, std::max(eta, eta * 2));
      floor = eta;
      tube *= 2.0;
      ++stats.budget_growths;
    } else if (eta > floor) {
      eta = std::max(floor, next_budget(eta, settings));
    } else if (replans_at_min++ >= settings.max_replans) {
      break;
    }
    ++stats.replans;
  }
  if (stop.should_stop())
    return finish(stop.reason().value_or(Status::Timeout), std::nullopt, stats, {}, exact.speed());
  if (fallback) {
    ++stats.raw_fallbacks;
    log(LogLevel::Debug,
        "low level: no smoothing attempt validated; agent '" + agent.name + "' gets its raw path");
    return finish(Status::Solved, with_needed_points(call, std::move(*fallback)), stats, std::move(tree),
                  exact.speed());
  }
  return finish(Status::Infeasible, std::nullopt, stats, std::move(tree), exact.speed());
}

LowLevelResult LowLevelPlanner::plan(int agent_index, const Agent& agent,
                                     const std::vector<Constraint>& constraints, Rng& rng,
                                     const TerminationCondition& stop) const {
  std::vector<Constraint> mine;
  for (const Constraint& c : constraints)
    if (c.agent == agent_index) mine.push_back(c);
  return plan(agent, mine, rng, stop);
}

}  // namespace cecbs
