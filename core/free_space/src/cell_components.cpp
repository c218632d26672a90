// free_cell_labels: a depth-first flood fill from each free cell not yet labelled.

#include "cecbs/free_space/cell_components.hpp"

namespace cecbs {

std::vector<int> free_cell_labels(const std::vector<std::uint8_t>& blocked, std::size_t width) {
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
      if (x + 1 < width) visit(c + 1);
      if (x > 0) visit(c - 1);
      if (c + width < cells) visit(c + width);
      if (c >= width) visit(c - width);
    }
    ++next;
  }
  return label;
}

}  // namespace cecbs
