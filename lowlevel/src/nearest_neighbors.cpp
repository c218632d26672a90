#include "nearest_neighbors.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace cecbs {

std::string_view to_string(NeighborsKind kind) {
  switch (kind) {
    case NeighborsKind::BucketGrid:
      return "bucket-grid";
    case NeighborsKind::KdTree:
      return "kd-tree";
    case NeighborsKind::BruteForce:
      return "brute-force";
  }
  return "unknown";
}

std::unique_ptr<NearestNeighbors> make_nearest_neighbors(NeighborsKind kind, const Rect& region,
                                                         double cell) {
  switch (kind) {
    case NeighborsKind::BucketGrid:
      return std::make_unique<BucketGridNeighbors>(region, cell);
    case NeighborsKind::KdTree:
      return std::make_unique<KdTreeNeighbors>();
    case NeighborsKind::BruteForce:
      return std::make_unique<BruteForceNeighbors>();
  }
  std::ostringstream msg;
  msg << "make_nearest_neighbors: unknown kind " << static_cast<int>(kind);
  throw std::invalid_argument(msg.str());
}

std::size_t nearest_by_scan(const std::vector<Vec2>& points, const Vec2& q) {
  std::size_t best = 0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d2 = (points[i] - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = i;
    }
  }
  return best;
}

std::size_t BruteForceNeighbors::nearest(const Vec2& q) const {
  if (points_.empty()) throw std::logic_error("BruteForceNeighbors::nearest: the set is empty");
  return nearest_by_scan(points_, q);
}

void BruteForceNeighbors::within(const Vec2& q, double radius, std::vector<Neighbor>& out) const {
  out.clear();
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const double d2 = (points_[i] - q).squaredNorm();
    if (d2 <= r2) out.push_back({i, d2});
  }
}

}  // namespace cecbs
