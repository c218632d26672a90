#pragma once
// A square map [0, side]^2 with the given obstacles, for the tests that build maps in code.

#include <utility>
#include <vector>

#include "cecbs/core/scenario.hpp"

namespace cecbs::test {

inline Map square_map(double side, std::vector<Rect> obstacles = {}) {
  Map m;
  m.bounds = Rect{{0.0, 0.0}, {side, side}};
  m.obstacles.assign(obstacles.begin(), obstacles.end());
  return m;
}

}  // namespace cecbs::test
