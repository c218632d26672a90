#include "cecbs/smoothing/path_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "arc_length.hpp"
#include "control_polygon.hpp"
#include "smoothing_fit.hpp"

namespace cecbs {

namespace {
// Points closer than this fraction of the path length to the previous kept
// point are duplicates: they carry no direction and would give equal chord
// parameters (hence repeated knots).
constexpr double kDuplicateShare = 1e-12;

std::vector<Vec2> checked_distinct(const std::vector<Vec2>& raw) {
  if (raw.size() < 2) {
    throw std::invalid_argument("PathSmoother: the raw path needs at least 2 points (got " +
                                std::to_string(raw.size()) + ")");
  }
  double length = 0.0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!raw[i].allFinite()) {
      throw std::invalid_argument("PathSmoother: raw path point " + std::to_string(i) + " is not finite");
    }
    if (i > 0) length += (raw[i] - raw[i - 1]).norm();
  }
  const double eps = kDuplicateShare * length;
  std::vector<Vec2> out{raw.front()};
  for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
    if ((raw[i] - out.back()).norm() > eps) out.push_back(raw[i]);
  }
  // The goal is kept exactly; an interior point that duplicates it goes.
  while (out.size() > 1 && (raw.back() - out.back()).norm() <= eps) out.pop_back();
  out.push_back(raw.back());
  return out;
}

BSplineCurve straight(const Vec2& a, const Vec2& b) {
  return BSplineCurve(1, {0.0, 0.0, 1.0, 1.0}, {a, b});
}

// The angle equal to `theta` modulo 2 pi that lies within pi of `previous`.
double unwrapped(double theta, double previous) {
  constexpr double kTwoPi = 2.0 * 3.14159265358979323846;
  return previous + std::remainder(theta - previous, kTwoPi);
}

// SmoothedPath::headings for the samples (curve parameters `us`) of `points`.
std::vector<double> tangent_headings(const BSplineCurve& c, const std::vector<double>& us,
                                     const std::vector<Vec2>& points) {
  std::vector<double> out(points.size(), 0.0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    Vec2 d = c.first_derivative(us[k]);
    if (d.squaredNorm() == 0.0 && points.size() > 1) {
      d = k + 1 < points.size() ? Vec2(points[k + 1] - points[k]) : Vec2(points[k] - points[k - 1]);
    }
    const double theta = std::atan2(d.y(), d.x());
    out[k] = k == 0 ? theta : unwrapped(theta, out[k - 1]);
  }
  return out;
}
}  // namespace

PathSmoother::PathSmoother(SmoothingSettings settings) : settings_(std::move(settings)) {
  settings_.validate();
  if (!settings_.is_resolved())
    throw std::invalid_argument("PathSmoother: s_schedule and samples_per_unit are auto: resolve them first");
  budgets_ = *settings_.s_schedule;
  std::sort(budgets_.begin(), budgets_.end(), std::greater<>());
}

std::size_t PathSmoother::attempts() const {
  const std::size_t n = settings_.s_schedule->size();
  return settings_.fit == SplineFit::ControlPoints ? n + 1 : n;
}

BSplineCurve PathSmoother::curve(const std::vector<Vec2>& raw, std::size_t attempt) const {
  if (attempt >= attempts()) {
    std::ostringstream msg;
    msg << "PathSmoother: attempt " << attempt << " out of range (there are " << attempts() << ")";
    throw std::out_of_range(msg.str());
  }
  const std::vector<Vec2> pts = checked_distinct(raw);
  if (pts.size() == 2) return straight(pts.front(), pts.back());
  const int degree = std::min(settings_.degree, static_cast<int>(pts.size()) - 1);
  if (settings_.fit == SplineFit::Smoothing) {
    return fit_smoothing_spline(pts, degree, settings_.knots, budgets_[attempt]).curve;
  }
  if (attempt == 0) return control_point_curve(pts, degree, settings_.knots);
  const double hug = std::sqrt(budgets_[attempt - 1]);
  return control_point_curve(refine_control_polygon(pts, degree, hug), degree, settings_.knots);
}

SmoothedPath PathSmoother::smooth(const std::vector<Vec2>& raw, std::size_t attempt, double max_turn,
                                  double min_turn_chord) const {
  const BSplineCurve c = curve(raw, attempt);
  const double spacing = 1.0 / *settings_.samples_per_unit;
  CurveSamples samples =
      sample_by_arc_length(c, spacing, kChordDeviationShare * spacing, max_turn, min_turn_chord);
  std::vector<double> headings = tangent_headings(c, samples.parameters, samples.points);
  SmoothedPath out{std::move(samples.points), std::move(headings), c.to_data()};
  // The clamped curve starts and ends at the raw ends; assign them so no
  // rounding anywhere can move them.
  out.polyline.front() = raw.front();
  out.polyline.back() = raw.back();
  return out;
}

}  // namespace cecbs
