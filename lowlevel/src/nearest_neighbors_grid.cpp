#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "nearest_neighbors.hpp"

namespace cecbs {

namespace {

constexpr std::size_t kLinearBelow = 64;           // a linear scan beats the ring search for tiny sets
constexpr double kMaxBuckets = 4.0 * 1024 * 1024;  // the cell grows rather than allocate more buckets

bool finite_rect(const Rect& r) {
  return std::isfinite(r.min.x()) && std::isfinite(r.min.y()) && std::isfinite(r.max.x()) &&
         std::isfinite(r.max.y()) && r.min.x() <= r.max.x() && r.min.y() <= r.max.y();
}

}  // namespace

BucketGridNeighbors::BucketGridNeighbors(const Rect& region, double cell)
    : cell_(cell), inv_cell_(1.0 / cell) {
  if (!std::isfinite(cell) || cell <= 0.0) {
    std::ostringstream msg;
    msg << "BucketGridNeighbors: cell must be finite and > 0 (got " << cell << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!finite_rect(region)) {
    std::ostringstream msg;
    msg << "BucketGridNeighbors: region must be finite with min <= max (got [" << region.min.x() << ", "
        << region.max.x() << "] x [" << region.min.y() << ", " << region.max.y() << "])";
    throw std::invalid_argument(msg.str());
  }
  rebuild(region);
}

int BucketGridNeighbors::cell_x(double x) const {
  // Clamp in floating point first: a far query must not overflow the int.
  const double f = std::floor((x - region_.min.x()) * inv_cell_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

int BucketGridNeighbors::cell_y(double y) const {
  const double f = std::floor((y - region_.min.y()) * inv_cell_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

void BucketGridNeighbors::rebuild(const Rect& region) {
  region_ = region;
  const auto count = [&](double extent) { return std::max(1.0, std::ceil(extent * inv_cell_)); };
  while (count(region_.width()) * count(region_.height()) > kMaxBuckets) {
    cell_ *= 2.0;
    inv_cell_ = 1.0 / cell_;
  }
  nx_ = static_cast<int>(count(region_.width()));
  ny_ = static_cast<int>(count(region_.height()));
  buckets_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), {});
  occ_x0_ = nx_;
  occ_x1_ = -1;
  occ_y0_ = ny_;
  occ_y1_ = -1;
  const std::vector<Vec2> points = std::move(points_);
  points_.clear();
  for (const Vec2& p : points) add(p);
}

void BucketGridNeighbors::clear() {
  points_.clear();
  rebuild(region_);
}

void BucketGridNeighbors::add(const Vec2& p) {
  if (!region_.contains(p)) {
    // Grow the extent (by a margin, so a run of outside points rebuilds rarely).
    const Vec2 pad(4.0 * cell_, 4.0 * cell_);
    rebuild({region_.min.cwiseMin(p - pad), region_.max.cwiseMax(p + pad)});
  }
  const int ix = cell_x(p.x());
  const int iy = cell_y(p.y());
  const auto id = static_cast<std::uint32_t>(points_.size());
  buckets_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix)]
      .push_back({p.x(), p.y(), id});
  points_.push_back(p);
  occ_x0_ = std::min(occ_x0_, ix);
  occ_x1_ = std::max(occ_x1_, ix);
  occ_y0_ = std::min(occ_y0_, iy);
  occ_y1_ = std::max(occ_y1_, iy);
}

void BucketGridNeighbors::within(const Vec2& q, double radius, std::vector<Neighbor>& out) const {
  out.clear();
  if (points_.empty()) return;
  const double r2 = radius * radius;
  const int x0 = std::max(cell_x(q.x() - radius), occ_x0_);
  const int x1 = std::min(cell_x(q.x() + radius), occ_x1_);
  const int y0 = std::max(cell_y(q.y() - radius), occ_y0_);
  const int y1 = std::min(cell_y(q.y() + radius), occ_y1_);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      for (const Entry& e : bucket(ix, iy)) {
        const double dx = e.x - q.x();
        const double dy = e.y - q.y();
        const double d2 = dx * dx + dy * dy;
        if (d2 <= r2) out.push_back({e.id, d2});
      }
    }
  }
}

void BucketGridNeighbors::scan_ring(const Vec2& q, int cx, int cy, int k, double& best_d2,
                                    std::uint32_t& best) const {
  const auto visit = [&](int ix, int iy) {
    for (const Entry& e : bucket(ix, iy)) {
      const double dx = e.x - q.x();
      const double dy = e.y - q.y();
      const double d2 = dx * dx + dy * dy;
      if (d2 < best_d2 || (d2 == best_d2 && e.id < best)) {
        best_d2 = d2;
        best = e.id;
      }
    }
  };
  const int x0 = std::max(cx - k, occ_x0_);
  const int x1 = std::min(cx + k, occ_x1_);
  const int y0 = std::max(cy - k, occ_y0_);
  const int y1 = std::min(cy + k, occ_y1_);
  if (k == 0) {
    visit(cx, cy);
    return;
  }
  // Top and bottom rows of the ring, then the left and right columns between them.
  if (cy - k >= occ_y0_)
    for (int ix = x0; ix <= x1; ++ix) visit(ix, cy - k);
  if (cy + k <= occ_y1_)
    for (int ix = x0; ix <= x1; ++ix) visit(ix, cy + k);
  const int ya = std::max(cy - k + 1, y0);
  const int yb = std::min(cy + k - 1, y1);
  if (cx - k >= occ_x0_)
    for (int iy = ya; iy <= yb; ++iy) visit(cx - k, iy);
  if (cx + k <= occ_x1_)
    for (int iy = ya; iy <= yb; ++iy) visit(cx + k, iy);
}

std::size_t BucketGridNeighbors::nearest(const Vec2& q) const {
  if (points_.empty()) throw std::logic_error("BucketGridNeighbors::nearest: the set is empty");
  if (points_.size() < kLinearBelow) return nearest_by_scan(points_, q);
  // Every point lies in the occupied bucket range, so q is clamped into it.
  const int cx = std::clamp(cell_x(q.x()), occ_x0_, occ_x1_);
  const int cy = std::clamp(cell_y(q.y()), occ_y0_, occ_y1_);
  double best_d2 = std::numeric_limits<double>::infinity();
  std::uint32_t best = 0;
  const double slack = 1e-9 * cell_;  // bucket assignment and bucket edges may differ by rounding
  for (int k = 0;; ++k) {
    scan_ring(q, cx, cy, k, best_d2, best);
    // Unscanned points lie beyond a side of the (2k+1)^2 block that is not at
    // the edge of the occupied range; their distance is at least q's distance
    // to that side.
    double d_min = std::numeric_limits<double>::infinity();
    if (cx - k > occ_x0_) d_min = std::min(d_min, q.x() - (region_.min.x() + (cx - k) * cell_));
    if (cx + k < occ_x1_) d_min = std::min(d_min, region_.min.x() + (cx + k + 1) * cell_ - q.x());
    if (cy - k > occ_y0_) d_min = std::min(d_min, q.y() - (region_.min.y() + (cy - k) * cell_));
    if (cy + k < occ_y1_) d_min = std::min(d_min, region_.min.y() + (cy + k + 1) * cell_ - q.y());
    if (std::isinf(d_min)) break;  // the block covers the occupied range
    d_min = std::max(0.0, d_min - slack);
    if (best_d2 <= d_min * d_min) break;
  }
  return best;
}

}  // namespace cecbs
