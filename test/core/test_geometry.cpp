#include <catch2/catch.hpp>

#include "cecbs/core/geometry.hpp"

using namespace cecbs;

//   y
//   4 |        c
//     |       /
//   2 |   +--*----+        box [0, 4] x [0, 2]; a-b crosses it, c-d grazes
//     |   |  box  | *d     its corner (4, 2) only in the limit of the closed box
//   0 |   +-------+
//     +---0-------4-----> x
TEST_CASE("segment_intersects_rect: crossings, grazing and misses of a closed box", "[geometry]") {
  const Rect box{Vec2(0, 0), Vec2(4, 2)};
  CHECK(segment_intersects_rect(Vec2(-1, 1), Vec2(5, 1), box));           // through both sides
  CHECK(segment_intersects_rect(Vec2(2, 3), Vec2(3, 1), box));            // ends inside
  CHECK(segment_intersects_rect(Vec2(3, 3), Vec2(5, 1), box));            // touches the corner (4, 2)
  CHECK(segment_intersects_rect(Vec2(-2, 2), Vec2(6, 2), box));           // along the top edge
  CHECK_FALSE(segment_intersects_rect(Vec2(3, 3.5), Vec2(5, 1.5), box));  // passes the corner outside
  CHECK_FALSE(segment_intersects_rect(Vec2(-2, 2.5), Vec2(6, 2.5), box));
  CHECK_FALSE(segment_intersects_rect(Vec2(5, -1), Vec2(5, 3), box));  // parallel to a side, beyond it
}

TEST_CASE("segment_intersects_rect: a point is a segment of length 0", "[geometry]") {
  const Rect box{Vec2(0, 0), Vec2(4, 2)};
  CHECK(segment_intersects_rect(Vec2(4, 2), Vec2(4, 2), box));
  CHECK(segment_intersects_rect(Vec2(1, 1), Vec2(1, 1), box));
  CHECK_FALSE(segment_intersects_rect(Vec2(4.5, 1), Vec2(4.5, 1), box));
}

// The sketch's cases again, each segment walked the other way: every number is a
// small dyadic fraction, so the clipping is exact and the answers must agree.
TEST_CASE("segment_intersects_rect: the answer does not depend on the segment's direction", "[geometry]") {
  const Rect box{Vec2(0, 0), Vec2(4, 2)};
  const Vec2 ends[][2] = {{Vec2(-1, 1), Vec2(5, 1)}, {Vec2(2, 3), Vec2(3, 1)},     {Vec2(3, 3), Vec2(5, 1)},
                          {Vec2(-2, 2), Vec2(6, 2)}, {Vec2(3, 3.5), Vec2(5, 1.5)}, {Vec2(5, -1), Vec2(5, 3)}};
  for (const auto& e : ends)
    CHECK(segment_intersects_rect(e[0], e[1], box) == segment_intersects_rect(e[1], e[0], box));
}
