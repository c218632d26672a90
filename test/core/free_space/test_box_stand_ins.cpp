#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/free_space/box_stand_ins.hpp"

#include "../../support/shape_maps.hpp"

using namespace cecbs;

namespace {

// Whether the closed shape contains every box (a box is convex and so is the
// shape: its corners decide).
bool boxes_inside(const std::vector<Obstacle>& boxes, const Obstacle& shape) {
  for (const Obstacle& b : boxes) {
    const Rect& r = b.box();
    for (const Vec2& c : {r.min, r.max, Vec2(r.min.x(), r.max.y()), Vec2(r.max.x(), r.min.y())})
      if (!shape.contains(c)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("box stand-ins: a map of boxes comes back unchanged", "[box_stand_ins]") {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(10, 10)};
  m.obstacles = {Rect{Vec2(1, 1), Vec2(2, 3)}, Rect{Vec2(4, 4), Vec2(4, 9)}};
  CHECK(only_boxes(m));
  CHECK(boxes_within(m).obstacles == m.obstacles);
  CHECK(boxes_around(m).obstacles == m.obstacles);
  m.obstacles.push_back(Obstacle::circle(Vec2(7, 7), 1.0));
  CHECK_FALSE(only_boxes(m));
}

TEST_CASE("box stand-ins: boxes within lie inside their shape, boxes around contain it",
          "[box_stand_ins][property]") {
  //   circle: its inscribed square        polygon: a square about the
  //        .-~~-.                           mean of its vertices
  //       / +--+ .                              /.
  //      |  |  |  |                            / +-+.
  //       . +--+ /                            /  +-+  .
  //        `-__-'                            /_________.
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    // Far from the origin at times, where rounding is largest.
    const double offset = trial % 2 == 0 ? 0.0 : 1e6;
    const Map m = test::random_shape_map(rng, 100.0, 100.0, 1, 20.0);
    Map far = m;
    far.obstacles = {m.obstacles[0].mapped([&](const Vec2& p) { return Vec2(p + Vec2(offset, -offset)); },
                                           [](double v) { return v; })};
    const Obstacle& shape = far.obstacles[0];
    const Map within = boxes_within(far);
    REQUIRE(within.obstacles.size() == 1);
    INFO("trial " << trial << ": " << shape.describe());
    CHECK(boxes_inside(within.obstacles, shape));
    // Not a sliver: the stand-in spans a good part of the shape's extent.
    const Rect& b = within.obstacles[0].box();
    const Rect extent = shape.bounding_box();
    CHECK(b.width() > 0.1 * std::min(extent.width(), extent.height()));
    const Map around = boxes_around(far);
    REQUIRE(around.obstacles.size() == 1);
    CHECK(around.obstacles[0] == Obstacle(shape.bounding_box()));
  }
}
