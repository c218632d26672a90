// The grid of grid CBS: exact costs, blocked cells, allowed moves, reachability.
// The rules implemented are stated in grid_cbs.hpp ("The grid").

#include <algorithm>
#include <cmath>
#include <deque>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "cecbs/collision/disk_obstacle.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "grid_cbs_internal.hpp"

namespace cecbs {

double GridCost::value(double cell) const {
  return static_cast<double>(straight) * cell + static_cast<double>(diagonal) * std::numbers::sqrt2 * cell;
}

int compare(const GridCost& a, const GridCost& b) {
  // Sign of da + db sqrt(2) for integers da, db (counts below 2^62, so the
  // differences fit): exact, by comparing da^2 with 2 db^2 in 128 bits when the
  // signs differ and the value is too close to 0 for doubles to decide.
  const std::int64_t da = a.straight - b.straight;
  const std::int64_t db = a.diagonal - b.diagonal;
  if (da >= 0 && db >= 0) return (da > 0 || db > 0) ? 1 : 0;
  if (da <= 0 && db <= 0) return -1;
  // In doubles the value is off by less than 1e-3 for counts below 2^40.
  const double v = static_cast<double>(da) + static_cast<double>(db) * std::numbers::sqrt2;
  if (v > 1e-3) return 1;
  if (v < -1e-3) return -1;
  __extension__ using Int128 = __int128;  // __extension__: GCC/Clang builtin, quiet under -Wpedantic
  const Int128 lhs = static_cast<Int128>(da) * da;
  const Int128 rhs = 2 * static_cast<Int128>(db) * db;
  // da and db have opposite signs and are non-zero: da^2 == 2 db^2 is impossible.
  if (da > 0) return lhs > rhs ? 1 : -1;
  return lhs > rhs ? -1 : 1;
}

GridCost octile_cost(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return {std::max(dx, dy) - std::min(dx, dy), std::min(dx, dy)};
}

namespace {

// Cells that fit in `length`; the relative 1e-9 absorbs rounding (540 / 0.1).
double fitting_cells(double length, double cell) {
  return std::floor(length / cell + 1e-9);
}

// Index range [lo, hi] (clamped to [0, n - 1]) of cells that may meet [a, b] grown by `margin`.
std::pair<int, int> candidate_range(double a, double b, double margin, double origin, double cell, int n) {
  const double lo = std::floor((a - margin - origin) / cell) - 1.0;
  const double hi = std::ceil((b + margin - origin) / cell) + 1.0;
  return {static_cast<int>(std::clamp(lo, 0.0, static_cast<double>(n - 1))),
          static_cast<int>(std::clamp(hi, 0.0, static_cast<double>(n - 1)))};
}

}  // namespace

std::pair<double, double> GridCbsMap::dimensions(const Map& map, double cell) {
  return {fitting_cells(map.bounds.width(), cell), fitting_cells(map.bounds.height(), cell)};
}

GridCbsMap GridCbsMap::build(const Map& map, double cell, double clearance) {
  if (!std::isfinite(cell) || cell <= 0.0) {
    std::ostringstream msg;
    msg << "grid: cell must be finite and > 0 (got " << cell << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(clearance) || clearance < 0.0) {
    std::ostringstream msg;
    msg << "grid: clearance must be finite and >= 0 (got " << clearance << ")";
    throw std::invalid_argument(msg.str());
  }
  const auto [cols, rows] = dimensions(map, cell);
  if (!(cols >= 1 && rows >= 1 && cols * rows <= static_cast<double>(kMaxCells))) {
    std::ostringstream msg;
    msg << "grid: cell " << cell << " gives " << std::fixed << std::setprecision(0) << cols << " x " << rows
        << " cells";
    if (cols < 1 || rows < 1)
      msg << ", none inside the bounds; use a smaller cell";
    else
      msg << ", more than " << kMaxCells << "; use a larger cell";
    throw std::invalid_argument(msg.str());
  }
  GridCbsMap g;
  g.cols_ = static_cast<int>(cols);
  g.rows_ = static_cast<int>(rows);
  g.cell_ = cell;
  g.clearance_ = clearance;
  g.origin_ = map.bounds.min;
  g.free_.assign(static_cast<std::size_t>(g.cells()), 1);
  g.moves_.assign(static_cast<std::size_t>(g.cells()), 0);
  g.block_obstacle_cells(map);
  if (clearance > 0.0) g.block_inflated_cells(map);
  g.allow_moves();
  g.forbid_touching_moves(map);
  return g;
}

Vec2 GridCbsMap::centre(int idx) const {
  return {origin_.x() + (col(idx) + 0.5) * cell_, origin_.y() + (row(idx) + 0.5) * cell_};
}

std::optional<int> GridCbsMap::cell_of(const Vec2& p) const {
  auto axis = [this](double v, double origin, int n) -> std::optional<int> {
    const double u = (v - origin) / cell_;
    if (!(u >= 0.0) || u > n) return std::nullopt;
    return std::min(static_cast<int>(std::floor(u)), n - 1);  // the far side belongs to the last cell
  };
  const auto c = axis(p.x(), origin_.x(), cols_);
  const auto r = axis(p.y(), origin_.y(), rows_);
  if (!c || !r) return std::nullopt;
  return index(*c, *r);
}

int GridCbsMap::blocked_cells() const {
  return static_cast<int>(std::count(free_.begin(), free_.end(), std::uint8_t{0}));
}

namespace {

// Whether the closed obstacle meets the open cell [lo, lo + side]^2's interior.
bool reaches_into(const Obstacle& obstacle, const Vec2& lo, double side) {
  const Rect cell{lo, lo + Vec2(side, side)};
  switch (obstacle.kind()) {
    case Obstacle::Kind::Box: {
      // The closed rectangle [a, b] meets the open interval (lo, hi) iff a < hi and b > lo.
      const Rect& o = obstacle.box();
      return o.min.x() < cell.max.x() && o.max.x() > cell.min.x() && o.min.y() < cell.max.y() &&
             o.max.y() > cell.min.y();
    }
    case Obstacle::Kind::Circle:
      return cell.distance(obstacle.center()) < obstacle.radius();
    case Obstacle::Kind::Polygon:
      return convex_interiors_overlap(obstacle.vertices(), rect_polygon(cell));
  }
  return true;
}

}  // namespace

void GridCbsMap::block_obstacle_cells(const Map& map) {
  for (const Obstacle& obstacle : map.obstacles) {
    const Rect o = obstacle.bounding_box();
    const auto [c0, c1] = candidate_range(o.min.x(), o.max.x(), 0.0, origin_.x(), cell_, cols_);
    const auto [r0, r1] = candidate_range(o.min.y(), o.max.y(), 0.0, origin_.y(), cell_, rows_);
    for (int r = r0; r <= r1; ++r) {
      const double y_lo = origin_.y() + r * cell_;
      for (int c = c0; c <= c1; ++c) {
        const double x_lo = origin_.x() + c * cell_;
        if (reaches_into(obstacle, Vec2(x_lo, y_lo), cell_)) free_[static_cast<std::size_t>(index(c, r))] = 0;
      }
    }
  }
}

void GridCbsMap::block_inflated_cells(const Map& map) {
  const double r_body = clearance_;
  const Rect& b = map.bounds;
  for (int idx = 0; idx < cells(); ++idx) {
    const Vec2 p = centre(idx);
    // Closer than r to a side leaves the bounds; exactly r is in (check_scenario's rule).
    if (p.x() - b.min.x() < r_body || b.max.x() - p.x() < r_body || p.y() - b.min.y() < r_body ||
        b.max.y() - p.y() < r_body)
      free_[static_cast<std::size_t>(idx)] = 0;
  }
  for (const Obstacle& obstacle : map.obstacles) {
    const Rect o = obstacle.bounding_box();
    const auto [c0, c1] = candidate_range(o.min.x(), o.max.x(), r_body, origin_.x(), cell_, cols_);
    const auto [r0, r1] = candidate_range(o.min.y(), o.max.y(), r_body, origin_.y(), cell_, rows_);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (obstacle.distance(centre(index(c, r))) <= r_body)
          free_[static_cast<std::size_t>(index(c, r))] = 0;
  }
}

void GridCbsMap::allow_moves() {
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < cols_; ++c) {
      const int idx = index(c, r);
      if (!free(idx)) continue;
      std::uint8_t bits = 0;
      for (int d = 0; d < kDirections; ++d) {
        const int nc = c + kDx[d];
        const int nr = r + kDy[d];
        if (!in_grid(nc, nr) || !free(index(nc, nr))) continue;
        // No corner cutting: a diagonal needs both side cells free.
        if (diagonal(d) && (!free(index(nc, r)) || !free(index(c, nr)))) continue;
        bits = static_cast<std::uint8_t>(bits | (1U << d));
      }
      moves_[static_cast<std::size_t>(idx)] = bits;
    }
  }
}

