#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "cecbs/core/obstacle.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

std::string polygon_error(std::vector<Vec2> vertices) {
  try {
    Obstacle::polygon(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string circle_error(const Vec2& c, double r) {
  try {
    Obstacle::circle(c, r);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

// A random convex polygon: points on a circle at sorted random angles.
Obstacle random_polygon(Rng& rng) {
  const Vec2 c(uniform(rng, -5, 5), uniform(rng, -5, 5));
  const double r = uniform(rng, 0.5, 3);
  const int n = 3 + static_cast<int>(uniform(rng, 0, 6));
  std::vector<double> angles;
  for (int k = 0; k < n; ++k) angles.push_back(2.0 * std::numbers::pi * (k + uniform(rng, 0.1, 0.9)) / n);
  std::vector<Vec2> v;
  for (double a : angles) v.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  return Obstacle::polygon(v);
}

Obstacle random_obstacle(Rng& rng, int kind) {
  if (kind == 0) {
    const Vec2 a(uniform(rng, -5, 5), uniform(rng, -5, 5));
    return Rect{a, a + Vec2(uniform(rng, 0, 3), uniform(rng, 0, 3))};
  }
  if (kind == 1)
    return Obstacle::circle(Vec2(uniform(rng, -5, 5), uniform(rng, -5, 5)), uniform(rng, 0.1, 3));
  return random_polygon(rng);
}

}  // namespace

TEST_CASE("Obstacle: a box is the rectangle, with its text as before", "[obstacle]") {
  const Obstacle o(Vec2(1, 2), Vec2(3, 5));
  CHECK(o.is_box());
  CHECK(o.box().min == Vec2(1, 2));
  CHECK(o.bounding_box().max == Vec2(3, 5));
  CHECK(o.distance(Vec2(0, 2)) == 1.0);
  CHECK(o.contains(Vec2(3, 5)));
  CHECK(o.describe() == "[[1, 2], [3, 5]]");
  CHECK_THROWS_AS(o.radius(), std::logic_error);
  CHECK_THROWS_AS(o.vertices(), std::logic_error);
}

TEST_CASE("Obstacle: a circle is closed and its distances are exact", "[obstacle]") {
  const Obstacle o = Obstacle::circle(Vec2(5, 5), 2);
  CHECK(o.is_circle());
  CHECK(o.contains(Vec2(7, 5)));
  CHECK_FALSE(o.contains(Vec2(7.000001, 5)));
  CHECK(o.distance(Vec2(10, 5)) == 3.0);
  CHECK(o.distance(Vec2(5, 5)) == 0.0);
  // The segment y = 8 passes at 3 from the centre: 1 from the circle.
  CHECK(o.segment_distance(Vec2(0, 8), Vec2(10, 8)) == 1.0);
  CHECK(o.bounding_box().min == Vec2(3, 3));
  CHECK(o.describe() == "{type: circle, center: [5, 5], radius: 2}");
  CHECK_THROWS_AS(o.box(), std::logic_error);
}

TEST_CASE("Obstacle: bad circles and polygons name the problem and the vertex", "[obstacle][reject]") {
  CHECK(circle_error(Vec2(0, 0), 0.0) == "Obstacle::circle: radius must be finite and > 0 (got 0)");
  CHECK(circle_error(Vec2(0, 0), -1.0) == "Obstacle::circle: radius must be finite and > 0 (got -1)");
  CHECK(circle_error(Vec2(NAN, 0), 1.0) == "Obstacle::circle: the centre [.nan, 0] is not finite");
  CHECK(polygon_error({{0, 0}, {1, 0}}) == "Obstacle::polygon: needs at least 3 vertices (got 2)");
  CHECK(polygon_error({{0, 0}, {0, 1}, {1, 0}}) ==
        "Obstacle::polygon: vertices are in clockwise order (expected counter-clockwise)");
  CHECK(polygon_error({{0, 0}, {1, 0}, {2, 0}, {1, 1}}) ==
        "Obstacle::polygon: vertex 1 (1, 0) is collinear with its neighbours");
  CHECK(polygon_error({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}) ==
        "Obstacle::polygon: not convex at vertex 2 (1, 0.5)");
  CHECK(polygon_error({{0, 0}, {1, 0}, {1, 0}, {0, 1}}) ==
        "Obstacle::polygon: vertices 1 and 2 coincide at (1, 0)");
  // A polygon need not contain the origin (unlike a body).
  CHECK(polygon_error({{10, 10}, {12, 10}, {11, 12}}) == "(accepted)");
}

TEST_CASE("Obstacle: point and segment distances agree with a dense sampling", "[obstacle][property]") {
  Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Obstacle o = random_obstacle(rng, trial % 3);
    const Vec2 a(uniform(rng, -9, 9), uniform(rng, -9, 9));
    const Vec2 b = trial % 7 == 0 ? a : Vec2(uniform(rng, -9, 9), uniform(rng, -9, 9));
    const double d = o.segment_distance(a, b);
    // The least point distance along the segment, sampled: never below the
    // exact segment distance, and close above it.
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int kSamples = 4000;
    for (int k = 0; k <= kSamples; ++k) sampled = std::min(sampled, o.distance(a + (b - a) * k / kSamples));
    CHECK(d <= sampled + 1e-12);
    CHECK(sampled - d <= (b - a).norm() / kSamples + 1e-9);
    // Containment is distance 0, and every contained point is in the bounding box.
    const Rect box = o.bounding_box();
    for (int k = 0; k < 20; ++k) {
      const Vec2 p(uniform(rng, -9, 9), uniform(rng, -9, 9));
      CHECK(o.contains(p) == (o.distance(p) == 0.0));
      if (o.contains(p)) CHECK(box.contains(p));
    }
  }
}

TEST_CASE("Obstacle: mapping by a similarity maps every point", "[obstacle]") {
  auto point = [](const Vec2& p) { return Vec2(2.0 * p + Vec2(1, -1)); };
  auto length = [](double x) { return 2.0 * x; };
  const Obstacle c = Obstacle::circle(Vec2(1, 1), 0.5).mapped(point, length);
  CHECK(c == Obstacle::circle(Vec2(3, 1), 1.0));
  const Obstacle p = Obstacle::polygon({{0, 0}, {1, 0}, {0, 1}}).mapped(point, length);
  CHECK(p == Obstacle::polygon({{1, -1}, {3, -1}, {1, 1}}));
  const Obstacle b = Obstacle(Vec2(0, 0), Vec2(1, 1)).mapped(point, length);
  CHECK(b == Obstacle(Vec2(1, -1), Vec2(3, 1)));
  CHECK_FALSE(b == c);
}
