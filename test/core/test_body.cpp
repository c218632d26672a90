#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "cecbs/core/body.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

// The what() of the std::invalid_argument that Body::polygon(v) throws.
std::string polygon_error(std::vector<Vec2> v) {
  try {
    Body::polygon(std::move(v));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("Body::polygon accepted the vertices");
  return "";
}

}  // namespace

TEST_CASE("a disk keeps its radius and is its own bounding and inscribed circle", "[body]") {
  const Body d = Body::disk(2.5);
  CHECK(d.is_disk());
  CHECK_FALSE(d.is_polygon());
  CHECK(d.radius() == 2.5);
  CHECK(d.bounding_radius() == 2.5);
  CHECK(d.inscribed_radius() == 2.5);
  CHECK(d.inflated(0.5) == Body::disk(3.0));
  CHECK(d.describe() == "disk(r=2.5)");
  CHECK_THROWS_WITH(d.vertices(), "Body::vertices: body is not a polygon (disk(r=2.5))");
  CHECK_THROWS_WITH(Body::disk(0.0), "Body::disk: radius must be finite and > 0 (got 0)");
}

TEST_CASE("a box is the centred rectangle, length along body x", "[body]") {
  //   y
  //   |  (-2, 1) +-------+ (2, 1)
  //   |          |   o   |          o = reference point
  //   |  (-2,-1) +-------+ (2,-1)
  const Body b = Body::box(4.0, 2.0);
  REQUIRE(b.is_polygon());
  CHECK(b.vertices() == std::vector<Vec2>{{2, -1}, {2, 1}, {-2, 1}, {-2, -1}});
  CHECK(b.bounding_radius() == Approx(std::sqrt(5.0)));
  CHECK(b.inscribed_radius() == Approx(1.0));
  CHECK_THROWS_WITH(b.radius(),
                    "Body::radius: body is not a disk (polygon(4 vertices, r_bound=2.23607, r_in=1))");
  CHECK_THROWS_WITH(Body::box(4.0, -1.0), "Body::box: width must be finite and > 0 (got -1)");
  CHECK_THROWS_WITH(Body::box(NAN, 1.0), "Body::box: length must be finite and > 0 (got nan)");
}

TEST_CASE("polygon errors say which rule and which vertex", "[body][reject]") {
  CHECK(polygon_error({{1, 0}, {0, 1}}) == "Body::polygon: needs at least 3 vertices (got 2)");
  CHECK(polygon_error({{1, 0}, {0, NAN}, {-1, -1}}) == "Body::polygon: vertex 1 (0, nan) is not finite");
  CHECK(polygon_error({{1, 0}, {1, 0}, {0, 1}, {-1, -1}}) ==
        "Body::polygon: vertices 0 and 1 coincide at (1, 0)");
  // (1, 0) - (1, 1) - (1, 2): vertex 1 is on the edge from 0 to 2.
  CHECK(polygon_error({{1, -1}, {1, 1}, {1, 2}, {-1, 0}}) ==
        "Body::polygon: vertex 1 (1, 1) is collinear with its neighbours");
  CHECK(polygon_error({{1, -1}, {-1, 0}, {1, 1}}) ==
        "Body::polygon: vertices are in clockwise order (expected counter-clockwise)");
  // An arrow head whose notch, vertex 3, turns right:
  //   (-1, 1) 2
  //            \  ---___
  //          3 >         1 (2, 0)
  //            /  ---
  //  (-1, -1) 0
  CHECK(polygon_error({{-1, -1}, {2, 0}, {-1, 1}, {-0.5, 0}}) ==
        "Body::polygon: not convex at vertex 3 (-0.5, 0)");
  // A pentagram turns left at every vertex but winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = std::numbers::pi / 2 + 4 * std::numbers::pi * k / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  CHECK(polygon_error(star) == "Body::polygon: the outline intersects itself (it winds 2 times around)");
  CHECK(polygon_error({{1, -1}, {2, 1}, {1, 1}}) ==
        "Body::polygon: the reference point (0, 0) is not strictly inside: it is on or outside the edge from "
        "vertex 2 to vertex 0");
  CHECK(polygon_error({{0, 0}, {3, 1}, {1, 3}}) ==
        "Body::polygon: the reference point (0, 0) is not strictly inside: it is on or outside the edge from "
        "vertex 0 to vertex 1");
}

