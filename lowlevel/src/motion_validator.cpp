#include "cecbs/lowlevel/motion_validator.hpp"

#include "constraint_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace cecbs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double checked_margin(double margin) {
  if (!std::isfinite(margin) || margin < 0.0) {
    std::ostringstream msg;
    msg << "MotionValidator: margin must be finite and >= 0 (got " << margin << ")";
    throw std::invalid_argument(msg.str());
  }
  return margin;
}

// The grid's answer in this thread's scratch space (a validator may be asked
// from several threads; each check uses the ids before it asks again).
std::vector<std::uint32_t>& near_ids(const ConstraintGrid& grid, const Vec2& lo, const Vec2& hi, double t_lo,
                                     double t_hi) {
  thread_local std::vector<std::uint32_t> ids;
  grid.query(lo, hi, t_lo, t_hi, ids);
  return ids;
}

// True if the motion (positions or poses a -> b over [t_a, t_b], its centre
// inside the box [lo, hi]) violates no part of `ci` (a ConstraintIndex or a
// ShapedConstraintIndex): the window and box tests inline first, as most
// constraints are far from a short motion.
template <typename Index, typename Point>
bool keeps_clear(const Index& ci, const Vec2& lo, const Vec2& hi, const Point& a, double t_a, const Point& b,
                 double t_b) {
  if (ci.t_to() < t_a || ci.t_from() > t_b) return true;
  const ConstraintIndex::Box& w = ci.window_box();
  if (hi.x() < w.min.x() || lo.x() > w.max.x() || hi.y() < w.min.y() || lo.y() > w.max.y()) return true;
  return !ci.violated(a, t_a, b, t_b);
}

}  // namespace

MotionValidator::MotionValidator(const CollisionWorld& world, const Agent& agent,
                                 std::vector<Constraint> constraints, double margin, AtGoal at_goal,
                                 ConstraintLookup lookup)
    : world_(&world),
      agent_(agent),
      body_(agent.body.inflated(checked_margin(margin))),
      constraints_(std::move(constraints)),
      margin_(margin),
      at_goal_(at_goal) {
  if (!std::isfinite(agent_.speed) || agent_.speed <= 0.0) {
    std::ostringstream msg;
    msg << "MotionValidator: agent '" << agent_.name << "' speed must be finite and > 0 (got " << agent_.speed
        << ")";
    throw std::invalid_argument(msg.str());
  }
  has_heading_ = agent_.has_heading();
  turns_ = has_heading_ && agent_.heading == HeadingMode::Tangent;
  if (turns_) inscribed_ = Body::disk(body_.inscribed_radius());
  index_.reserve(constraints_.size());
  for (const Constraint& c : constraints_) {
    if (is_shaped(c, agent_.body))
      shaped_index_.emplace_back(c, body_);
    else
      index_.emplace_back(c, c.radius + margin_);
  }
  // Sorted by window start, so a check stops at the first window that starts
  // after the motion ends (stable: equal starts keep the caller's order).
  const auto by_start = [](const auto& a, const auto& b) { return a.t_from() < b.t_from(); };
  std::stable_sort(index_.begin(), index_.end(), by_start);
  std::stable_sort(shaped_index_.begin(), shaped_index_.end(), by_start);
  t_min_ = kInf;
  t_max_ = -kInf;
  const auto widen = [this](const auto& ci) {
    t_min_ = std::min(t_min_, ci.t_from());
    t_max_ = std::max(t_max_, ci.t_to());
  };
  for (const ConstraintIndex& ci : index_) widen(ci);
  for (const ShapedConstraintIndex& ci : shaped_index_) widen(ci);
  const std::size_t n = index_.size() + shaped_index_.size();
  if (lookup == ConstraintLookup::Grid || (lookup == ConstraintLookup::Auto && n >= kGridMinConstraints))
    grid_ = std::make_shared<const ConstraintGrid>(constraint_disks());
}

