#include "arc_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "bspline_basis.hpp"

namespace cecbs {

namespace {
// 5-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 9.
constexpr std::array<double, 5> kGaussX{0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                        0.9061798459386640};
constexpr std::array<double, 5> kGaussW{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                        0.2369268850561891, 0.2369268850561891};
constexpr int kMaxDepth = 24;
// The Gauss sums' tolerance relative to the control polygon's length, shared
// out over the leaves (halved with every split).
constexpr double kLengthTolerance = 1e-10;
// resample_by_arc_length: the inversion's tolerance as a share of the spacing,
// and the margin below max_spacing kept for it (2 errors per chord, and more).
constexpr double kInverseShare = 1e-4;
constexpr double kSpacingMargin = 1e-3;
constexpr double kMaxSamples = 1e8;

// Cubic Hermite model of the arc length on a leaf of parameter width h, length
// total and end speeds v0, v1, at t in [0, 1]; and its derivative in t.
double hermite(double t, double total, double h, double v0, double v1) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return total * (3.0 * t2 - 2.0 * t3) + h * v0 * (t - 2.0 * t2 + t3) + h * v1 * (t3 - t2);
}
double hermite_dt(double t, double total, double h, double v0, double v1) {
  return total * (6.0 * t - 6.0 * t * t) + h * v0 * (1.0 - 4.0 * t + 3.0 * t * t) +
         h * v1 * (3.0 * t * t - 2.0 * t);
}

// Root of f(t) = hermite(t) - target in [0, 1] (f(0) <= 0 <= f(1)): Newton steps
// kept inside a shrinking bracket, bisection when a step leaves it.
double solve_hermite(double target, double total, double h, double v0, double v1) {
  double lo = 0.0;
  double hi = 1.0;
  double t = total > 0.0 ? std::clamp(target / total, 0.0, 1.0) : 0.0;
  for (int it = 0; it < 60; ++it) {
    const double f = hermite(t, total, h, v0, v1) - target;
    if (std::abs(f) <= 1e-12 * total) break;  // far below any inverse tolerance
    (f < 0.0 ? lo : hi) = t;
    const double df = hermite_dt(t, total, h, v0, v1);
    double next = df > 0.0 ? t - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-15) break;
    t = next;
  }
  return t;
}
}  // namespace

// C'(u) = sum_i N_{i,p-1}(u) Q_i on the knots u_1 .. u_{m-1} (eq. 3.3-3.4), so
// the speed costs one degree p - 1 basis evaluation (A2.2) instead of A2.3.
struct ArcLengthTable::Hodograph {
  int degree;
  std::vector<double> knots;
  std::vector<Vec2> q;

  explicit Hodograph(const BSplineCurve& c)
      : degree(c.degree() - 1), knots(c.knots().begin() + 1, c.knots().end() - 1) {
    const auto p = static_cast<std::size_t>(c.degree());
    const auto& pts = c.control_points();
    const auto& u = c.knots();
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const double du = u[i + p + 1] - u[i + 1];
      // du = 0 only where a knot has multiplicity p + 1, at the clamped ends,
      // and there the basis function of Q_i vanishes anyway.
      q.push_back(du > 0.0 ? Vec2((static_cast<double>(p) / du) * (pts[i + 1] - pts[i])) : Vec2::Zero());
    }
  }

  // |C'(u)| with u in the given knot span of the derivative curve.
  double speed(double u, std::size_t span) const {
    std::array<double, kMaxSplineDegree + 1> n{};
    const auto p = static_cast<std::size_t>(degree);
    basis_functions(span, u, degree, knots, std::span<double>(n.data(), p + 1));
    Vec2 d = Vec2::Zero();
    for (std::size_t j = 0; j <= p; ++j) d += n[j] * q[span - p + j];
    return d.norm();
  }

  // Arc length over [a, b] inside one knot span by the 5-point Gauss-Legendre rule.
  double length(double a, double b, std::size_t span) const {
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (std::size_t i = 0; i < kGaussX.size(); ++i) sum += kGaussW[i] * speed(mid + half * kGaussX[i], span);
    return half * sum;
  }
};

