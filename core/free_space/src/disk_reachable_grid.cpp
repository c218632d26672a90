// DiskReachableGrid: clear cells by 2-D prefix sums of the obstacles' grown
// bounding boxes, their 4-connected components, and the attachment of a query point to
// a clear cell next to it (disk_reachable_grid.hpp states what is guaranteed).

#include "disk_reachable_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cecbs/free_space/cell_components.hpp"
#include "disk_free_space.hpp"

namespace cecbs {

namespace {

// Cell edges along one axis: edge i at origin + side * i, cells 0 .. n - 1. Both
// neighbours of an edge use this one value, so two cells that share a side
// share it exactly.
struct Axis {
  double origin = 0.0;
  double side = 1.0;
  int n = 1;

  double edge(int i) const { return origin + side * i; }
  // floor((v - origin) / side), clamped to [-1, n].
  int estimate(double v) const {
    const double u = std::floor((v - origin) / side);
    return u < -1.0 ? -1 : (u > n ? n : static_cast<int>(u));
  }
  // The first cell whose upper edge is >= v (n if none).
  int first_reaching(double v) const {
    int i = std::max(0, estimate(v) - 1);
    while (i < n && edge(i + 1) < v) ++i;
    while (i > 0 && edge(i) >= v) --i;
    return i;
  }
  // The last cell whose lower edge is <= v (-1 if none).
  int last_from(double v) const {
    int i = std::min(n - 1, estimate(v) + 1);
    while (i >= 0 && edge(i) > v) --i;
    while (i + 1 < n && edge(i + 1) <= v) ++i;
    return i;
  }
  // Clear along this axis: the cell lies within [lo, hi].
  std::vector<std::uint8_t> inside(double lo, double hi) const {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = edge(i) >= lo && edge(i + 1) <= hi;
    return out;
  }
};

// Far above the rounding of coordinates, sums and distances of the map's size.
double margin_of(const Rect& bounds, double radius) {
  return 1e-9 * std::max({std::abs(bounds.min.x()), std::abs(bounds.min.y()), std::abs(bounds.max.x()),
                          std::abs(bounds.max.y()), bounds.width(), bounds.height(), radius});
}

// FreeSpace rejects what comes closer than its radius minus a slack of at most
// 1e-9 max(1, longer side) (disk_free_space.hpp): this radius makes what it
// accepts keep at least r + margin.
double segment_radius(const Rect& bounds, double radius) {
  return radius + margin_of(bounds, radius) + 1e-9 * std::max({1.0, bounds.width(), bounds.height()});
}

double cell_side(const Rect& bounds, double radius, std::size_t budget) {
  const double w = bounds.width(), h = bounds.height();
  const double b = static_cast<double>(budget);
  double side = std::max({radius / 2.0, std::sqrt(w * h / b), std::max(w, h) / b});
  while (std::ceil(w / side) * std::ceil(h / side) > b) side *= 1.05;
  return side;
}

}  // namespace

struct DiskReachableGrid::Impl {
  Impl(const Map& m, double radius)
      : map(m), r(radius), margin(margin_of(m.bounds, radius)), fs(map, segment_radius(m.bounds, radius)) {
    const double side = cell_side(map.bounds, r, cell_budget(map.obstacles.size()));
    x = {map.bounds.min.x(), side, std::max(1, static_cast<int>(std::ceil(map.bounds.width() / side)))};
    y = {map.bounds.min.y(), side, std::max(1, static_cast<int>(std::ceil(map.bounds.height() / side)))};
    label = free_cell_labels(blocked_cells(), static_cast<std::size_t>(x.n));
  }

  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(x.n) + static_cast<std::size_t>(ix);
  }
  std::vector<std::uint8_t> blocked_cells() const;
  int attach(const Vec2& p, std::optional<disk_path::Scratch>& scratch) const;

  Map map;
  double r;
  double margin;
  disk_path::FreeSpace fs;  // the attachment segments, keeping r + margin
  Axis x, y;
  std::vector<int> label;  // component of each clear cell, -1 if not clear
};

