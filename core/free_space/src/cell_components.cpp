// free_cell_labels: a depth-first flood fill from each free cell not yet labelled.

#include "cecbs/free_space/cell_components.hpp"

namespace cecbs {

std::vector<int> free_cell_labels(const std::vector<std::uint8_t>& blocked, std::size_t width,
                                  CellNeighbours neighbours) {
  const bool corners = neighbours == CellNeighbours::SidesAndCorners;
  const std::size_t cells = blocked.size();
  std::vector<int> label(cells, -1);
  std::vector<std::size_t> stack;
  int next = 0;
  for (std::size_t first = 0; first < cells; ++first) {
    if (blocked[first] || label[first] >= 0) continue;
    label[first] = next;
    stack.push_back(first);
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      const std::size_t x = c % width;
      const auto visit = [&](std::size_t n) {
        if (blocked[n] || label[n] >= 0) return;
        label[n] = next;
        stack.push_back(n);
      };
      const bool right = x + 1 < width, left = x > 0, below = c + width < cells, above = c >= width;
      if (right) visit(c + 1);
      if (left) visit(c - 1);
      if (below) visit(c + width);
      if (above) visit(c - width);
      if (!corners) continue;
      if (below && right) visit(c + width + 1);
      if (below && left) visit(c + width - 1);
      if (above && right) visit(c - width + 1);
      if (above && left) visit(c - width - 1);
    }
    ++next;
  }
  return label;
}

}  // namespace cecbs
