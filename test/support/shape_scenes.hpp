#pragma once
// The setting of the planning modules' shape tests: a wall with a gap 10 wide
// and 10 long, and a box 16 long and 4 wide, which passes the gap only
// lengthwise, turned up it (its bounding disk, 16.5 across, does not fit):
//
//  100 +------------------------------+
//      |                              |
//   55 |###############  #############|   wall y in [45, 55], gap x in [45, 55]
//   45 |###############  #############|
//      |                              |
//    0 +------------------------------+
//      0             45  55          100

#include <string>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs::test {

inline Map gap_wall_map() {
  Map m;
  m.bounds = {{0, 0}, {100, 100}};
  m.obstacles = {{{0, 45}, {45, 55}}, {{55, 45}, {100, 55}}};
  return m;
}

inline Agent gap_box(Vec2 start, Vec2 goal, HeadingMode mode, double theta = 0.0) {
  Agent a{.name = "box", .start = start, .goal = goal, .body = Body::box(16.0, 4.0), .speed = 1.0};
  a.heading = mode;
  a.theta = theta;
  return a;
}

}  // namespace cecbs::test
