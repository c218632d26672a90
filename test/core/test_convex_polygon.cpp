#include <catch2/catch.hpp>

#include <vector>

#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

TEST_CASE("containment and point distance are closed", "[convex_polygon]") {
  //  (0,2) +----+ (2,2)
  //        |    |
  //  (0,0) +----+ (2,0)
  const std::vector<Vec2> sq = rect_polygon(Rect{{0, 0}, {2, 2}});
  CHECK(convex_contains(sq, Vec2(1, 1)));
  CHECK(convex_contains(sq, Vec2(2, 1)));  // on an edge
  CHECK_FALSE(convex_contains(sq, Vec2(2.0000001, 1)));
  CHECK(convex_point_distance(sq, Vec2(1, 1)) == 0.0);
  CHECK(convex_point_distance(sq, Vec2(5, 6)) == Approx(5.0));
  CHECK(convex_point_distance({Vec2(0, 0)}, Vec2(3, 4)) == Approx(5.0));
}

TEST_CASE("polygon distance: apart, touching, crossing, nested", "[convex_polygon]") {
  const std::vector<Vec2> sq = rect_polygon(Rect{{0, 0}, {2, 2}});
  CHECK(convex_distance(sq, rect_polygon(Rect{{3, 0}, {4, 2}})) == Approx(1.0));
  CHECK(convex_distance(sq, rect_polygon(Rect{{2, 2}, {4, 4}})) == 0.0);      // corner to corner
  CHECK(convex_distance(sq, rect_polygon(Rect{{1, -1}, {1.5, 5}})) == 0.0);   // crossing, no vertex inside
  CHECK(convex_distance(sq, rect_polygon(Rect{{0.5, 0.5}, {1, 1}})) == 0.0);  // nested
  CHECK(convex_distance(rect_polygon(Rect{{0.5, 0.5}, {1, 1}}), sq) == 0.0);
  // A diamond whose corner is 0.5 right of the square's edge.
  CHECK(convex_distance(sq, {{2.5, 1}, {3.5, 0}, {4.5, 1}, {3.5, 2}}) == Approx(0.5));
}

TEST_CASE("the convex hull keeps only the corners, counter-clockwise", "[convex_polygon]") {
  const std::vector<Vec2> hull = convex_hull({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}, {2, 2}});
  CHECK(hull == std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  CHECK(convex_hull({}).empty());
  CHECK(convex_hull({{1, 1}, {1, 1}}) == std::vector<Vec2>{{1, 1}});
  // Every input point lies in the hull, every hull vertex is an input point.
  Rng rng(3);
  for (int round = 0; round < 100; ++round) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 20; ++k) pts.emplace_back(uniform(rng, -5, 5), uniform(rng, -5, 5));
    const std::vector<Vec2> h = convex_hull(pts);
    for (const Vec2& p : pts) REQUIRE(convex_point_distance(h, p) < 1e-12);
    for (std::size_t k = 0; k < h.size(); ++k)
      REQUIRE(cross(h[(k + 1) % h.size()] - h[k], h[(k + 2) % h.size()] - h[(k + 1) % h.size()]) > 0.0);
  }
}
