#include "cecbs/smoothing/bspline_curve.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "bspline_basis.hpp"

namespace cecbs {

namespace {
[[noreturn]] void bad(const std::string& why) {
  throw std::invalid_argument("BSplineCurve: " + why);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_knots(int degree, const std::vector<double>& knots, std::size_t n_ctrl) {
  const auto p = static_cast<std::size_t>(degree);
  if (knots.size() != n_ctrl + p + 1) {
    bad("degree " + std::to_string(degree) + " with " + std::to_string(n_ctrl) + " control points needs " +
        std::to_string(n_ctrl + p + 1) + " knots (got " + std::to_string(knots.size()) + ")");
  }
  for (std::size_t k = 0; k < knots.size(); ++k) {
    if (!std::isfinite(knots[k])) bad("knot " + std::to_string(k) + " is not finite");
    if (k > 0 && knots[k] < knots[k - 1]) bad("knots decrease at index " + std::to_string(k));
  }
  const double a = knots[p];
  const double b = knots[n_ctrl];
  if (!(a < b)) bad("empty domain [" + num(a) + ", " + num(b) + "]");
  if (knots.front() != a || knots.back() != b) {
    bad("knot vector is not clamped: the first and last " + std::to_string(p + 1) + " knots must be equal");
  }
  std::size_t multiplicity = 0;
  for (std::size_t k = p + 1; k < n_ctrl; ++k) {
    if (!(knots[k] > a && knots[k] < b)) {
      bad("interior knot " + std::to_string(k) + " = " + num(knots[k]) + " is not inside (" + num(a) + ", " +
          num(b) + ")");
    }
    multiplicity = knots[k] == knots[k - 1] ? multiplicity + 1 : 1;
    if (multiplicity > p) bad("interior knot " + num(knots[k]) + " has multiplicity above the degree");
  }
}
}  // namespace

BSplineCurve::BSplineCurve(int degree, std::vector<double> knots, std::vector<Vec2> control_points)
    : degree_(degree), knots_(std::move(knots)), control_points_(std::move(control_points)) {
  if (degree_ < 1 || degree_ > kMaxSplineDegree) {
    bad("degree must be in [1, " + std::to_string(kMaxSplineDegree) + "] (got " + std::to_string(degree_) +
        ")");
  }
  const std::size_t n_ctrl = control_points_.size();
  if (n_ctrl < static_cast<std::size_t>(degree_) + 1) {
    bad("degree " + std::to_string(degree_) + " needs at least " + std::to_string(degree_ + 1) +
        " control points (got " + std::to_string(n_ctrl) + ")");
  }
  for (std::size_t i = 0; i < n_ctrl; ++i) {
    if (!control_points_[i].allFinite()) bad("control point " + std::to_string(i) + " is not finite");
  }
  check_knots(degree_, knots_, n_ctrl);
}

BSplineCurve BSplineCurve::from_data(const SplineData& data) {
  return BSplineCurve(data.degree, data.knots, data.control_points);
}

SplineData BSplineCurve::to_data() const {
  return SplineData{degree_, knots_, control_points_};
}

std::vector<double> BSplineCurve::breakpoints() const {
  std::vector<double> out;
  for (std::size_t k = static_cast<std::size_t>(degree_); k <= control_points_.size(); ++k) {
    if (out.empty() || knots_[k] > out.back()) out.push_back(knots_[k]);
  }
  return out;
}

Vec2 BSplineCurve::point(double u) const {
  // The clamped ends exactly (P3.3): the recursion's rounding could be off by an ulp.
  if (u == u_min()) return control_points_.front();
  if (u == u_max()) return control_points_.back();
  const std::size_t span = find_span(degree_, knots_, u);
  std::array<double, kMaxSplineDegree + 1> n{};
  const auto p = static_cast<std::size_t>(degree_);
  basis_functions(span, u, degree_, knots_, std::span<double>(n.data(), p + 1));
  Vec2 c = Vec2::Zero();
  for (std::size_t j = 0; j <= p; ++j) c += n[j] * control_points_[span - p + j];
  return c;
}

void BSplineCurve::derivatives(double u, int order, Vec2* out) const {
  const std::size_t span = find_span(degree_, knots_, u);
  const int du = order < degree_ ? order : degree_;
  const BasisDerivatives ders = basis_function_derivatives(span, u, degree_, du, knots_);
  const auto p = static_cast<std::size_t>(degree_);
  for (int k = 0; k <= order; ++k) out[k] = Vec2::Zero();
  for (int k = 0; k <= du; ++k) {
    for (std::size_t j = 0; j <= p; ++j) {
      out[k] += ders(k, static_cast<Eigen::Index>(j)) * control_points_[span - p + j];
    }
  }
}

Vec2 BSplineCurve::first_derivative(double u) const {
  std::array<Vec2, 2> d;
  derivatives(u, 1, d.data());
  return d[1];
}

Vec2 BSplineCurve::second_derivative(double u) const {
  std::array<Vec2, 3> d;
  derivatives(u, 2, d.data());
  return d[2];
}

double BSplineCurve::curvature(double u) const {
  std::array<Vec2, 3> d;
  derivatives(u, 2, d.data());
  const double speed = d[1].norm();
  if (speed == 0.0) return 0.0;
  const double cross = d[1].x() * d[2].y() - d[1].y() * d[2].x();
  return cross / (speed * speed * speed);
}

}  // namespace cecbs