void MotionValidator::constraint_disks_near(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                                            std::vector<std::uint32_t>& ids) const {
  if (grid_) return grid_->query(lo, hi, t_lo, t_hi, ids);
  ids.resize(index_.size() + shaped_index_.size());
  std::iota(ids.begin(), ids.end(), 0U);
}

double MotionValidator::edge_heading(const Vec2& a, const Vec2& b) const {
  if (agent_.heading == HeadingMode::Fixed) return agent_.theta;
  if (a == b) return 0.0;
  const Vec2 d = b - a;
  return std::atan2(d.y(), d.x());
}

double MotionValidator::final_heading(const std::vector<Vec2>& polyline) const {
  for (std::size_t k = polyline.size(); k >= 2; --k)
    if (polyline[k - 1] != polyline[k - 2]) return edge_heading(polyline[k - 2], polyline[k - 1]);
  return edge_heading(Vec2::Zero(), Vec2::Zero());
}

bool MotionValidator::pose_clear(const Pose& q) const {
  if (!has_heading_) return world_->point_clear(body_, q.p);
  return world_->pose_clear(body_, q);
}

bool MotionValidator::motion_obstacle_free(const Pose& a, const Pose& b) const {
  if (!has_heading_) return world_->segment_clear(body_, a.p, b.p);
  return world_->motion_clear(body_, a, b);
}

bool MotionValidator::turn_clear(const Vec2& p, double from, double to) const {
  if (!turns_) return true;
  constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
  const double delta = std::remainder(to - from, kTwoPi);
  if (delta == 0.0) return true;
  return world_->motion_clear(body_, {p, from}, {p, from + delta});
}

bool MotionValidator::corner_clear(const Vec2& prev, const Vec2& at, const Vec2& next) const {
  if (!turns_ || prev == at || at == next) return true;
  return turn_clear(at, edge_heading(prev, at), edge_heading(at, next));
}

bool MotionValidator::point_clear(const Vec2& p) const {
  if (turns_) return world_->point_clear(*inscribed_, p);
  if (has_heading_) return world_->pose_clear(body_, {p, agent_.theta});
  return world_->point_clear(body_, p);
}

bool MotionValidator::segment_obstacle_free(const Vec2& a, const Vec2& b) const {
  if (!has_heading_) return world_->segment_clear(body_, a, b);
  const double h = edge_heading(a, b);
  return world_->motion_clear(body_, {a, h}, {b, h});
}

bool MotionValidator::motion_constraint_free(const Pose& a, double t_a, const Pose& b, double t_b) const {
  if (!has_constraints() || t_b < t_min_ || t_a > t_max_) return true;
  if (!disk_constraints_free(a.p, t_a, b.p, t_b)) return false;
  const Vec2 lo = a.p.cwiseMin(b.p);
  const Vec2 hi = a.p.cwiseMax(b.p);
  const auto clear = [&](const ShapedConstraintIndex& ci) { return keeps_clear(ci, lo, hi, a, t_a, b, t_b); };
  if (grid_) {
    for (std::uint32_t id : near_ids(*grid_, lo, hi, t_a, t_b))
      if (id >= index_.size() && !clear(shaped_index_[id - index_.size()])) return false;
    return true;
  }
  for (const ShapedConstraintIndex& ci : shaped_index_) {
    if (ci.t_from() > t_b) break;
    if (!clear(ci)) return false;
  }
  return true;
}

bool MotionValidator::motion_constraint_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const {
  if (shaped_index_.empty()) return disk_constraints_free(a, t_a, b, t_b);
  const double h = edge_heading(a, b);
  return motion_constraint_free(Pose{a, h}, t_a, Pose{b, h}, t_b);
}

