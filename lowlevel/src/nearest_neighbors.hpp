#pragma once
// Nearest-neighbour search over a growing set of points in the plane, behind a
// small interface so that RRT* (and its benchmark) can swap implementations:
//   BucketGridNeighbors - a uniform grid of square buckets (the default of RRT*:
//                         fastest for the tree sizes and radii of the low level),
//   KdTreeNeighbors     - nanoflann's dynamic KD-tree (a forest of static trees
//                         rebuilt in powers of two),
//   BruteForceNeighbors - a linear scan (the reference in tests).
// Points get ids 0, 1, 2, ... in insertion order. All implementations return
// the same sets: `within` is inclusive (|p - q| <= radius), listed in an order
// of the implementation's own (deterministic); `nearest` returns a point at the
// minimum distance (which one, on exact ties, may differ between
// implementations but is the same for the same sequence of calls).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

// A point found by a radius query: its id and its squared distance to the query.
struct Neighbor {
  std::size_t id;
  double dist2;
};

class NearestNeighbors {
 public:
  virtual ~NearestNeighbors() = default;

  // Adds p (finite) with id size().
  virtual void add(const Vec2& p) = 0;
  virtual std::size_t size() const = 0;
  // Removes every point; ids start again at 0.
  virtual void clear() = 0;
  // Id of a point nearest to q. Throws std::logic_error when the set is empty.
  virtual std::size_t nearest(const Vec2& q) const = 0;
  // Replaces `out` by all points within `radius` (>= 0) of q, in an order that
  // is unspecified but deterministic.
  virtual void within(const Vec2& q, double radius, std::vector<Neighbor>& out) const = 0;
  virtual std::string_view name() const = 0;
};

enum class NeighborsKind { BucketGrid, KdTree, BruteForce };

std::string_view to_string(NeighborsKind kind);

// `region` is where the points will lie (the grid's extent; the grid grows if a
// point falls outside it); `cell` is the grid's bucket side (> 0, finite).
// Both are ignored by the other kinds. Throws std::invalid_argument on a bad
// cell or an empty/non-finite region for the grid.
std::unique_ptr<NearestNeighbors> make_nearest_neighbors(NeighborsKind kind, const Rect& region, double cell);

// Index of the point of `points` (non-empty) closest to q by a linear scan; the
// first of equally close points. Shared by the linear scan and the grid's small sets.
std::size_t nearest_by_scan(const std::vector<Vec2>& points, const Vec2& q);

class BruteForceNeighbors final : public NearestNeighbors {
 public:
  void add(const Vec2& p) override { points_.push_back(p); }
  std::size_t size() const override { return points_.size(); }
  void clear() override { points_.clear(); }
  std::size_t nearest(const Vec2& q) const override;
  void within(const Vec2& q, double radius, std::vector<Neighbor>& out) const override;
  std::string_view name() const override { return "brute-force"; }

 private:
  std::vector<Vec2> points_;
};

// Square buckets of side `cell` over `region`. A radius query visits the
// buckets that meet the query's bounding square; a nearest query scans rings of
// buckets outwards from q's bucket (restricted to the occupied buckets) and
// stops once the distance to the unscanned buckets exceeds the best found.
// Below 64 points it scans linearly.
class BucketGridNeighbors final : public NearestNeighbors {
 public:
  BucketGridNeighbors(const Rect& region, double cell);

  void add(const Vec2& p) override;
  std::size_t size() const override { return points_.size(); }
  void clear() override;
  std::size_t nearest(const Vec2& q) const override;
  void within(const Vec2& q, double radius, std::vector<Neighbor>& out) const override;
  std::string_view name() const override { return "bucket-grid"; }

  double cell() const { return cell_; }
  const Rect& region() const { return region_; }

 private:
  struct Entry {
    double x;
    double y;
    std::uint32_t id;
  };
  int cell_x(double x) const;
  int cell_y(double y) const;
  const std::vector<Entry>& bucket(int ix, int iy) const {
    return buckets_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) +
                    static_cast<std::size_t>(ix)];
  }
  void rebuild(const Rect& region);
  // Scans ring k about (cx, cy) within the occupied range; updates best.
  void scan_ring(const Vec2& q, int cx, int cy, int k, double& best_d2, std::uint32_t& best) const;

  Rect region_;
  double cell_;
  double inv_cell_;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<Entry>> buckets_;
  std::vector<Vec2> points_;
  int occ_x0_ = 0, occ_x1_ = -1, occ_y0_ = 0, occ_y1_ = -1;  // occupied bucket range
};

class KdTreeNeighbors final : public NearestNeighbors {
 public:
  KdTreeNeighbors();
  ~KdTreeNeighbors() override;
  KdTreeNeighbors(const KdTreeNeighbors&) = delete;
  KdTreeNeighbors& operator=(const KdTreeNeighbors&) = delete;

  void add(const Vec2& p) override;
  std::size_t size() const override;
  void clear() override;
  std::size_t nearest(const Vec2& q) const override;
  void within(const Vec2& q, double radius, std::vector<Neighbor>& out) const override;
  std::string_view name() const override { return "kd-tree"; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cecbs
