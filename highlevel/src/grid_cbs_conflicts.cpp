// Conflicts of grid CBS on the grid clock (definitions in grid_cbs.hpp).
//
// Two point agents moving from lattice cells p, q to p + u, q + v in one step
// meet mid-step iff p + s u = q + s v for some s in (0, 1); with integer
// coordinates and |u|, |v| <= 1 per axis this forces s = 1/2, i.e. equal
// midpoints p + u/2 = q + v/2: a swap (q = p + u, v = -u) or the two diagonals of
// one 2 x 2 block. Meetings at s = 0 or 1 are vertex conflicts. So vertex, edge
// and crossing conflicts are all the collisions of points on the grid clock.

#include <algorithm>
#include <limits>

#include "grid_cbs_internal.hpp"

namespace cecbs {

namespace {

// The conflict of the move pa -> pa2 against qb -> qb2 in one step, if any
// (vertex conflicts at either end are found as vertex conflicts, not here).
std::optional<GridConflict::Kind> move_conflict(const GridCbsMap& map, int pa, int pa2, int qb, int qb2) {
  if (pa == pa2 || qb == qb2 || pa == qb) return std::nullopt;
  if (pa == qb2 && pa2 == qb) return GridConflict::Kind::Edge;
  // Doubled midpoints agree, both moves diagonal (a straight and a diagonal move
  // never share a midpoint): the two diagonals of one block.
  const bool same_mid_x = map.col(pa) + map.col(pa2) == map.col(qb) + map.col(qb2);
  const bool same_mid_y = map.row(pa) + map.row(pa2) == map.row(qb) + map.row(qb2);
  if (same_mid_x && same_mid_y) return GridConflict::Kind::Crossing;
  return std::nullopt;
}

int horizon(const GridPath& pa, const GridPath& pb) {
  return static_cast<int>(std::max(pa.size(), pb.size()));
}

}  // namespace

std::optional<GridConflict> first_grid_conflict(const GridCbsMap& map, const GridPath& pa, const GridPath& pb,
                                                int a, int b) {
  // After both paths end the agents stand still, so the last step of the longer one is the last to check.
  const int end = horizon(pa, pb);
  for (int t = 0; t < end; ++t) {
    const int a0 = cell_at(pa, t);
    const int b0 = cell_at(pb, t);
    if (a0 == b0) return GridConflict{GridConflict::Kind::Vertex, a, b, t, a0, a0, b0, b0};
    const int a1 = cell_at(pa, t + 1);
    const int b1 = cell_at(pb, t + 1);
    if (const auto kind = move_conflict(map, a0, a1, b0, b1))
      return GridConflict{*kind, a, b, t, a0, a1, b0, b1};
  }
  return std::nullopt;
}

std::optional<GridConflict> first_grid_conflict(const GridCbsMap& map,
                                                std::span<const GridPath* const> paths) {
  std::optional<GridConflict> best;
  // Order of events: a vertex conflict at t (2t) before a move conflict between t and t + 1 (2t + 1).
  auto order = [](const GridConflict& c) { return 2 * c.t + (c.kind == GridConflict::Kind::Vertex ? 0 : 1); };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      const auto c = first_grid_conflict(map, *paths[i], *paths[j], static_cast<int>(i), static_cast<int>(j));
      if (c && (!best || order(*c) < order(*best))) best = c;
    }
  }
  return best;
}

int count_grid_conflicts(const GridCbsMap& map, const GridPath& pa, const GridPath& pb) {
  int count = 0;
  const int end = horizon(pa, pb);
  for (int t = 0; t < end; ++t) {
    const int a0 = cell_at(pa, t);
    const int b0 = cell_at(pb, t);
    if (a0 == b0) ++count;
    if (move_conflict(map, a0, cell_at(pa, t + 1), b0, cell_at(pb, t + 1))) ++count;
  }
  return count;
}

}  // namespace cecbs