ArcLengthTable::ArcLengthTable(const BSplineCurve& curve, double inverse_tol) : inverse_tol_(inverse_tol) {
  if (!(inverse_tol > 0.0) || !std::isfinite(inverse_tol)) {
    std::ostringstream msg;
    msg << "ArcLengthTable: inverse_tol must be finite and > 0 (got " << inverse_tol << ")";
    throw std::invalid_argument(msg.str());
  }
  double polygon = 0.0;
  const auto& cp = curve.control_points();
  for (std::size_t i = 1; i < cp.size(); ++i) polygon += (cp[i] - cp[i - 1]).norm();
  const double tol = kLengthTolerance * std::max(polygon, 1e-300);
  const Hodograph d(curve);
  const std::vector<double> breaks = curve.breakpoints();
  u_.push_back(breaks.front());
  cumulative_.push_back(0.0);
  for (std::size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double a = breaks[k];
    const double b = breaks[k + 1];
    // One polynomial piece: one knot span of C' (found at its middle). The end
    // speed is the left limit, as C' may jump at a knot of reduced continuity.
    const std::size_t span = find_span(d.degree, d.knots, 0.5 * (a + b));
    add_piece(d, span, Interval{a, b, d.length(a, b, span), d.speed(a, span), d.speed(b, span)}, tol, 0);
  }
}

void ArcLengthTable::add_piece(const Hodograph& d, std::size_t span, const Interval& piece, double tol,
                               int depth) {
  const double a = piece.a;
  const double b = piece.b;
  const double m = 0.5 * (a + b);
  const double left = d.length(a, m, span);
  const double right = d.length(m, b, span);
  const double total = left + right;
  const double predicted_mid = hermite(0.5, total, b - a, piece.speed_a, piece.speed_b);
  const bool converged =
      std::abs(total - piece.length) <= tol && std::abs(predicted_mid - left) <= inverse_tol_;
  if (converged || depth >= kMaxDepth || !(m > a && m < b)) {
    speed_lo_.push_back(piece.speed_a);
    speed_hi_.push_back(piece.speed_b);
    u_.push_back(b);
    cumulative_.push_back(cumulative_.back() + total);
    return;
  }
  const double speed_m = d.speed(m, span);
  add_piece(d, span, Interval{a, m, left, piece.speed_a, speed_m}, 0.5 * tol, depth + 1);
  add_piece(d, span, Interval{m, b, right, speed_m, piece.speed_b}, 0.5 * tol, depth + 1);
}

double ArcLengthTable::parameter_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  std::size_t j = it == cumulative_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  j = std::min(j, leaves() - 1);
  const double total = cumulative_[j + 1] - cumulative_[j];
  const double h = u_[j + 1] - u_[j];
  if (!(total > 0.0)) return u_[j];
  const double t = solve_hermite(s - cumulative_[j], total, h, speed_lo_[j], speed_hi_[j]);
  return u_[j] + t * h;
}

namespace {
// The parameters of K + 1 points equally spaced in arc length, spacing below
// max_spacing by the margin; the ends are the domain's ends exactly.
std::vector<double> uniform_parameters(const BSplineCurve& curve, double max_spacing) {
  const ArcLengthTable table(curve, kInverseShare * max_spacing);
  const double length = table.length();
  const double pieces = std::ceil(length / max_spacing * (1.0 + kSpacingMargin));
  if (!(pieces <= kMaxSamples)) {
    std::ostringstream msg;
    msg << "resample_by_arc_length: a curve of length " << length << " at spacing " << max_spacing
        << " needs more than " << kMaxSamples << " samples";
    throw std::invalid_argument(msg.str());
  }
  const auto k = static_cast<std::size_t>(std::max(pieces, 1.0));
  std::vector<double> us(k + 1);
  for (std::size_t i = 0; i <= k; ++i) {
    us[i] = table.parameter_at(length * static_cast<double>(i) / static_cast<double>(k));
  }
  us.front() = curve.u_min();
  us.back() = curve.u_max();
  return us;
}

struct ChordLimits {
  double max_spacing;
  double max_deviation;
  double max_turn;  // [rad]; +infinity: no turn test (and no derivative evaluated)
  // Chords no longer than this [length units] are not split for their turn:
  // near a cusp the tangent turns fast over ever shorter chords, and samples
  // too close could no longer be told apart by their time stamps (a "jump in
  // zero time").
  double min_turn_chord;
};

// True if the tangent direction turns by more than limits.max_turn from u0 to
// u1 (or vanishes at either end, where the direction is not defined), on a
// chord (p0, p1) longer than limits.min_turn_chord.
bool turns_too_much(const BSplineCurve& curve, double u0, const Vec2& p0, double u1, const Vec2& p1,
                    const ChordLimits& limits) {
  if (!std::isfinite(limits.max_turn) || (p1 - p0).norm() <= limits.min_turn_chord) return false;
  const Vec2 d0 = curve.first_derivative(u0);
  const Vec2 d1 = curve.first_derivative(u1);
  if (d0.squaredNorm() == 0.0 || d1.squaredNorm() == 0.0) return true;
  const double turn = std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1));
  return std::abs(turn) > limits.max_turn;
}

