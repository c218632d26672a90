#include "motion_validator.hpp"

#include "space_time_index.hpp"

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

// An index's answer in this thread's scratch space (each check uses the ids
// before it asks again; `slot` keeps the own constraints' and the moving
// bodies' answers apart, as one check may hold both).
template <typename Query>
const std::vector<std::uint32_t>& near_ids(int slot, Query&& query) {
  thread_local std::vector<std::uint32_t> ids[2];
  std::vector<std::uint32_t>& out = ids[slot];
  out.clear();
  query(out);
  return out;
}

constexpr std::uint32_t kNoOwner = std::numeric_limits<std::uint32_t>::max();

// The own constraints' disks in an index of their own: cells about as wide as
// the largest disk or an RRT* step of this body, slabs the time to cross one.
std::shared_ptr<const SpaceTimeIndex> index_of(const std::vector<const ConstraintIndex*>& disks,
                                               double body_radius, double speed) {
  Rect region{disks.front()->window_box().min, disks.front()->window_box().max};
  double radius = 0.0;
  for (const ConstraintIndex* d : disks) {
    region.min = region.min.cwiseMin(d->window_box().min);
    region.max = region.max.cwiseMax(d->window_box().max);
    radius = std::max(radius, d->radius());
  }
  const double extent = (region.max - region.min).maxCoeff();
  const double cell = std::max({radius, 4.0 * body_radius, 1e-9 * (1.0 + extent)});
  auto index = std::make_shared<SpaceTimeIndex>(region, cell, cell / speed);
  for (std::size_t i = 0; i < disks.size(); ++i)
    index->insert(static_cast<std::uint32_t>(i), disks[i]->path().points(), disks[i]->t_from(),
                  disks[i]->t_to(), disks[i]->radius());
  return index;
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

// The constraints with a car's path (arcs) as the checks here take it:
// chords within MovingBodies::kCarChordRadii of the other body's covering
// radius (chorded), the body and the radius grown by as much.
std::vector<Constraint> straightened(std::vector<Constraint> constraints) {
  for (Constraint& c : constraints) {
    if (!c.path.follows_arcs()) continue;
    const double slack = MovingBodies::kCarChordRadii * (c.body ? c.body->bounding_radius() : c.radius);
    if (!(slack > 0.0)) continue;
    c.path = chorded(c.path, slack);
    if (c.body) c.body = c.body->inflated(slack);
    c.radius += slack;
  }
  return constraints;
}

}  // namespace

MotionValidator::MotionValidator(const CollisionWorld& world, const Agent& agent,
                                 std::vector<Constraint> constraints, double margin, AtGoal at_goal,
                                 ConstraintLookup lookup, const MovingBodies* others, int self)
    : world_(&world),
      agent_(agent),
      body_(agent.body.inflated(checked_margin(margin))),
      constraints_(straightened(std::move(constraints))),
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
  if (n > 0 &&
      (lookup == ConstraintLookup::Grid || (lookup == ConstraintLookup::Auto && n >= kGridMinConstraints))) {
    std::vector<const ConstraintIndex*> disks;
    own_disks_near(Vec2::Zero(), Vec2::Zero(), 0.0, kInf, disks);  // all of them, in id order
    grid_ = index_of(disks, body_.bounding_radius(), agent_.speed);
  }
  if (others) {
    others_ = others;
    self_ = self;
    const bool self_in =
        self >= 0 && static_cast<std::size_t>(self) < others->size() && others->trajectory(self) != nullptr;
    others_count_ = others->count() - (self_in ? 1 : 0);
    others_shaped_ = !agent_.body.is_disk();
    for (std::size_t j = 0; j < others->size() && !others_shaped_; ++j)
      others_shaped_ = !others->check_body(static_cast<int>(j)).is_disk();
    // The index grows each body by its own bounding radius; the query by this
    // one's, with the margin and the shaped checks' slack to spare.
    others_grow_ = std::max(agent_.body.bounding_radius() + margin_, body_.bounding_radius()) * (1.0 + 1e-5) +
                   1e-5 * std::max(1.0, body_.bounding_radius());
    other_disks_.resize(others->size());
    if (others_shaped_) other_shaped_.resize(others->size());
  }
}

MotionValidator::~MotionValidator() = default;
MotionValidator::MotionValidator(MotionValidator&&) noexcept = default;

const ConstraintIndex& MotionValidator::other_disk(std::uint32_t j) const {
  const int agent = static_cast<int>(j);
  if (!agent_.body.is_disk() || !others_->check_body(agent).is_disk()) return other_shaped(j).bounding();
  std::unique_ptr<ConstraintIndex>& d = other_disks_[j];
  if (!d) {
    // trajectory_constraint's radius (the sum of the bounding radii) with the margin.
    const double radius =
        agent_.body.bounding_radius() + others_->check_body(agent).bounding_radius() + margin_;
    d = std::make_unique<ConstraintIndex>(others_->path(agent), radius);
  }
  return *d;
}

