#include "cecbs/core/body.hpp"

#include "cecbs/core/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

namespace cecbs {

namespace {

// Vertices of the disk outline (Body::outline).
constexpr int kDiskOutlineSides = 32;

// The checks of Body::polygon, in the order of its contract.
void check_polygon(const std::vector<Vec2>& v) {
  check_convex_outline(v, "Body::polygon");
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    if (cross(e, -v[i]) <= 0.0)
      throw std::invalid_argument(
          "Body::polygon: the reference point (0, 0) is not strictly inside: it is on or outside the edge "
          "from "
          "vertex " +
          std::to_string(i) + " to vertex " + std::to_string((i + 1) % n));
  }
}

double farthest_vertex(const std::vector<Vec2>& v) {
  double r = 0.0;
  for (const Vec2& p : v) r = std::max(r, p.norm());
  return r;
}

// Distance from (0, 0) to the nearest edge line (0 is inside every edge).
double nearest_edge_line(const std::vector<Vec2>& v) {
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    r = std::min(r, cross(e, -v[i]) / e.norm());
  }
  return r;
}

Vec2 outward_normal(const Vec2& a, const Vec2& b) {
  const Vec2 e = (b - a).normalized();
  return Vec2(e.y(), -e.x());  // right of a counter-clockwise edge
}

}  // namespace

Body Body::disk(double radius) {
  if (!std::isfinite(radius) || radius <= 0.0) {
    std::ostringstream msg;
    msg << "Body::disk: radius must be finite and > 0 (got " << radius << ")";
    throw std::invalid_argument(msg.str());
  }
  return Body(Kind::Disk, radius, radius, {});
}

Body Body::box(double length, double width) {
  for (const auto& [name, value] : {std::pair{"length", length}, std::pair{"width", width}}) {
    if (!std::isfinite(value) || value <= 0.0) {
      std::ostringstream msg;
      msg << "Body::box: " << name << " must be finite and > 0 (got " << value << ")";
      throw std::invalid_argument(msg.str());
    }
  }
  const double hl = 0.5 * length;
  const double hw = 0.5 * width;
  return polygon({Vec2(hl, -hw), Vec2(hl, hw), Vec2(-hl, hw), Vec2(-hl, -hw)});
}

Body Body::polygon(std::vector<Vec2> vertices) {
  check_polygon(vertices);
  const double r_bound = farthest_vertex(vertices);
  const double r_in = nearest_edge_line(vertices);
  return Body(Kind::Polygon, r_bound, r_in, std::move(vertices));
}

double Body::radius() const {
  if (kind_ != Kind::Disk) throw std::logic_error("Body::radius: body is not a disk (" + describe() + ")");
  return bounding_radius_;
}

const std::vector<Vec2>& Body::vertices() const {
  if (kind_ != Kind::Polygon)
    throw std::logic_error("Body::vertices: body is not a polygon (" + describe() + ")");
  return vertices_;
}

Body Body::inflated(double margin) const {
  if (!std::isfinite(margin) || margin < 0.0) {
    std::ostringstream msg;
    msg << "Body::inflated: margin must be finite and >= 0 (got " << margin << ")";
    throw std::invalid_argument(msg.str());
  }
  if (margin == 0.0) return *this;
  if (kind_ == Kind::Disk) return disk(bounding_radius_ + margin);
  // Vertex i moves to the meeting point of the two offset edge lines through
  // it: v + m (n_prev + n_next) / (1 + n_prev . n_next), which satisfies
  // (x - v) . n = m for both normals. Convexity keeps 1 + n.n > 0.
  const std::size_t n = vertices_.size();
  std::vector<Vec2> grown(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 n_prev = outward_normal(vertices_[(i + n - 1) % n], vertices_[i]);
    const Vec2 n_next = outward_normal(vertices_[i], vertices_[(i + 1) % n]);
    grown[i] = vertices_[i] + margin * (n_prev + n_next) / (1.0 + n_prev.dot(n_next));
  }
  return polygon(std::move(grown));
}

namespace {

// cos and sin of theta, exactly 0 and +-1 where theta is a whole multiple of
// pi / 2 as doubles compute it (0.5 * pi, pi, -0.5 * pi, ...): std::cos gives
// 6e-17 there, which would tilt a body square to the axes and push a corner
// that touches the bounds from inside just outside them.
void cos_sin(double theta, double& c, double& s) {
  const double quarter = 0.5 * std::numbers::pi;
  const double k = std::round(theta / quarter);
  if (std::abs(k) < 1e6 && theta == k * quarter) {
    static constexpr double kCos[4] = {1.0, 0.0, -1.0, 0.0};
    static constexpr double kSin[4] = {0.0, 1.0, 0.0, -1.0};
    const int m = static_cast<int>(std::fmod(std::fmod(k, 4.0) + 4.0, 4.0));
    c = kCos[m];
    s = kSin[m];
    return;
  }
  c = std::cos(theta);
  s = std::sin(theta);
}

}  // namespace

std::vector<Vec2> Body::outline(const Vec2& p, double theta) const {
  double c = 1.0;
  double s = 0.0;
  cos_sin(theta, c, s);
  std::vector<Vec2> out;
  if (kind_ == Kind::Polygon) {
    out.reserve(vertices_.size());
    for (const Vec2& v : vertices_)
      out.emplace_back(p.x() + c * v.x() - s * v.y(), p.y() + s * v.x() + c * v.y());
    return out;
  }
  // A regular polygon whose edge midpoints lie on the circle: its vertices sit
  // at r / cos(pi / N).
  const double step = 2.0 * std::numbers::pi / kDiskOutlineSides;
  const double r = bounding_radius_ / std::cos(0.5 * step);
  out.reserve(kDiskOutlineSides);
  for (int k = 0; k < kDiskOutlineSides; ++k) {
    const double a = theta + step * k;
    out.emplace_back(p.x() + r * std::cos(a), p.y() + r * std::sin(a));
  }
  return out;
}

std::string Body::describe() const {
  std::ostringstream out;
  if (kind_ == Kind::Disk) {
    out << "disk(r=" << bounding_radius_ << ")";
  } else {
    out << "polygon(" << vertices_.size() << " vertices, r_bound=" << bounding_radius_
        << ", r_in=" << inscribed_radius_ << ")";
  }
  return out.str();
}

}  // namespace cecbs
