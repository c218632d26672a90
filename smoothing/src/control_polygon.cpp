#include "control_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "knot_vector.hpp"

namespace cecbs {

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& why) {
  throw std::invalid_argument(where + ": " + why);
}

void check_polygon(const char* where, const std::vector<Vec2>& pts, int degree) {
  if (degree < 1) bad(where, "degree must be >= 1 (got " + std::to_string(degree) + ")");
  if (pts.size() < 2) bad(where, "needs at least 2 points (got " + std::to_string(pts.size()) + ")");
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) bad(where, "point " + std::to_string(i) + " is not finite");
    if (i > 0 && pts[i] == pts[i - 1]) {
      bad(where, "points " + std::to_string(i - 1) + " and " + std::to_string(i) + " coincide");
    }
  }
}

// Distance from a vertex at which its inserted points end, on a segment of
// length `len`: see the header.
double insertion_reach(double hug, double len) {
  constexpr double kMaxShare = 1.0 / 3.0;
  constexpr double kMinShare = 1e-9;
  return std::clamp(hug, kMinShare * len, kMaxShare * len);
}
}  // namespace

std::vector<Vec2> refine_control_polygon(const std::vector<Vec2>& raw, int degree, double hug) {
  check_polygon("refine_control_polygon", raw, degree);
  if (!(hug >= 0.0) || !std::isfinite(hug)) {
    std::ostringstream msg;
    msg << "hug distance must be finite and >= 0 (got " << hug << ")";
    bad("refine_control_polygon", msg.str());
  }
  const int inserted = degree - 1;
  std::vector<Vec2> out;
  out.reserve(raw.size() + 2 * static_cast<std::size_t>(inserted) * raw.size());
  out.push_back(raw.front());
  for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
    const Vec2 v = raw[i];
    const Vec2 to_prev = raw[i - 1] - v;
    const Vec2 to_next = raw[i + 1] - v;
    const double reach_in = insertion_reach(hug, to_prev.norm());
    const double reach_out = insertion_reach(hug, to_next.norm());
    // Outermost first on the way in, so the polygon keeps the path's order.
    for (int j = inserted; j >= 1; --j) {
      out.push_back(v + (reach_in * j / inserted) * to_prev.normalized());
    }
    out.push_back(v);
    for (int j = 1; j <= inserted; ++j) {
      out.push_back(v + (reach_out * j / inserted) * to_next.normalized());
    }
  }
  out.push_back(raw.back());
  return out;
}

BSplineCurve control_point_curve(std::vector<Vec2> control_points, int degree, KnotPlacement knots) {
  check_polygon("control_point_curve", control_points, degree);
  const int p = std::min(degree, static_cast<int>(control_points.size()) - 1);
  std::vector<double> u = knots == KnotPlacement::Uniform
                              ? uniform_knots(control_points.size(), p)
                              : averaged_knots(chord_length_parameters(control_points), p);
  return BSplineCurve(p, std::move(u), std::move(control_points));
}

}  // namespace cecbs