// Appends the samples after u0 up to u1 (p0, p1 the curve there), splitting at
// the mid-parameter while the chord is too long, strays too far from the curve
// or the tangent turns too much along it.
void append_samples(const BSplineCurve& curve, double u0, const Vec2& p0, double u1, const Vec2& p1,
                    const ChordLimits& limits, int depth, CurveSamples& out) {
  const double um = 0.5 * (u0 + u1);
  if (depth < kMaxDepth && um > u0 && um < u1) {
    const Vec2 pm = curve.point(um);
    if ((p1 - p0).norm() > limits.max_spacing || point_segment_distance(pm, p0, p1) > limits.max_deviation ||
        turns_too_much(curve, u0, p0, u1, p1, limits)) {
      append_samples(curve, u0, p0, um, pm, limits, depth + 1, out);
      append_samples(curve, um, pm, u1, p1, limits, depth + 1, out);
      return;
    }
  }
  out.points.push_back(p1);
  out.parameters.push_back(u1);
}
}  // namespace

CurveSamples sample_by_arc_length(const BSplineCurve& curve, double max_spacing, double max_deviation,
                                  double max_turn, double min_turn_chord) {
  if (!(max_spacing > 0.0) || !std::isfinite(max_spacing)) {
    std::ostringstream msg;
    msg << "resample_by_arc_length: max_spacing must be finite and > 0 (got " << max_spacing << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!(max_deviation > 0.0)) {
    std::ostringstream msg;
    msg << "resample_by_arc_length: max_deviation must be > 0 (got " << max_deviation << ")";
    throw std::invalid_argument(msg.str());
  }
  if (!(max_turn > 0.0)) {
    std::ostringstream msg;
    msg << "resample_by_arc_length: max_turn must be > 0 (got " << max_turn << ")";
    throw std::invalid_argument(msg.str());
  }
  const std::vector<double> us = uniform_parameters(curve, max_spacing);
  if (!(min_turn_chord > 0.0) && std::isfinite(max_turn)) {
    std::ostringstream msg;
    msg << "resample_by_arc_length: min_turn_chord must be > 0 with a finite max_turn (got " << min_turn_chord
        << ")";
    throw std::invalid_argument(msg.str());
  }
  const ChordLimits limits{max_spacing, max_deviation, max_turn, min_turn_chord};
  // point() gives the clamped ends exactly at u_min and u_max.
  CurveSamples out;
  out.points.reserve(us.size());
  out.parameters.reserve(us.size());
  out.points.push_back(curve.point(us.front()));
  out.parameters.push_back(us.front());
  for (std::size_t i = 1; i < us.size(); ++i) {
    const Vec2 prev = out.points.back();
    append_samples(curve, us[i - 1], prev, us[i], curve.point(us[i]), limits, 0, out);
  }
  return out;
}

std::vector<Vec2> resample_by_arc_length(const BSplineCurve& curve, double max_spacing,
                                         double max_deviation) {
  return sample_by_arc_length(curve, max_spacing, max_deviation, std::numeric_limits<double>::infinity(), 0.0)
      .points;
}

}  // namespace cecbs
