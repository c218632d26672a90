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

TEST_CASE("box stand-ins: a map without polygons comes back unchanged", "[box_stand_ins]") {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(10, 10)};
  m.obstacles = {Rect{Vec2(1, 1), Vec2(2, 3)}, Rect{Vec2(4, 4), Vec2(4, 9)},
                 Obstacle::circle(Vec2(7, 7), 1.0)};
  CHECK_FALSE(has_polygon(m));
  CHECK(boxes_within(m).obstacles == m.obstacles);
  CHECK(boxes_around(m).obstacles == m.obstacles);
  m.obstacles.push_back(Obstacle::polygon({Vec2(6, 1), Vec2(9, 1), Vec2(8, 3)}));
  CHECK(has_polygon(m));
  const Map within = boxes_within(m), around = boxes_around(m);
  REQUIRE(within.obstacles.size() == 4);
  REQUIRE(around.obstacles.size() == 4);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(within.obstacles[k] == m.obstacles[k]);
    CHECK(around.obstacles[k] == m.obstacles[k]);
  }
  CHECK(within.obstacles[3].is_box());
  CHECK(around.obstacles[3] == Obstacle(Rect{Vec2(6, 1), Vec2(9, 3)}));
}

TEST_CASE("box stand-ins: the box within a polygon lies inside it, the box around contains it",
          "[box_stand_ins][property]") {
  //   polygon: a square about the mean of its vertices
  //        /.
  //       / +-+.
  //      /  +-+  .
  //     /_________.
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    // Far from the origin at times, where rounding is largest.
    const double offset = trial % 2 == 0 ? 0.0 : 1e6;
    Map m;
    m.bounds = {Vec2(0, 0), Vec2(100, 100)};
    m.obstacles = {
        test::random_polygon(rng, Vec2(uniform(rng, 0, 100), uniform(rng, 0, 100)), uniform(rng, 1, 20))};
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
    CHECK(b.width() > 0.05 * std::min(extent.width(), extent.height()));
    const Map around = boxes_around(far);
    REQUIRE(around.obstacles.size() == 1);
    CHECK(around.obstacles[0] == Obstacle(shape.bounding_box()));
  }
}
