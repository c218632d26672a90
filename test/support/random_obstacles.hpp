#pragma once
// Random obstacles of every shape (box, circle, convex polygon) for the
// property tests of the collision checks.

#include <stdexcept>
#include <utility>
#include <vector>

#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/obstacle.hpp"
#include "cecbs/core/random.hpp"

namespace cecbs::test {

// A circle of radius in [size / 10, size / 2] about a centre in [lo, hi]^2.
inline Obstacle random_circle(Rng& rng, double lo, double hi, double size) {
  return Obstacle::circle(Vec2(uniform(rng, lo, hi), uniform(rng, lo, hi)),
                          uniform(rng, 0.1 * size, 0.5 * size));
}

// The convex hull of 3 to 8 random points within a square of side `size`
// whose corner lies in [lo, hi]^2 (drawn again until the hull is a valid
// outline: at least 3 vertices, none collinear).
inline Obstacle random_polygon(Rng& rng, double lo, double hi, double size) {
  const Vec2 corner(uniform(rng, lo, hi), uniform(rng, lo, hi));
  for (;;) {
    std::vector<Vec2> points;
    const int n = 3 + static_cast<int>(uniform_index(rng, 6));
    for (int k = 0; k < n; ++k) points.push_back(corner + Vec2(uniform(rng, 0, size), uniform(rng, 0, size)));
    std::vector<Vec2> hull = convex_hull(std::move(points));
    if (hull.size() < 3) continue;
    try {
      return Obstacle::polygon(std::move(hull));
    } catch (const std::invalid_argument&) {
      // nearly collinear: draw again
    }
  }
}

// A box with sides in [1, size] and its lower corner in [lo, hi]^2.
inline Obstacle random_box(Rng& rng, double lo, double hi, double size) {
  const Vec2 min(uniform(rng, lo, hi), uniform(rng, lo, hi));
  return Obstacle(Rect{min, min + Vec2(uniform(rng, 1, size), uniform(rng, 1, size))});
}

// n obstacles, each a box, a circle or a polygon with equal chance.
inline std::vector<Obstacle> random_obstacles(Rng& rng, int n, double lo, double hi, double size) {
  std::vector<Obstacle> out;
  for (int i = 0; i < n; ++i) {
    const auto pick = uniform_index(rng, 3);
    out.push_back(pick == 0   ? random_box(rng, lo, hi, size)
                  : pick == 1 ? random_circle(rng, lo, hi, size)
                              : random_polygon(rng, lo, hi, size));
  }
  return out;
}

}  // namespace cecbs::test