void GridCbsMap::forbid_touching_moves(const Map& map) {
  // A move whose segment comes within the clearance of an obstacle has both end
  // centres within clearance + sqrt(2) cell of it, so these ranges hold them all.
  const double reach = clearance_ + 1.5 * cell_;
  for (const Obstacle& obstacle : map.obstacles) {
    const Rect o = obstacle.bounding_box();
    const auto [c0, c1] = candidate_range(o.min.x(), o.max.x(), reach, origin_.x(), cell_, cols_);
    const auto [r0, r1] = candidate_range(o.min.y(), o.max.y(), reach, origin_.y(), cell_, rows_);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int idx = index(c, r);
        std::uint8_t& bits = moves_[static_cast<std::size_t>(idx)];
        for (int d = 0; d < kDirections; ++d) {
          if (!((bits >> d) & 1U)) continue;
          if (capsule_touches_obstacle(centre(idx), centre(neighbour(idx, d)), clearance_, obstacle))
            bits = static_cast<std::uint8_t>(bits & ~(1U << d));
        }
      }
    }
  }
}

bool grid_reachable(const GridCbsMap& map, int from, int to) {
  if (!map.free(from) || !map.free(to)) return false;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(map.cells()), 0);
  std::deque<int> queue{from};
  seen[static_cast<std::size_t>(from)] = 1;
  while (!queue.empty()) {
    const int idx = queue.front();
    queue.pop_front();
    if (idx == to) return true;
    for (int d = 0; d < GridCbsMap::kDirections; ++d) {
      if (!map.can_move(idx, d)) continue;
      const int next = map.neighbour(idx, d);
      if (seen[static_cast<std::size_t>(next)]) continue;
      seen[static_cast<std::size_t>(next)] = 1;
      queue.push_back(next);
    }
  }
  return false;
}

GridCost grid_path_cost(const GridCbsMap& map, const GridPath& path) {
  GridCost cost;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int dc = std::abs(map.col(path[k]) - map.col(path[k - 1]));
    const int dr = std::abs(map.row(path[k]) - map.row(path[k - 1]));
    if (dc == 1 && dr == 1)
      ++cost.diagonal;
    else
      ++cost.straight;  // a straight move, or a wait (same cell)
  }
  return cost;
}

}  // namespace cecbs
