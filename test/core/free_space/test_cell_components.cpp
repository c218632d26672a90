#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "cecbs/free_space/cell_components.hpp"

using namespace cecbs;

namespace {

// One byte per cell from rows of '.' (free) and '#' (blocked), row 0 first.
std::vector<std::uint8_t> cells(const std::vector<const char*>& rows) {
  std::vector<std::uint8_t> out;
  for (const char* r : rows)
    for (const char* c = r; *c; ++c) out.push_back(*c == '#' ? 1 : 0);
  return out;
}

}  // namespace

//   . # .      the free cells (0, 0) and (1, 1) share only a corner, as do
//   # . #      (1, 1) and (2, 0), (0, 2), (2, 2): four components by sides,
//   . # .      one by sides and corners
TEST_CASE("free_cell_labels: cells that share only a corner join with SidesAndCorners", "[cell_components]") {
  const std::vector<std::uint8_t> grid = cells({".#.", "#.#", ".#."});
  const std::vector<int> sides = free_cell_labels(grid, 3);
  CHECK(sides == std::vector<int>{0, -1, 1, -1, 2, -1, 3, -1, 4});
  const std::vector<int> corners = free_cell_labels(grid, 3, CellNeighbours::SidesAndCorners);
  CHECK(corners == std::vector<int>{0, -1, 0, -1, 0, -1, 0, -1, 0});
}

//   . . # .    no wrap-around: cell (3, 0) is not a neighbour of (0, 1), the
//   . # # #    next cell in row-major order, nor of (0, 0) or (0, 2)
//   . . # .
TEST_CASE("free_cell_labels: rows do not wrap, components numbered by their first cell",
          "[cell_components]") {
  const std::vector<std::uint8_t> grid = cells({"..#.", ".###", "..#."});
  for (const CellNeighbours n : {CellNeighbours::Sides, CellNeighbours::SidesAndCorners}) {
    const std::vector<int> label = free_cell_labels(grid, 4, n);
    CHECK(label == std::vector<int>{0, 0, -1, 1, 0, -1, -1, -1, 0, 0, -1, 2});
  }
}
