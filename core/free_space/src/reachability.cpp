#include "cecbs/free_space/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cecbs/free_space/cell_components.hpp"

namespace cecbs {

namespace {

// Tolerance that keeps every "blocked" decision strictly on the non-free side:
// rounding in the corner coordinates and distances is far below 1e-9 of the
// map's scale (cells beyond the bounds reach at most one cell further out).
double blocking_tolerance(const Rect& bounds, double radius) {
  const double scale = std::max({std::abs(bounds.min.x()), std::abs(bounds.min.y()), std::abs(bounds.max.x()),
                                 std::abs(bounds.max.y()), bounds.width(), bounds.height(), radius});
  return 1e-9 * scale;
}

int clamp_index(double u, int n) {
  if (!(u >= 0.0)) return 0;
  if (u >= static_cast<double>(n)) return n - 1;
  return static_cast<int>(std::floor(u));
}

}  // namespace

FreeSpaceGrid::FreeSpaceGrid(const Map& map, double radius, double cell)
    : origin_(map.bounds.min), cell_(cell) {
  if (!std::isfinite(radius) || radius <= 0.0) {
    std::ostringstream msg;
    msg << "FreeSpaceGrid: radius must be finite and > 0 (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(cell) || cell <= 0.0) {
    std::ostringstream msg;
    msg << "FreeSpaceGrid: cell must be finite and > 0 (got " << cell << ")";
    throw std::invalid_argument(msg.str());
  }
  const double cx = std::ceil(map.bounds.width() / cell);
  const double cy = std::ceil(map.bounds.height() / cell);
  if (!(cx * cy <= static_cast<double>(kMaxCells))) {
    std::ostringstream msg;
    msg << "FreeSpaceGrid: cell " << cell << " gives " << cx << " x " << cy << " cells (at most " << kMaxCells
        << ")";
    throw std::invalid_argument(msg.str());
  }
  nx_ = std::max(1, static_cast<int>(cx));
  ny_ = std::max(1, static_cast<int>(cy));
  blocked_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  const double tol = blocking_tolerance(map.bounds, radius);
  block_out_of_bounds(map.bounds, radius, tol);
  for (const Obstacle& obstacle : map.obstacles) block_obstacle(obstacle, radius, tol);
  label_components();
}

void FreeSpaceGrid::block_out_of_bounds(const Rect& bounds, double radius, double tol) {
  // Free needs min + r <= p <= max - r on each axis (contact with the bounds is
  // allowed), so a cell is outside F if it lies wholly beyond one of these lines.
  for (int iy = 0; iy < ny_; ++iy) {
    const double y0 = origin_.y() + cell_ * iy;
    const double y1 = y0 + cell_;
    for (int ix = 0; ix < nx_; ++ix) {
      const double x0 = origin_.x() + cell_ * ix;
      const double x1 = x0 + cell_;
      const bool out = x1 < bounds.min.x() + radius - tol || x0 > bounds.max.x() - radius + tol ||
                       y1 < bounds.min.y() + radius - tol || y0 > bounds.max.y() - radius + tol;
      if (out) blocked_[index(ix, iy)] = 1;
    }
  }
}

void FreeSpaceGrid::block_obstacle(const Obstacle& obstacle, double radius, double tol) {
  // The obstacle inflated by r is the closed set { p : distance(p, obstacle) <= r }
  // (a rounded rectangle, a disk of radius R + r, or a rounded polygon); p
  // inside it touches the obstacle. It is convex because the obstacle is, so a
  // cell lies in it iff its four corners do. It lies within the bounding box
  // grown by r, which limits the cells to look at.
  const double limit = radius - tol;
  if (limit <= 0.0) return;
  const Rect box = obstacle.bounding_box();
  const int ix0 = clamp_index((box.min.x() - radius - origin_.x()) / cell_, nx_);
  const int ix1 = clamp_index((box.max.x() + radius - origin_.x()) / cell_, nx_);
  const int iy0 = clamp_index((box.min.y() - radius - origin_.y()) / cell_, ny_);
  const int iy1 = clamp_index((box.max.y() + radius - origin_.y()) / cell_, ny_);
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Vec2 c0 = origin_ + Vec2(cell_ * ix, cell_ * iy);
      const Vec2 c1 = c0 + Vec2(cell_, cell_);
      const bool inside = obstacle.distance(c0) <= limit && obstacle.distance(c1) <= limit &&
                          obstacle.distance(Vec2(c0.x(), c1.y())) <= limit &&
                          obstacle.distance(Vec2(c1.x(), c0.y())) <= limit;
      if (inside) blocked_[index(ix, iy)] = 1;
    }
  }
}

void FreeSpaceGrid::label_components() {
  label_ = free_cell_labels(blocked_, static_cast<std::size_t>(nx_), CellNeighbours::SidesAndCorners);
}

std::pair<int, int> FreeSpaceGrid::cell_of(const Vec2& p) const {
  return {clamp_index((p.x() - origin_.x()) / cell_, nx_), clamp_index((p.y() - origin_.y()) / cell_, ny_)};
}

bool FreeSpaceGrid::maybe_connected(const Vec2& a, const Vec2& b) const {
  const auto [ax, ay] = cell_of(a);
  const auto [bx, by] = cell_of(b);
  const int la = label_[index(ax, ay)];
  const int lb = label_[index(bx, by)];
  // A blocked cell holds no free point, so a point in it has no free path at all.
  return la >= 0 && la == lb;
}

double default_reachability_cell(const Map& map, double radius) {
  const double w = map.bounds.width();
  const double h = map.bounds.height();
  constexpr double kTargetCells = 4e6;
  // Bounding each side's count and the area's keeps nx * ny below 3 * kTargetCells.
  return std::max({radius / 4.0, std::sqrt(w * h / kTargetCells), std::max(w, h) / kTargetCells});
}

std::vector<int> unreachable_agents(const Scenario& scenario, const TerminationCondition& stop) {
  std::map<double, FreeSpaceGrid> grids;  // one grid per distinct radius
  std::vector<int> out;
  for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
    const Agent& agent = scenario.agents[k];
    // A disk's free space is F above. Any other body contains its inscribed
    // disk at every heading, so the positions it can reach lie in that disk's F
    // (an over-approximation): unreachable for the disk is unreachable for it.
    // (A bounding disk would shrink F, and "unreachable" would not be certain.)
    const double r = agent.body.inscribed_radius();
    auto it = grids.find(r);
    if (it == grids.end() && stop.should_stop()) break;
    if (it == grids.end())
      it = grids.emplace(r, FreeSpaceGrid(scenario.map, r, default_reachability_cell(scenario.map, r))).first;
    if (!it->second.maybe_connected(agent.start, agent.goal)) out.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace cecbs
