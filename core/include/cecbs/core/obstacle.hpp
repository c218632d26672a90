#pragma once
// A map obstacle: a closed convex set of one of three shapes, an axis-aligned
// box, a circle (a disk of positive radius), or a convex polygon whose
// vertices run counter-clockwise. Every check treats it as closed: touching it
// is a collision. A non-convex obstacle is given as several convex ones.

#include <functional>
#include <string>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

class Obstacle {
 public:
  enum class Kind { Box, Circle, Polygon };

  // The box [min, max]. Not checked here (min <= max is check_scenario's and
  // CollisionWorld's), so that a scenario with a bad box can still be read and
  // reported with its file position.
  Obstacle(const Rect& box) : kind_(Kind::Box), box_(box) {}  // NOLINT: a box is an obstacle
  Obstacle(const Vec2& min, const Vec2& max) : Obstacle(Rect{min, max}) {}
  // The closed disk of `radius` about `center`. Throws std::invalid_argument
  // unless the centre is finite and the radius finite and > 0.
  static Obstacle circle(const Vec2& center, double radius);
  // The closed convex polygon. Throws std::invalid_argument, naming the
  // problem and the vertex, as check_convex_outline (convex_polygon.hpp) does.
  static Obstacle polygon(std::vector<Vec2> vertices);

  Kind kind() const { return kind_; }
  bool is_box() const { return kind_ == Kind::Box; }
  bool is_circle() const { return kind_ == Kind::Circle; }
  bool is_polygon() const { return kind_ == Kind::Polygon; }
  // The box. Throws std::logic_error unless is_box().
  const Rect& box() const;
  // The circle's centre and radius. Throw std::logic_error unless is_circle().
  const Vec2& center() const;
  double radius() const;
  // The polygon's vertices, counter-clockwise. Throws std::logic_error unless
  // is_polygon().
  const std::vector<Vec2>& vertices() const;

  // The least axis-aligned box that contains the obstacle.
  Rect bounding_box() const;
  // Whether the closed obstacle contains p.
  bool contains(const Vec2& p) const;
  // Euclidean distance from p to the obstacle (0 inside or on it).
  double distance(const Vec2& p) const;
  // Distance from the closed segment [a, b] (a == b allowed) to the obstacle
  // (0 when they meet).
  double segment_distance(const Vec2& a, const Vec2& b) const;
  // As YAML flow text: "[[0, 0], [1, 2]]" (a box: min and max),
  // "{type: circle, center: [5, 5], radius: 2}",
  // "{type: polygon, vertices: [[0, 0], [1, 0], [0, 1]]}".
  std::string describe() const;

  // The obstacle with every point mapped by `point` and the circle's radius by
  // `length`: for a change of frame (a similarity), which keeps the shape
  // valid, so the result is not checked again.
  Obstacle mapped(const std::function<Vec2(const Vec2&)>& point,
                  const std::function<double(double)>& length) const;

  friend bool operator==(const Obstacle& a, const Obstacle& b);

 private:
  Obstacle() = default;
  Kind kind_ = Kind::Box;
  Rect box_;                    // Box
  Vec2 center_{0.0, 0.0};       // Circle
  double radius_ = 0.0;         // Circle
  std::vector<Vec2> vertices_;  // Polygon
};

// The bounding box of each obstacle, in order (for broadphases).
std::vector<Rect> bounding_boxes(const std::vector<Obstacle>& obstacles);

}  // namespace cecbs
