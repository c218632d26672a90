#pragma once
// Private to free_space/src: the free space of a disk centre among obstacles
// (disk_shortest_path.hpp states the tolerances), with a uniform grid of their
// bounding boxes as the broadphase of the point, segment and arc tests.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "corner_arc.hpp"

namespace cecbs::disk_path {

// Per-query memory: which rectangles one test has looked at already.
class Scratch {
 public:
  explicit Scratch(std::size_t rects) : seen_(rects, 0) {}
  void next_test() {
    if (++epoch_ != 0) return;
    std::fill(seen_.begin(), seen_.end(), 0);  // the counter wrapped: forget every old mark
    epoch_ = 1;
  }
  // True the first time rectangle i is met in the current test.
  bool first_visit(int i) {
    std::uint32_t& s = seen_[static_cast<std::size_t>(i)];
    if (s == epoch_) return false;
    s = epoch_;
    return true;
  }

 private:
  std::vector<std::uint32_t> seen_;
  std::uint32_t epoch_ = 0;
};

// Uniform grid over the bounds; each cell lists the rectangles whose box grown
// by `margin` meets the cell (closed cells and boxes, indices by floor, so a
// point of a grown box always finds the box in its own cell).
class RectGrid {
 public:
  RectGrid(const std::vector<Rect>& rects, const Rect& bounds, double margin);

  // Calls visit(i) for the rectangles listed in the cells that box [lo, hi]
  // meets (a rectangle may come more than once); stops at the first `true`.
  template <class Visit>
  bool any_in_box(const Vec2& lo, const Vec2& hi, Visit&& visit) const {
    const int x0 = index(lo.x(), origin_.x(), nx_), x1 = index(hi.x(), origin_.x(), nx_);
    const int y0 = index(lo.y(), origin_.y(), ny_), y1 = index(hi.y(), origin_.y(), ny_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const std::size_t c =
            static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x);
        for (int k = start_[c]; k < start_[c + 1]; ++k)
          if (visit(items_[static_cast<std::size_t>(k)])) return true;
      }
    return false;
  }
  double cell() const { return h_; }

 private:
  int index(double v, double origin, int n) const;

  Vec2 origin_;
  double h_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<int> start_;  // cell c lists items_[start_[c] .. start_[c + 1])
  std::vector<int> items_;
};

class FreeSpace {
 public:
  FreeSpace(const Map& map, double radius);

  const Map& map() const { return *map_; }
  double radius() const { return r_; }
  double slack() const { return slack_; }

  // The permissive tests: rejected only when closer than r - slack to an
  // obstacle of any shape (a box by its own exact test, a circle or a polygon
  // by Obstacle::distance and Obstacle::segment_distance) or to the bounds (the
  // bounds are convex, so a segment is inside them iff its ends are).
  bool point_free(const Vec2& p) const;
  bool segment_free(const Vec2& a, const Vec2& b, Scratch& scratch) const;

  // The free parts (of positive length) of `arc` of obstacle `own` (one of
  // corner_arc_of(own, k)), as local angles in [0, arc.span], in increasing
  // order. Empty if the corner can be dropped. A quarter arc among boxes and
  // circles is tested by its own closed forms; an arc about a polygon vertex,
  // or any arc against a polygon, is cut at every angle where it may cross the
  // boundary of an obstacle grown by r - slack (offset edge lines, vertex
  // circles) and each piece is judged by Obstacle::distance at its middle.
  std::vector<Interval> corner_arc(int own, const CornerArc& arc, Scratch& scratch) const;

 private:
  bool in_bounds(const Vec2& p) const;

  const Map* map_;
  double r_;
  double slack_;
  double r_in_;  // r - slack: what blocks
  RectGrid grid_;
};

}  // namespace cecbs::disk_path
