#include "planning_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/lowlevel/low_level_settings.hpp"
#include "solver_parts.hpp"

namespace cecbs {

namespace {

// Significant bits kept of speeds and settings, and the grid of coordinates
// relative to the map's extent.
constexpr int kBits = 40;

// x rounded to kBits significant bits (0 and non-finite values as they are).
double rounded(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  int e = 0;
  const double m = std::frexp(x, &e);
  return std::ldexp(std::nearbyint(std::ldexp(m, kBits)), e - kBits);
}

std::optional<double> rounded(const std::optional<double>& x, double factor) {
  if (!x) return x;
  return rounded(*x * factor);
}

// The most ulps a point's time is moved up by after the exact delay, for the
// rounding of that delay itself.
constexpr int kDelayUlps = 64;

}  // namespace

PlanningFrame::PlanningFrame(const Scenario& user, const SolverSettings& settings)
    : user_(&user), scenario_(user), settings_(settings) {
  if (user.agents.empty()) return;
  // Cars plan in their own units (planning_frame.hpp).
  for (const Agent& a : user.agents)
    if (a.is_car()) return;
  double radius = 0.0;
  double speed = 0.0;
  for (const Agent& a : user.agents) {
    radius = std::max(radius, a.body.bounding_radius());
    speed = std::max(speed, a.speed);
  }
  const double length = radius;
  const double time = radius / speed;
  const Rect& b = user.map.bounds;
  const double extent =
      std::max({std::abs(b.min.x()), std::abs(b.min.y()), std::abs(b.max.x()), std::abs(b.max.y())}) / length;
  if (!(std::isfinite(length) && length > 0.0 && std::isfinite(time) && time > 0.0 && std::isfinite(extent) &&
        extent > 0.0))
    return;
  // The grid step: 2^-kBits of the least power of two above the extent. The
  // factor keeps an extent a few ulps either side of a power of two on one side.
  int e = 0;
  std::frexp(extent * (1.0 + 0x1p-20), &e);
  const double step = std::ldexp(1.0, e - kBits);
  auto coord = [&](double x) { return std::nearbyint(x / length / step) * step; };
  auto point = [&](const Vec2& p) { return Vec2(coord(p.x()), coord(p.y())); };

  // Built apart and kept only when usable: until then the frame is the identity.
  Scenario s = user;
  s.map.bounds = Rect{point(b.min) + Vec2(step, step), point(b.max) - Vec2(step, step)};
  if (!(s.map.bounds.min.x() < s.map.bounds.max.x() && s.map.bounds.min.y() < s.map.bounds.max.y())) return;
  for (std::size_t k = 0; k < s.map.obstacles.size(); ++k)
    s.map.obstacles[k] = user.map.obstacles[k].mapped(point, coord);
  try {
    for (std::size_t k = 0; k < s.agents.size(); ++k) {
      const Agent& u = user.agents[k];
      Agent& a = s.agents[k];
      a.start = point(u.start);
      a.goal = point(u.goal);
      if ((a.start == a.goal) != (u.start == u.goal)) return;
      if (u.body.is_disk()) {
        const double r = coord(u.body.radius());
        if (!(r > 0.0)) return;
        a.body = Body::disk(r);
      } else {
        std::vector<Vec2> v = u.body.vertices();
        for (Vec2& p : v) p = point(p);
        a.body = Body::polygon(std::move(v));
      }
      // Rounded down a little further, so that no agent is faster in the
      // frame than it is.
      a.speed = rounded(u.speed / speed) * (1.0 - 0x1p-38);
    }
  } catch (const std::invalid_argument&) {
    return;  // a polygon the rounding made degenerate: plan in the user's units
  }

  SolverSettings st = settings;
  st.high.unsafe_margin = rounded(settings.high.unsafe_margin, 1.0 / time);
  st.low.step = rounded(settings.low.step, 1.0 / length);
  st.low.radius_cap = rounded(settings.low.radius_cap, 1.0 / length);
  st.low.safety_margin = rounded(settings.low.safety_margin, 1.0 / length);
  st.low.smoothing_clearance = rounded(settings.low.smoothing_clearance, 1.0 / length);
  st.low.gamma = rounded(settings.low.gamma / length);
  if (settings.smoothing.s_schedule)
    for (double& v : *st.smoothing.s_schedule) v = rounded(v / (length * length));
  st.smoothing.samples_per_unit = rounded(settings.smoothing.samples_per_unit, length);
  for (const Agent& a : s.agents) {
    const double margin = st.low.safety_margin.value_or(kAutoSafetyMarginRadii * a.body.bounding_radius());
    if (!(margin >= kMarginSteps * step)) return;
  }
  if (!find_scenario_problems(s).empty()) return;
  scenario_ = std::move(s);
  settings_ = std::move(st);
  length_ = length;
  time_ = time;
  scaled_ = true;
}

Trajectory PlanningFrame::restored(const Trajectory& trajectory, int agent) const {
  const Agent& user = user_->agents[static_cast<std::size_t>(agent)];
  const Agent& own = scenario_.agents[static_cast<std::size_t>(agent)];
  const double v = user.speed;
  auto too_fast = [v](const TimedPoint& a, const Vec2& p, double t) {
    return (p - a.p).norm() > v * (t - a.t);
  };
  std::vector<TimedPoint> out;
  out.reserve(trajectory.size());
  double delay = 0.0;  // how much later than scaled the last point is
  for (const TimedPoint& q : trajectory.points()) {
    TimedPoint p = q;
    p.p = q.p == own.start ? user.start : q.p == own.goal ? user.goal : Vec2(q.p * length_);
    p.t = q.t * time_ + delay;
    if (!out.empty()) {
      const TimedPoint& last = out.back();
      const double t0 = p.t;
      if (too_fast(last, p.p, p.t)) p.t = std::max(p.t, last.t + (p.p - last.p).norm() / v);
      for (int k = 0; k < kDelayUlps && too_fast(last, p.p, p.t); ++k)
        p.t = std::nextafter(p.t, std::numeric_limits<double>::infinity());
      delay += p.t - t0;
    }
    out.push_back(p);
  }
  return Trajectory(std::move(out));
}

void PlanningFrame::restore(SolveResult& result) const {
  if (!scaled_) return;
  const double cost = cost_unit();
  Solution& sol = result.solution;
  for (std::size_t k = 0; k < sol.agents.size(); ++k) {
    AgentPlan& plan = sol.agents[k];
    plan.trajectory = restored(plan.trajectory, static_cast<int>(k));
    if (plan.spline)
      for (Vec2& p : plan.spline->control_points) p *= length_;
    for (Vec2& p : plan.raw_path) p *= length_;
  }
  for (auto& tree : result.trees)
    for (auto& [a, b] : tree) {
      a *= length_;
      b *= length_;
    }
  if (!sol.agents.empty()) sol.update_costs(objective_of(settings_.low.waiting), agent_speeds(*user_));
  for (auto& [name, value] : sol.counters)
    if (name == "focal_lower_bound" || name == "first_sum_of_costs") value *= cost;
  for (CostPoint& c : sol.cost_curve) c.sum_of_costs *= cost;
  result.stats.focal_lower_bound *= cost;
}

}  // namespace cecbs
