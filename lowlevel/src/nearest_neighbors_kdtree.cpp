#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

// nanoflann 1.4.3's dynamic adaptor copies trees whose root_bbox is not yet
// set (KDTreeSingleIndexDynamicAdaptor::init), which GCC 12 flags once inlined
// here; the copies are rebuilt before any query reads the box. (Clang has no
// such warning and would warn about the unknown name.)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

#include "nearest_neighbors.hpp"

namespace cecbs {

namespace {

// nanoflann's dataset adaptor over our own point array.
struct Cloud {
  std::vector<Vec2> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::uint32_t idx, std::size_t dim) const {
    return points[idx][static_cast<Eigen::Index>(dim)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // let nanoflann compute the bounding boxes
  }
};

using Metric = nanoflann::L2_Simple_Adaptor<double, Cloud, double, std::uint32_t>;
using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, Cloud, 2, std::uint32_t>;

// The dynamic adaptor keeps log2(capacity) + 1 static trees and visits each one
// per query, so the capacity is the largest tree the low level grows, not 1e9.
constexpr std::size_t kCapacity = std::size_t{1} << 22;
constexpr std::size_t kLeafSize = 10;

}  // namespace

struct KdTreeNeighbors::Impl {
  Cloud cloud;
  std::unique_ptr<Tree> tree;
  mutable std::vector<std::pair<std::uint32_t, double>> scratch;

  void reset() {
    cloud.points.clear();
    tree = std::make_unique<Tree>(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize), kCapacity);
  }
};

KdTreeNeighbors::KdTreeNeighbors() : impl_(std::make_unique<Impl>()) {
  impl_->reset();
}

KdTreeNeighbors::~KdTreeNeighbors() = default;

void KdTreeNeighbors::add(const Vec2& p) {
  if (impl_->cloud.points.size() >= kCapacity)
    throw std::length_error("KdTreeNeighbors::add: more than 2^22 points");
  const auto id = static_cast<std::uint32_t>(impl_->cloud.points.size());
  impl_->cloud.points.push_back(p);
  impl_->tree->addPoints(id, id);
}

std::size_t KdTreeNeighbors::size() const {
  return impl_->cloud.points.size();
}

void KdTreeNeighbors::clear() {
  impl_->reset();
}

std::size_t KdTreeNeighbors::nearest(const Vec2& q) const {
  if (impl_->cloud.points.empty()) throw std::logic_error("KdTreeNeighbors::nearest: the set is empty");
  std::uint32_t idx = 0;
  double d2 = std::numeric_limits<double>::infinity();
  nanoflann::KNNResultSet<double, std::uint32_t, std::size_t> result(1);
  result.init(&idx, &d2);
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  return idx;
}

void KdTreeNeighbors::within(const Vec2& q, double radius, std::vector<Neighbor>& out) const {
  out.clear();
  if (impl_->cloud.points.empty()) return;
  // nanoflann compares squared distances strictly (d2 < radius); the next
  // double above r^2 makes the query inclusive like the other implementations.
  const double r2 = std::nextafter(radius * radius, std::numeric_limits<double>::infinity());
  impl_->scratch.clear();
  nanoflann::RadiusResultSet<double, std::uint32_t> result(r2, impl_->scratch);
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  out.reserve(impl_->scratch.size());
  for (const auto& [id, d2] : impl_->scratch) out.push_back({id, d2});
}

}  // namespace cecbs
