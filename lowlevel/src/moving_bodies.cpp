#include "cecbs/lowlevel/moving_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "space_time_index.hpp"

namespace cecbs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Cells of this many covering radii: an RRT* step (4 R by default) then
// meets about four cells, and a body's disk one to four.
constexpr double kCellRadii = 4.0;

std::unique_ptr<SpaceTimeIndex> make_index(const std::vector<Agent>& agents, const Rect& region) {
  double radius = 0.0;
  double speed = 0.0;
  for (const Agent& a : agents) {
    if (!(a.speed > 0.0) || !std::isfinite(a.speed)) {
      std::ostringstream msg;
      msg << "MovingBodies: agent '" << a.name << "' speed must be finite and > 0 (got " << a.speed << ")";
      throw std::invalid_argument(msg.str());
    }
    radius = std::max(radius, a.body.bounding_radius());
    speed = std::max(speed, a.speed);
  }
  const double extent = std::max(region.width(), region.height());
  const double cell = radius > 0.0 ? kCellRadii * radius : std::max(extent, 1.0) / SpaceTimeIndex::kMaxCells;
  return std::make_unique<SpaceTimeIndex>(region, cell, speed > 0.0 ? cell / speed : 1.0);
}

}  // namespace

MovingBodies::MovingBodies(const std::vector<Agent>& agents, const Rect& region, AtGoal at_goal)
    : entries_(agents.size()), index_(make_index(agents, region)), at_goal_(at_goal) {
  bodies_.reserve(agents.size());
  for (const Agent& a : agents) bodies_.push_back(a.body);
  check_bodies_ = bodies_;
}

MovingBodies::~MovingBodies() = default;

void MovingBodies::set(int agent, std::shared_ptr<const Trajectory> trajectory) {
  Entry& e = entries_.at(static_cast<std::size_t>(agent));
  if (!trajectory) throw std::invalid_argument("MovingBodies::set: null trajectory");
  if (const std::optional<std::string> problem = trajectory->check())
    throw std::invalid_argument("MovingBodies::set: " + *problem);
  erase(agent);
  // The window of trajectory_constraint: from the first time on, and for
  // ever (parked) or until the arrival (gone).
  const double t_from = std::max(0.0, trajectory->start_time());
  const double t_to = at_goal_ == AtGoal::Park ? kInf : std::max(t_from, trajectory->end_time());
  const Body& body = bodies_[static_cast<std::size_t>(agent)];
  const double slack = trajectory->follows_arcs() ? kCarChordRadii * body.bounding_radius() : 0.0;
  e.path = std::make_shared<const ConstraintPath>(slack > 0.0 ? chorded(*trajectory, slack) : *trajectory,
                                                  t_from, t_to, "MovingBodies::set");
  e.trajectory = std::move(trajectory);
  check_bodies_[static_cast<std::size_t>(agent)] = slack > 0.0 ? body.inflated(slack) : body;
  const auto owner = static_cast<std::uint32_t>(agent);
  index_->insert(owner, e.path->points(), t_from, t_to, body.bounding_radius() + slack);
  ++count_;
}

void MovingBodies::erase(int agent) {
  Entry& e = entries_.at(static_cast<std::size_t>(agent));
  if (!e.trajectory) return;
  index_->remove(static_cast<std::uint32_t>(agent));
  e = Entry{};
  check_bodies_[static_cast<std::size_t>(agent)] = bodies_[static_cast<std::size_t>(agent)];
  --count_;
}

void MovingBodies::near(const Vec2& lo, const Vec2& hi, double grow, double t_lo, double t_hi, int except,
                        std::vector<std::uint32_t>& out) const {
  const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  index_->owners_near(lo, hi, grow, t_lo, t_hi, except < 0 ? none : static_cast<std::uint32_t>(except), out);
}

}  // namespace cecbs
