#pragma once
// The 4-connected components of the free cells of a grid: the reachability of
// the MovingAI importer (formats/movingai.hpp) and of the reachable-cell grid
// (disk_reachable_grid.hpp).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cecbs {

// Which cells are neighbours: those sharing a side (4-connected), or also those
// sharing only a corner (8-connected: closed cells that share a corner share that
// point, through which a free path may pass).
enum class CellNeighbours { Sides, SidesAndCorners };

// Cells are row-major, `width` to a row (blocked.size() a multiple of it), a
// non-zero byte marks a blocked cell. label[c] is the component of cell c,
// numbered 0, 1, ... in row-major order of their first cell, or -1 for a blocked
// cell. Two cells are connected when they are equal or joined by a chain of free
// neighbours. O(cells) time; the flood fill's stack holds at most every free cell once.
std::vector<int> free_cell_labels(const std::vector<std::uint8_t>& blocked, std::size_t width,
                                  CellNeighbours neighbours = CellNeighbours::Sides);

}  // namespace cecbs
