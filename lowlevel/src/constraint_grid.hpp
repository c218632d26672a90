#pragma once
// A broad phase over many constraint disks (internal to cecbs_lowlevel; the
// motion validator and the wait timing ask it): a uniform grid of space cells
// x time slabs, each cell listing the disks whose span boxes
// (ConstraintIndex::span_boxes) meet it. A query returns the disks whose span
// boxes meet a box over a time window, so the exact checks run on those only:
// with a prioritized plan's 150 earlier agents crossing the map, a short
// motion is near a handful of them.
//
// Contract: query() returns every disk that has a span box meeting the query
// box during a time that meets [t_lo, t_hi] (and maybe more). A disk it leaves
// out cannot overlap a centre that stays in the box during that window, so
// checks over the returned disks give exactly the results of checks over all.

#include <cstdint>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/lowlevel/constraint.hpp"

namespace cecbs {

class ConstraintGrid {
 public:
  // Cells per axis and time slabs at most (the grid is sized to the disks'
  // boxes and times, and coarser when they are few).
  static constexpr int kMaxCells = 64;

  // Indexes disks[i] as id i. The pointers are not kept.
  explicit ConstraintGrid(const std::vector<const ConstraintIndex*>& disks);

  // Replaces `out` with the ids (ascending, distinct) of the disks whose span
  // boxes meet the box [lo, hi] at a time in [t_lo, t_hi] (t_hi may be
  // +infinity), see the header comment. Needs lo <= hi and t_lo <= t_hi.
  void query(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi, std::vector<std::uint32_t>& out) const;

  std::size_t size() const { return count_; }  // disks indexed

 private:
  struct Range {
    int x0, x1, y0, y1, s0, s1;
  };
  Range range(const Vec2& lo, const Vec2& hi, double t_lo, double t_hi) const;
  int cell_x(double x) const;
  int cell_y(double y) const;
  int slab(double t) const;
  std::size_t at(int x, int y, int s) const {
    return (static_cast<std::size_t>(s) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(nx_) +
           static_cast<std::size_t>(x);
  }

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  double t0_ = 0.0;
  double slab_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  int nt_ = 1;
  std::size_t count_ = 0;
  std::vector<std::uint32_t> first_;  // first_[c] .. first_[c + 1]: the ids of cell c in ids_
  std::vector<std::uint32_t> ids_;
};

}  // namespace cecbs
