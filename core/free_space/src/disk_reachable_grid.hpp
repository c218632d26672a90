#pragma once
// A one-sided reachability test for the centre of a disk among obstacles of
// any shape (cecbs::Obstacle), built in time linear in the obstacles and the cells: it says
// "connected" only when a free path certainly exists, so that the exact test
// (DiskShortestPaths, disk_shortest_path.hpp) is needed only for the pairs it
// cannot confirm.
//
// Free space as find_scenario_problems demands of a body: inside the bounds
// shrunk by r (contact allowed) and strictly farther than r from every closed
// obstacle. A uniform grid of closed square cells covers the bounds; a cell is
// clear when all of it is free with a margin m = 1e-9 of the map's scale (far
// above rounding): it lies inside the bounds shrunk by r + m, and the square grown
// by r + m on every side (a box, so corners are judged more strictly than the
// rounded free space needs) meets no obstacle's bounding box (so a circle or a
// polygon is judged by its bounding box, which only confirms less). Two clear cells that share a side
// form a rectangle of free points, so a chain of 4-neighbour clear cells holds a
// free path between any two of its points. A point is attached to a clear cell of
// its 3 x 3 neighbourhood when it lies in that cell or the segment to the cell's
// nearest point keeps farther than r + m from the obstacles (exact distances to
// each shape, Obstacle::segment_distance) and inside the
// bounds shrunk by r + m. connected(a, b) is true only when a and b attach to
// cells of one component: then a free path joins them and DiskShortestPaths
// finds one too. False means "not confirmed", not "unreachable"; a passage
// narrower than about 2 r + 2 cells is never confirmed.

#include <cstddef>
#include <memory>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs {

class DiskReachableGrid {
 public:
  // The grid of `map` for a disk of radius `radius` [length units], keeping a
  // copy of the map. Cells of side max(radius / 2, s) where s keeps their count
  // within cell_budget(obstacles); half the radius lets a passage of about 3 r
  // be confirmed. O(obstacles + cells) time (the count of obstacles over each
  // cell comes from 2-D prefix sums, so a large obstacle costs no more than a
  // small one); 4 bytes per cell kept, 5 while building, plus the map's copy and
  // a uniform grid of its obstacles for the attachment segments. Throws std::invalid_argument unless radius
  // is finite and > 0 and the bounds are finite with min < max.
  DiskReachableGrid(const Map& map, double radius);
  ~DiskReachableGrid();
  DiskReachableGrid(DiskReachableGrid&&) noexcept;
  DiskReachableGrid& operator=(DiskReachableGrid&&) noexcept;

  // At most this many cells: 16 per obstacle, within [4 Mi, 16 Mi], so that
  // the grid resolves the gaps between obstacles on large maps and its cells
  // stay within 64 MB.
  static std::size_t cell_budget(std::size_t obstacles);

  // True only if a free path joins a and b (see above). Thread-safe: const,
  // with its own scratch memory.
  bool connected(const Vec2& a, const Vec2& b) const;

  double radius() const;
  double cell() const;  // side of a cell [length units]
  int nx() const;
  int ny() const;
  bool clear(int ix, int iy) const;  // cell (ix, iy) of the grid, from the bounds' min corner

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cecbs
