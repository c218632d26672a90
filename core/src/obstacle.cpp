#include "cecbs/core/obstacle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/number_text.hpp"

namespace cecbs {

namespace {

const char* kind_name(Obstacle::Kind kind) {
  switch (kind) {
    case Obstacle::Kind::Box:
      return "box";
    case Obstacle::Kind::Circle:
      return "circle";
    case Obstacle::Kind::Polygon:
      return "polygon";
  }
  return "?";
}

[[noreturn]] void wrong_kind(const char* accessor, Obstacle::Kind kind) {
  throw std::logic_error(std::string("Obstacle::") + accessor + ": the obstacle is a " + kind_name(kind));
}

}  // namespace

Obstacle Obstacle::circle(const Vec2& center, double radius) {
  if (!center.allFinite()) {
    throw std::invalid_argument("Obstacle::circle: the centre " + format_point(center) + " is not finite");
  }
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw std::invalid_argument("Obstacle::circle: radius must be finite and > 0 (got " +
                                format_number(radius) + ")");
  }
  Obstacle o;
  o.kind_ = Kind::Circle;
  o.center_ = center;
  o.radius_ = radius;
  return o;
}

Obstacle Obstacle::polygon(std::vector<Vec2> vertices) {
  check_convex_outline(vertices, "Obstacle::polygon");
  Obstacle o;
  o.kind_ = Kind::Polygon;
  o.vertices_ = std::move(vertices);
  return o;
}

const Rect& Obstacle::box() const {
  if (kind_ != Kind::Box) wrong_kind("box", kind_);
  return box_;
}

const Vec2& Obstacle::center() const {
  if (kind_ != Kind::Circle) wrong_kind("center", kind_);
  return center_;
}

double Obstacle::radius() const {
  if (kind_ != Kind::Circle) wrong_kind("radius", kind_);
  return radius_;
}

const std::vector<Vec2>& Obstacle::vertices() const {
  if (kind_ != Kind::Polygon) wrong_kind("vertices", kind_);
  return vertices_;
}

Rect Obstacle::bounding_box() const {
  switch (kind_) {
    case Kind::Box:
      return box_;
    case Kind::Circle:
      return Rect{center_ - Vec2(radius_, radius_), center_ + Vec2(radius_, radius_)};
    case Kind::Polygon: {
      Rect out{vertices_.front(), vertices_.front()};
      for (const Vec2& v : vertices_) {
        out.min = out.min.cwiseMin(v);
        out.max = out.max.cwiseMax(v);
      }
      return out;
    }
  }
  return box_;
}

bool Obstacle::contains(const Vec2& p) const {
  switch (kind_) {
    case Kind::Box:
      return box_.contains(p);
    case Kind::Circle:
      return (p - center_).squaredNorm() <= radius_ * radius_;
    case Kind::Polygon:
      return convex_contains(vertices_, p);
  }
  return false;
}

double Obstacle::distance(const Vec2& p) const {
  switch (kind_) {
    case Kind::Box:
      return box_.distance(p);
    case Kind::Circle:
      return std::max(0.0, (p - center_).norm() - radius_);
    case Kind::Polygon:
      return convex_point_distance(vertices_, p);
  }
  return 0.0;
}

double Obstacle::segment_distance(const Vec2& a, const Vec2& b) const {
  switch (kind_) {
    case Kind::Box:
      return convex_distance({a, b}, rect_polygon(box_));
    case Kind::Circle:
      return std::max(0.0, point_segment_distance(center_, a, b) - radius_);
    case Kind::Polygon:
      return convex_distance({a, b}, vertices_);
  }
  return 0.0;
}

std::string Obstacle::describe() const {
  switch (kind_) {
    case Kind::Box:
      return format_rect(box_);
    case Kind::Circle:
      return "{type: circle, center: " + format_point(center_) + ", radius: " + format_number(radius_) + "}";
    case Kind::Polygon: {
      std::string out = "{type: polygon, vertices: [";
      for (std::size_t i = 0; i < vertices_.size(); ++i) out += (i ? ", " : "") + format_point(vertices_[i]);
      return out + "]}";
    }
  }
  return "";
}

Obstacle Obstacle::mapped(const std::function<Vec2(const Vec2&)>& point,
                          const std::function<double(double)>& length) const {
  Obstacle o = *this;
  o.box_ = Rect{point(box_.min), point(box_.max)};
  o.center_ = point(center_);
  o.radius_ = length(radius_);
  for (Vec2& v : o.vertices_) v = point(v);
  return o;
}

bool operator==(const Obstacle& a, const Obstacle& b) {
  if (a.kind_ != b.kind_) return false;
  switch (a.kind_) {
    case Obstacle::Kind::Box:
      return a.box_.min == b.box_.min && a.box_.max == b.box_.max;
    case Obstacle::Kind::Circle:
      return a.center_ == b.center_ && a.radius_ == b.radius_;
    case Obstacle::Kind::Polygon:
      return a.vertices_ == b.vertices_;
  }
  return false;
}

std::vector<Rect> bounding_boxes(const std::vector<Obstacle>& obstacles) {
  std::vector<Rect> out;
  out.reserve(obstacles.size());
  for (const Obstacle& o : obstacles) out.push_back(o.bounding_box());
  return out;
}

}  // namespace cecbs