bool MotionValidator::disk_constraints_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const {
  if (index_.empty() || t_b < t_min_ || t_a > t_max_) return true;
  const Vec2 lo = a.cwiseMin(b);
  const Vec2 hi = a.cwiseMax(b);
  const auto clear = [&](const ConstraintIndex& ci) { return keeps_clear(ci, lo, hi, a, t_a, b, t_b); };
  if (grid_) {
    for (std::uint32_t id : near_ids(*grid_, lo, hi, t_a, t_b)) {
      if (id >= index_.size()) break;  // the shaped ones follow
      if (!clear(index_[id])) return false;
    }
    return true;
  }
  for (const ConstraintIndex& ci : index_) {
    if (ci.t_from() > t_b) break;  // this and all later windows start after the motion
    if (!clear(ci)) return false;
  }
  return true;
}

bool MotionValidator::segment_constraint_free(const Vec2& a, const Vec2& b, double t_a) const {
  if (!has_constraints()) return true;
  return motion_constraint_free(a, t_a, b, t_a + (b - a).norm() / agent_.speed);
}

bool MotionValidator::segment_valid(const Vec2& a, const Vec2& b, double t_a) const {
  return segment_constraint_free(a, b, t_a) && segment_obstacle_free(a, b);
}

bool MotionValidator::arrival_valid(double t_arrive, double heading) const {
  if (at_goal_ == AtGoal::Vanish) return true;
  if (has_heading_) {
    const Pose parked{agent_.goal, agent_.heading == HeadingMode::Fixed ? agent_.theta : heading};
    return motion_constraint_free(parked, t_arrive, parked, kInf);
  }
  return motion_constraint_free(agent_.goal, t_arrive, agent_.goal, kInf);
}

bool MotionValidator::is_goal(const Vec2& p) const {
  const double scale = std::max(1.0, agent_.goal.cwiseAbs().maxCoeff());
  return (p - agent_.goal).norm() <= 1e-9 * scale;
}

std::vector<const ConstraintIndex*> MotionValidator::constraint_disks() const {
  std::vector<const ConstraintIndex*> out;
  out.reserve(index_.size() + shaped_index_.size());
  for (const ConstraintIndex& ci : index_) out.push_back(&ci);
  for (const ShapedConstraintIndex& ci : shaped_index_) out.push_back(&ci.bounding());
  return out;
}

bool MotionValidator::polyline_valid(const std::vector<Vec2>& polyline, double t0) const {
  if (polyline.empty()) throw std::invalid_argument("MotionValidator::polyline_valid: empty polyline");
  if (polyline.size() == 1 && !point_clear(polyline.front())) return false;
  double t = t0;
  for (std::size_t k = 0; k + 1 < polyline.size(); ++k) {
    if (!segment_valid(polyline[k], polyline[k + 1], t)) return false;
    if (k + 2 < polyline.size() && !corner_clear(polyline[k], polyline[k + 1], polyline[k + 2])) return false;
    t += (polyline[k + 1] - polyline[k]).norm() / agent_.speed;
  }
  const Vec2& last = polyline.back();
  if (at_goal_ == AtGoal::Park && is_goal(last)) return arrival_valid(t, final_heading(polyline));
  return true;
}

bool MotionValidator::trajectory_valid(const Trajectory& trajectory) const {
  if (const std::optional<std::string> problem = trajectory.check())
    throw std::invalid_argument("MotionValidator::trajectory_valid: " + *problem);
  const std::vector<TimedPoint>& pts = trajectory.points();
  // Disks ignore the headings: the disk formulas of the position checks.
  const auto pose = [](const TimedPoint& q) { return Pose{q.p, q.theta}; };
  if (!pose_clear(pose(pts.front()))) return false;
  // Before its first time stamp the agent waits at its first point.
  if (pts.front().t > 0.0 &&
      !motion_constraint_free(pose(pts.front()), 0.0, pose(pts.front()), pts.front().t))
    return false;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const Pose a = pose(pts[k]);
    const Pose b = pose(pts[k + 1]);
    if (!motion_constraint_free(a, pts[k].t, b, pts[k + 1].t) || !motion_obstacle_free(a, b)) return false;
  }
  const TimedPoint& last = pts.back();
  if (at_goal_ == AtGoal::Park && is_goal(last.p))
    return motion_constraint_free(pose(last), last.t, pose(last), kInf);
  return true;
}

}  // namespace cecbs