const ShapedConstraintIndex& MotionValidator::other_shaped(std::uint32_t j) const {
  std::unique_ptr<ShapedConstraintIndex>& d = other_shaped_[j];
  const int agent = static_cast<int>(j);
  if (!d)
    d = std::make_unique<ShapedConstraintIndex>(others_->path(agent), others_->check_body(agent), body_);
  return *d;
}

bool MotionValidator::others_free(const Pose& a, double t_a, const Pose& b, double t_b) const {
  if (others_count_ == 0) return true;
  const Vec2 lo = a.p.cwiseMin(b.p);
  const Vec2 hi = a.p.cwiseMax(b.p);
  for (const std::uint32_t j :
       near_ids(1, [&](auto& out) { others_->near(lo, hi, others_grow_, t_a, t_b, self_, out); })) {
    const bool shaped = !agent_.body.is_disk() || !others_->check_body(static_cast<int>(j)).is_disk();
    if (shaped ? !keeps_clear(other_shaped(j), lo, hi, a, t_a, b, t_b)
               : !keeps_clear(other_disk(j), lo, hi, a.p, t_a, b.p, t_b))
      return false;
  }
  return true;
}

void MotionValidator::own_disks_near(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                                     std::vector<const ConstraintIndex*>& out) const {
  const auto disk = [this](std::uint32_t id) -> const ConstraintIndex* {
    return id < index_.size() ? &index_[id] : &shaped_index_[id - index_.size()].bounding();
  };
  if (!grid_) {
    for (std::uint32_t id = 0; id < index_.size() + shaped_index_.size(); ++id) out.push_back(disk(id));
    return;
  }
  for (const std::uint32_t id :
       near_ids(0, [&](auto& ids) { grid_->owners_near(lo, hi, 0.0, t_lo, t_hi, kNoOwner, ids); }))
    out.push_back(disk(id));
}

void MotionValidator::disks_near(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi,
                                 std::vector<const ConstraintIndex*>& out) const {
  out.clear();
  own_disks_near(lo, hi, t_lo, t_hi, out);
  if (others_count_ == 0) return;
  for (const std::uint32_t j :
       near_ids(1, [&](auto& ids) { others_->near(lo, hi, others_grow_, t_lo, t_hi, self_, ids); }))
    out.push_back(&other_disk(j));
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
  if (!has_constraints()) return true;
  if (!(t_b < t_min_ || t_a > t_max_)) {
    if (!disk_constraints_free(a.p, t_a, b.p, t_b)) return false;
    const Vec2 lo = a.p.cwiseMin(b.p);
    const Vec2 hi = a.p.cwiseMax(b.p);
    const auto clear = [&](const ShapedConstraintIndex& ci) {
      return keeps_clear(ci, lo, hi, a, t_a, b, t_b);
    };
    if (grid_) {
      for (const std::uint32_t id :
           near_ids(0, [&](auto& ids) { grid_->owners_near(lo, hi, 0.0, t_a, t_b, kNoOwner, ids); }))
        if (id >= index_.size() && !clear(shaped_index_[id - index_.size()])) return false;
    } else {
      for (const ShapedConstraintIndex& ci : shaped_index_) {
        if (ci.t_from() > t_b) break;
        if (!clear(ci)) return false;
      }
    }
  }
  return others_free(a, t_a, b, t_b);
}

bool MotionValidator::motion_constraint_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const {
  if (shaped_index_.empty() && !others_shaped_)
    return disk_constraints_free(a, t_a, b, t_b) && others_free(Pose{a, 0.0}, t_a, Pose{b, 0.0}, t_b);
  const double h = edge_heading(a, b);
  return motion_constraint_free(Pose{a, h}, t_a, Pose{b, h}, t_b);
}

bool MotionValidator::disk_constraints_free(const Vec2& a, double t_a, const Vec2& b, double t_b) const {
  if (index_.empty() || t_b < t_min_ || t_a > t_max_) return true;
  const Vec2 lo = a.cwiseMin(b);
  const Vec2 hi = a.cwiseMax(b);
  const auto clear = [&](const ConstraintIndex& ci) { return keeps_clear(ci, lo, hi, a, t_a, b, t_b); };
  if (grid_) {
    for (const std::uint32_t id :
         near_ids(0, [&](auto& ids) { grid_->owners_near(lo, hi, 0.0, t_a, t_b, kNoOwner, ids); }))
      if (id < index_.size() && !clear(index_[id])) return false;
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