std::vector<std::uint8_t> DiskReachableGrid::Impl::blocked_cells() const {
  // count[c] = obstacles whose bounding box grown by r + margin meets cell c:
  // +1 / -1 at the corners of each obstacle's cell range, then 2-D prefix sums.
  // A cell clear of every grown bounding box is clear of every grown obstacle,
  // which lies inside it.
  const double reach = r + margin;
  const std::size_t w = static_cast<std::size_t>(x.n) + 1;
  std::vector<std::int32_t> count(w * (static_cast<std::size_t>(y.n) + 1), 0);
  auto at = [&](int ix, int iy) -> std::int32_t& {
    return count[static_cast<std::size_t>(iy) * w + static_cast<std::size_t>(ix)];
  };
  for (const Obstacle& obstacle : map.obstacles) {
    const Rect o = obstacle.bounding_box();
    const int x0 = x.first_reaching(o.min.x() - reach), x1 = x.last_from(o.max.x() + reach);
    const int y0 = y.first_reaching(o.min.y() - reach), y1 = y.last_from(o.max.y() + reach);
    if (x0 > x1 || y0 > y1) continue;
    ++at(x0, y0);
    --at(x1 + 1, y0);
    --at(x0, y1 + 1);
    ++at(x1 + 1, y1 + 1);
  }
  for (int iy = 0; iy < y.n; ++iy)
    for (int ix = 0; ix < x.n; ++ix) {
      if (ix > 0) at(ix, iy) += at(ix - 1, iy);
      if (iy > 0) at(ix, iy) += at(ix, iy - 1);
      if (ix > 0 && iy > 0) at(ix, iy) -= at(ix - 1, iy - 1);
    }
  const Rect& b = map.bounds;
  const std::vector<std::uint8_t> in_x = x.inside(b.min.x() + reach, b.max.x() - reach);
  const std::vector<std::uint8_t> in_y = y.inside(b.min.y() + reach, b.max.y() - reach);
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(x.n) * static_cast<std::size_t>(y.n));
  for (int iy = 0; iy < y.n; ++iy)
    for (int ix = 0; ix < x.n; ++ix)
      blocked[index(ix, iy)] =
          at(ix, iy) > 0 || !in_x[static_cast<std::size_t>(ix)] || !in_y[static_cast<std::size_t>(iy)];
  return blocked;
}

// The component p attaches to, -1 if none: its own cell when p lies in it, else
// a clear cell of the 3 x 3 block around it reached by a free segment.
int DiskReachableGrid::Impl::attach(const Vec2& p, std::optional<disk_path::Scratch>& scratch) const {
  if (!p.allFinite()) return -1;
  const int cx = std::clamp(x.estimate(p.x()), 0, x.n - 1), cy = std::clamp(y.estimate(p.y()), 0, y.n - 1);
  auto box = [&](int ix, int iy) {
    return Rect{Vec2(x.edge(ix), y.edge(iy)), Vec2(x.edge(ix + 1), y.edge(iy + 1))};
  };
  if (label[index(cx, cy)] >= 0 && box(cx, cy).contains(p)) return label[index(cx, cy)];
  for (int iy = std::max(0, cy - 1); iy <= std::min(y.n - 1, cy + 1); ++iy)
    for (int ix = std::max(0, cx - 1); ix <= std::min(x.n - 1, cx + 1); ++ix) {
      const int l = label[index(ix, iy)];
      if (l < 0) continue;
      if (!scratch) scratch.emplace(map.obstacles.size());
      if (fs.segment_free(p, box(ix, iy).clamp(p), *scratch)) return l;
    }
  return -1;
}

DiskReachableGrid::DiskReachableGrid(const Map& map, double radius) {
  if (!std::isfinite(radius) || radius <= 0.0) {
    std::ostringstream msg;
    msg << "DiskReachableGrid: radius must be finite and > 0 (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  const Rect& b = map.bounds;
  if (!b.min.allFinite() || !b.max.allFinite() || !(b.min.x() < b.max.x()) || !(b.min.y() < b.max.y()))
    throw std::invalid_argument("DiskReachableGrid: the bounds must be finite with min < max");
  impl_ = std::make_unique<Impl>(map, radius);
}

DiskReachableGrid::~DiskReachableGrid() = default;
DiskReachableGrid::DiskReachableGrid(DiskReachableGrid&&) noexcept = default;
DiskReachableGrid& DiskReachableGrid::operator=(DiskReachableGrid&&) noexcept = default;

std::size_t DiskReachableGrid::cell_budget(std::size_t obstacles) {
  constexpr std::size_t kLeast = std::size_t{4} << 20, kMost = std::size_t{16} << 20;
  return std::clamp(obstacles <= kMost / 16 ? 16 * obstacles : kMost, kLeast, kMost);
}

bool DiskReachableGrid::connected(const Vec2& a, const Vec2& b) const {
  std::optional<disk_path::Scratch> scratch;
  const int la = impl_->attach(a, scratch);
  return la >= 0 && impl_->attach(b, scratch) == la;
}

double DiskReachableGrid::radius() const {
  return impl_->r;
}
double DiskReachableGrid::cell() const {
  return impl_->x.side;
}
int DiskReachableGrid::nx() const {
  return impl_->x.n;
}
int DiskReachableGrid::ny() const {
  return impl_->y.n;
}
bool DiskReachableGrid::clear(int ix, int iy) const {
  return impl_->label[impl_->index(ix, iy)] >= 0;
}

}  // namespace cecbs
