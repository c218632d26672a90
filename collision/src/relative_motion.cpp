#include "cecbs/collision/relative_motion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace cecbs {

// |d0 + v s|^2 < r^2 with s = t - t0:  a s^2 + 2 b s + c < 0,
// a = v.v, b = d0.v, c = d0.d0 - r^2. Roots s = (-b -+ sqrt(b^2 - a c)) / a.
std::optional<TimeInterval> linear_overlap(const Vec2& d0, const Vec2& v, double t0, double t1, double r) {
  const double a = v.squaredNorm();
  const double b = d0.dot(v);
  const double c = d0.squaredNorm() - r * r;
  const double span = t1 - t0;
  if (a <= 0.0) {
    if (c < 0.0) return TimeInterval{t0, t1};
    return std::nullopt;
  }
  const double disc = b * b - a * c;
  if (disc <= 0.0) return std::nullopt;  // tangent or apart: never strictly closer than r
  const double sq = std::sqrt(disc);
  // Numerically stable pair of roots.
  double s_lo;
  double s_hi;
  if (b >= 0.0) {
    const double q = -(b + sq);
    s_lo = q / a;
    s_hi = (q != 0.0) ? c / q : 0.0;
  } else {
    const double q = -b + sq;
    s_hi = q / a;
    s_lo = c / q;
  }
  if (s_lo > s_hi) std::swap(s_lo, s_hi);
  const double lo = std::max(s_lo, 0.0);
  const double hi = std::min(s_hi, span);
  if (!(lo < hi) && !(c < 0.0 && span == 0.0)) return std::nullopt;
  if (span == 0.0) return c < 0.0 ? std::optional<TimeInterval>(TimeInterval{t0, t0}) : std::nullopt;
  // An overlap clipped by the window ends exactly at t1: t0 + (t1 - t0) may
  // round below t1, and callers that follow an overlap across consecutive
  // windows test "reaches the end" by equality.
  return TimeInterval{t0 + lo, s_hi >= span ? t1 : t0 + hi};
}

double linear_min_distance(const Vec2& d0, const Vec2& v, double t0, double t1) {
  const double a = v.squaredNorm();
  const double span = t1 - t0;
  double s = 0.0;
  if (a > 0.0) s = std::clamp(-d0.dot(v) / a, 0.0, span);
  return (d0 + v * s).norm();
}

namespace {

// The set {s : A s^2 + B s + C <= 0} for A >= 0 as [lo, hi] (possibly
// infinite ends), or nullopt when empty.
std::optional<TimeInterval> sublevel(double A, double B, double C) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (A <= 0.0) {
    if (B == 0.0) return C <= 0.0 ? std::optional<TimeInterval>(TimeInterval{-kInf, kInf}) : std::nullopt;
    const double s = -C / B;
    return B > 0.0 ? TimeInterval{-kInf, s} : TimeInterval{s, kInf};
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return std::nullopt;
  const double sq = std::sqrt(disc);
  // Numerically stable pair of roots.
  const double q = -0.5 * (B + (B >= 0.0 ? sq : -sq));
  double s1 = q / A;
  double s2 = q != 0.0 ? C / q : s1;
  if (s1 > s2) std::swap(s1, s2);
  return TimeInterval{s1, s2};
}

}  // namespace

std::optional<TimeInterval> departure_overlap(const Vec2& e, const Vec2& u, const Vec2& w, double duration,
                                              double a, double b, double r) {
  if (!(a <= b) || !(duration >= 0.0)) return std::nullopt;
  const double r2 = r * r;
  const Vec2 alpha = u - w;
  // D(t, y) = e + alpha t - u y: relative position at time t for departure y.
  const auto dist2 = [&](double t, double y) { return (e + alpha * t - u * y).squaredNorm(); };
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -y_lo;
  const auto take = [&](double y) {
    y_lo = std::min(y_lo, y);
    y_hi = std::max(y_hi, y);
  };
  // The polygon a <= t <= b, t - T <= y <= t, counter-clockwise in (t, y).
  const std::array<std::array<double, 2>, 4> corner{{{a, a - duration}, {b, b - duration}, {b, b}, {a, a}}};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& z0 = corner[k];
    const auto& z1 = corner[(k + 1) % 4];
    if (dist2(z0[0], z0[1]) <= r2) take(z0[1]);
    // Along the edge z(s) = z0 + s (z1 - z0): |D0 + s dD|^2 <= r^2.
    const Vec2 d0 = e + alpha * z0[0] - u * z0[1];
    const Vec2 dd = alpha * (z1[0] - z0[0]) - u * (z1[1] - z0[1]);
    const std::optional<TimeInterval> s = sublevel(dd.squaredNorm(), 2.0 * d0.dot(dd), d0.squaredNorm() - r2);
    if (!s) continue;
    const double s_lo = std::max(0.0, s->lo);
    const double s_hi = std::min(1.0, s->hi);
    if (s_lo > s_hi) continue;
    take(z0[1] + s_lo * (z1[1] - z0[1]));
    take(z0[1] + s_hi * (z1[1] - z0[1]));
  }
  // Inside the polygon, the extremes of y on the circle |D| = r are where
  // dD/dt = alpha is orthogonal to D: t(y) = ((alpha.u) y - alpha.e) / |alpha|^2,
  // and there D(y) = e_perp - y u_perp (components orthogonal to alpha).
  const double aa = alpha.squaredNorm();
  if (aa > 0.0) {
    const Vec2 e_perp = e - alpha * (alpha.dot(e) / aa);
    const Vec2 u_perp = u - alpha * (alpha.dot(u) / aa);
    const std::optional<TimeInterval> s =
        sublevel(u_perp.squaredNorm(), -2.0 * e_perp.dot(u_perp), e_perp.squaredNorm() - r2);
    if (s && std::isfinite(s->lo) && std::isfinite(s->hi)) {
      const double scale = std::max({1.0, std::abs(a), std::abs(b), duration});
      const double tol = 1e-12 * scale;
      for (const double y : {s->lo, s->hi}) {
        const double t = (alpha.dot(u) * y - alpha.dot(e)) / aa;
        if (t >= a - tol && t <= b + tol && y <= t + tol && y >= t - duration - tol) take(y);
      }
    }
  }
  if (!(y_lo <= y_hi)) return std::nullopt;
  return TimeInterval{y_lo, y_hi};
}

}  // namespace cecbs