TEST_CASE("outline places the polygon at the pose, counter-clockwise", "[body]") {
  const Body b = Body::box(4.0, 2.0);
  const std::vector<Vec2> o = b.outline(Vec2(10, 20), std::numbers::pi / 2);
  REQUIRE(o.size() == 4);
  // Turned a quarter: body x is world y, so (2, -1) -> (10 + 1, 20 + 2).
  CHECK(o[0].x() == Approx(11.0));
  CHECK(o[0].y() == Approx(22.0));
  CHECK(o[2].x() == Approx(9.0));
  CHECK(o[2].y() == Approx(18.0));
  CHECK(cross(o[1] - o[0], o[2] - o[1]) > 0.0);
}

TEST_CASE("a disk's outline circumscribes it", "[body]") {
  const Body d = Body::disk(3.0);
  const std::vector<Vec2> o = d.outline(Vec2(1, 2), 0.3);
  REQUIRE(o.size() == 32);
  for (std::size_t k = 0; k < o.size(); ++k) {
    const Vec2 mid = 0.5 * (o[k] + o[(k + 1) % o.size()]);
    CHECK((mid - Vec2(1, 2)).norm() == Approx(3.0).epsilon(1e-12));
    CHECK((o[k] - Vec2(1, 2)).norm() > 3.0);
  }
}

TEST_CASE("inflated polygons contain the Minkowski sum and are mitered", "[body]") {
  const Body b = Body::box(4.0, 2.0).inflated(0.5);
  CHECK(b.vertices()[0].x() == Approx(2.5));
  CHECK(b.vertices()[0].y() == Approx(-1.5));
  CHECK(b.inscribed_radius() == Approx(1.5));
  CHECK(Body::box(4.0, 2.0).inflated(0.0) == Body::box(4.0, 2.0));
  // Random convex polygons: points at distance m from the body lie in the
  // inflated body, and every edge of the inflated body is its edge moved out by m.
  Rng rng(5);
  for (int round = 0; round < 200; ++round) {
    const int n = 3 + static_cast<int>(uniform(rng, 0.0, 6.0));
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
      const double a = 2 * std::numbers::pi * (k + uniform(rng, 0.1, 0.9)) / n;
      const double r = uniform(rng, 0.5, 3.0);
      v.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    std::vector<Vec2> hull = convex_hull(v);
    if (hull.size() < 3 || !convex_contains(hull, Vec2(0, 0)) ||
        convex_point_distance(hull, Vec2(0, 0)) != 0.0)
      continue;
    bool origin_inside = true;
    for (std::size_t k = 0; k < hull.size(); ++k)
      origin_inside = origin_inside && cross(hull[(k + 1) % hull.size()] - hull[k], -hull[k]) > 1e-6;
    if (!origin_inside) continue;
    const Body body = Body::polygon(hull);
    const double m = uniform(rng, 0.01, 2.0);
    const Body grown = body.inflated(m);
    for (int s = 0; s < 50; ++s) {
      const double a = uniform(rng, 0.0, 2 * std::numbers::pi);
      // Walk out from the origin until the distance to the body reaches m.
      const Vec2 dir(std::cos(a), std::sin(a));
      double lo = 0.0;
      double hi = 100.0;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (convex_point_distance(hull, mid * dir) < m ? lo : hi) = mid;
      }
      REQUIRE(convex_point_distance(grown.vertices(), lo * dir) <= 1e-12 * m);
    }
    // Edge k of the grown body lies on edge k's line moved out by m.
    const std::vector<Vec2>& g = grown.vertices();
    REQUIRE(g.size() == hull.size());
    for (std::size_t k = 0; k < g.size(); ++k) {
      const Vec2 e = (hull[(k + 1) % hull.size()] - hull[k]).normalized();
      CHECK(cross(e, g[k] - hull[k]) == Approx(-m).epsilon(1e-9));
      CHECK(cross(e, g[(k + 1) % g.size()] - hull[k]) == Approx(-m).epsilon(1e-9));
    }
  }
}
