#pragma once
// A certain "unreachable" before any search: is an agent's goal connected to
// its start in the static map (other agents ignored)?
//
// The free space of a disk of radius r is F = { p : the disk at p stays inside
// the bounds (contact allowed) and touches no obstacle }. FreeSpaceGrid is an
// OVER-approximation of F on a grid of closed square cells: a cell is blocked
// only if every point of it lies outside F for one single reason, i.e. inside one
// obstacle inflated by r ({ p : dist(p, obstacle) <= r }: a closed rounded
// rectangle for a box, a disk of radius R + r for a circle of radius R, a
// rounded polygon for a convex polygon; all judged by Obstacle::distance) or in
// one side's out-of-bounds band. Both sets are convex, so a cell is inside one
// iff its four corners are; the corner tests keep a relative margin of 1e-9 (of
// the map's scale, far above the rounding of the distances) so that rounding
// never blocks a free point. Hence every free point lies only in unblocked cells,
// a continuous free path visits a chain of 8-connected unblocked cells, and
// "the goal's cell is not reached from the start's cell" is a proof that no
// path exists. The converse does not hold: gaps narrower than about 2r - cell
// are caught, wider gaps that are still impassable may not be.

#include <cstdint>
#include <utility>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/termination.hpp"

namespace cecbs {

class FreeSpaceGrid {
 public:
  // Grid over map.bounds with square cells of side `cell` [length units] for a
  // disk body of radius `radius`. Throws std::invalid_argument unless radius and
  // cell are finite and > 0 and the grid has at most kMaxCells cells.
  FreeSpaceGrid(const Map& map, double radius, double cell);

  static constexpr std::int64_t kMaxCells = 16'000'000;

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell() const { return cell_; }
  bool blocked(int ix, int iy) const { return blocked_[index(ix, iy)] != 0; }
  // The cell containing p (clamped to the grid), as {ix, iy}.
  std::pair<int, int> cell_of(const Vec2& p) const;
  // False only if the cells of a and b are certainly not joined by free space
  // (see the header comment); true if they may be.
  bool maybe_connected(const Vec2& a, const Vec2& b) const;

 private:
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
  }
  void block_out_of_bounds(const Rect& bounds, double radius, double tol);
  void block_obstacle(const Obstacle& obstacle, double radius, double tol);
  void label_components();

  Vec2 origin_;
  double cell_;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::uint8_t> blocked_;
  std::vector<int> label_;  // connected component of each unblocked cell, -1 if blocked
};

// The cell side used by unreachable_agents: a quarter of the radius (so gaps
// narrower than 1.75 r are caught), coarsened if the grid would exceed 4 million
// cells.
double default_reachability_cell(const Map& map, double radius);

// Indices (ascending) of the agents whose goal is certainly unreachable from
// their start in the static map, with default_reachability_cell per radius.
// A scenario with a solution never yields an index here. A body that is not a
// disk is checked as its inscribed disk (Body::inscribed_radius()), which it
// contains at every heading: the disk's free space over-approximates the
// positions the body can reach, so "unreachable" stays certain. `stop` is
// checked before each grid is built (one per distinct radius, up to 4 million
// cells each): once it fires, the agents found so far are returned, and the
// caller, seeing stop.should_stop(), must not take the list as complete.
std::vector<int> unreachable_agents(const Scenario& scenario, const TerminationCondition& stop = {});

}  // namespace cecbs
