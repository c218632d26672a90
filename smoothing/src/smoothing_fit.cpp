#include "smoothing_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "cecbs/core/logger.hpp"

#include "bspline_basis.hpp"
#include "knot_vector.hpp"

namespace cecbs {

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& why) {
  throw std::invalid_argument(where + ": " + why);
}

// The search range around lambda_scale, and its stopping rules.
constexpr double kLambdaRange = 1e9;         // lambda in scale * [1 / range, range]
constexpr double kResidualTolerance = 1e-6;  // stop once residual >= s (1 - tol)
constexpr int kMaxIterations = 200;
constexpr double kBracketStep = 4.0;  // in log lambda: a factor of ~55
}  // namespace

FitData densify_path(const std::vector<Vec2>& raw) {
  if (raw.size() < 2) bad("densify_path", "needs at least 2 points (got " + std::to_string(raw.size()) + ")");
  FitData data;
  data.points.reserve((raw.size() - 1) * kDataPerSegment + 1);
  for (std::size_t i = 0; i + 1 < raw.size(); ++i) {
    if (raw[i + 1] == raw[i]) continue;  // no direction, and it would repeat a parameter
    data.points.push_back(raw[i]);
    for (std::size_t j = 1; j < kDataPerSegment; ++j) {
      const double x = static_cast<double>(j) / static_cast<double>(kDataPerSegment);
      const double t = 0.5 * (1.0 - std::cos(std::numbers::pi * x));
      data.points.push_back((1.0 - t) * raw[i] + t * raw[i + 1]);
    }
  }
  data.points.push_back(raw.back());
  data.params = chord_length_parameters(data.points);
  return data;
}

PenalisedSplineFit::PenalisedSplineFit(FitData data, int degree, std::vector<double> knots)
    : data_(std::move(data)),
      degree_(degree),
      knots_(std::move(knots)),
      n_ctrl_(knots_.size() > static_cast<std::size_t>(degree) + 1 ? knots_.size() - degree - 1 : 0),
      normal_(n_ctrl_, static_cast<std::size_t>(std::max(degree, 2))),
      penalty_(n_ctrl_, static_cast<std::size_t>(std::max(degree, 2))),
      btq_(n_ctrl_, Vec2::Zero()) {
  if (data_.points.size() != data_.params.size() || data_.points.size() < 2) {
    bad("PenalisedSplineFit", "needs matching data points and parameters, at least 2");
  }
  if (n_ctrl_ < 3) bad("PenalisedSplineFit", "needs at least 3 control points");
  // BSplineCurve checks degree and knots; zero control points stand in, as only those are checked here.
  const BSplineCurve check(degree_, knots_, std::vector<Vec2>(n_ctrl_, Vec2::Zero()));
  if (check.u_min() != 0.0 || check.u_max() != 1.0) bad("PenalisedSplineFit", "knots must span [0, 1]");

  const auto p = static_cast<std::size_t>(degree_);
  spans_.resize(data_.points.size());
  basis_.resize(data_.points.size() * (p + 1));
  for (std::size_t k = 0; k < data_.points.size(); ++k) {
    const double u = data_.params[k];
    spans_[k] = find_span(degree_, knots_, u);
    const std::span<double> nk(basis_.data() + k * (p + 1), p + 1);
    basis_functions(spans_[k], u, degree_, knots_, nk);
    const std::size_t first = spans_[k] - p;
    for (std::size_t a = 0; a <= p; ++a) {
      btq_[first + a] += nk[a] * data_.points[k];
      for (std::size_t b = 0; b <= a; ++b) normal_.at(first + a, first + b) += nk[a] * nk[b];
    }
  }
  // D^T D for the second differences c_r - 2 c_{r+1} + c_{r+2}.
  constexpr std::array<double, 3> kDiff{1.0, -2.0, 1.0};
  for (std::size_t r = 0; r + 2 < n_ctrl_; ++r) {
    for (std::size_t a = 0; a < 3; ++a) {
      for (std::size_t b = 0; b <= a; ++b) penalty_.at(r + a, r + b) += kDiff[a] * kDiff[b];
    }
  }
  double trace_n = 0.0;
  double trace_d = 0.0;
  for (std::size_t i = 0; i < n_ctrl_; ++i) {
    trace_n += normal_.at(i, i);
    trace_d += penalty_.at(i, i);
  }
  lambda_scale_ = trace_n / trace_d;
}

PenalisedSplineFit::Solution PenalisedSplineFit::solve(double lambda) const {
  if (!(lambda > 0.0) || !std::isfinite(lambda)) {
    std::ostringstream msg;
    msg << "lambda must be finite and > 0 (got " << lambda << ")";
    bad("PenalisedSplineFit::solve", msg.str());
  }
  const std::size_t last = n_ctrl_ - 1;
  const std::size_t band = normal_.half_bandwidth();
  const Vec2 c0 = data_.points.front();
  const Vec2 cn = data_.points.back();
  const auto a = [&](std::size_t i, std::size_t j) {
    return normal_.get(i, j) + lambda * penalty_.get(i, j);
  };
  // Eliminate the fixed ends: A_II c_I = b_I - A_I0 c_0 - A_In c_n, with
  // A = B^T B + lambda D^T D.
  const std::size_t m = n_ctrl_ - 2;
  BandedSpdMatrix inner(m, band);
  std::vector<Vec2> rhs(m);
  for (std::size_t i = 1; i < last; ++i) {
    const std::size_t j0 = i > band ? i - band : 1;
    for (std::size_t j = j0; j <= i; ++j)
      inner.at(i - 1, j - 1) = normal_.at(i, j) + lambda * penalty_.at(i, j);
    rhs[i - 1] = btq_[i] - a(i, 0) * c0 - a(i, last) * cn;
  }
  inner.factor_and_solve(rhs);
  Solution sol;
  sol.control_points.reserve(n_ctrl_);
  sol.control_points.push_back(c0);
  sol.control_points.insert(sol.control_points.end(), rhs.begin(), rhs.end());
  sol.control_points.push_back(cn);
  sol.residual = residual(sol.control_points);
  sol.roughness = roughness(sol.control_points);
  return sol;
}

BSplineCurve PenalisedSplineFit::curve(const std::vector<Vec2>& control_points) const {
  return BSplineCurve(degree_, knots_, control_points);
}

double PenalisedSplineFit::residual(const std::vector<Vec2>& control_points) const {
  if (control_points.size() != n_ctrl_) bad("PenalisedSplineFit::residual", "wrong number of control points");
  const auto p = static_cast<std::size_t>(degree_);
  double sum = 0.0;
  for (std::size_t k = 0; k < data_.points.size(); ++k) {
    Vec2 c = Vec2::Zero();
    const std::size_t first = spans_[k] - p;
    for (std::size_t a = 0; a <= p; ++a) c += basis_[k * (p + 1) + a] * control_points[first + a];
    sum += (c - data_.points[k]).squaredNorm();
  }
  return sum;
}

double PenalisedSplineFit::roughness(const std::vector<Vec2>& control_points) {
  double sum = 0.0;
  for (std::size_t r = 0; r + 2 < control_points.size(); ++r) {
    sum += (control_points[r] - 2.0 * control_points[r + 1] + control_points[r + 2]).squaredNorm();
  }
  return sum;
}

namespace {
struct BasisFit {
  PenalisedSplineFit::Solution solution;
  double lambda = 0.0;
  bool met = false;
};

// One evaluation of the residual at x = log lambda.
struct Probe {
  double x = 0.0;
  PenalisedSplineFit::Solution solution;
};

Probe probe(const PenalisedSplineFit& fit, double x) {
  return Probe{x, fit.solve(std::exp(x))};
}

// Regula falsi with the Illinois modification (halve the weight of an end kept
// twice) on f = log R - log s over a bracket with R(a) <= s < R(b): it converges
// superlinearly where plain bisection of the range would need ~40 halvings, and
// falls back to the midpoint if the secant leaves the bracket. Returns the last
// point with R <= s once R >= s (1 - tol).
Probe illinois(const PenalisedSplineFit& fit, double s, Probe a, Probe b) {
  const auto f = [s](const Probe& q) {
    return std::log(std::max(q.solution.residual, 1e-300)) - std::log(s);
  };
  double fa = f(a);
  double fb = f(b);
  int kept = 0;  // -1: a was replaced last time, +1: b was
  for (int it = 0; it < kMaxIterations && a.solution.residual < s * (1.0 - kResidualTolerance); ++it) {
    double x = (a.x * fb - b.x * fa) / (fb - fa);
    if (!(x > a.x && x < b.x)) x = 0.5 * (a.x + b.x);
    if (!(x > a.x && x < b.x)) break;  // the bracket is down to adjacent doubles
    Probe at = probe(fit, x);
    if (at.solution.residual <= s) {
      fa = f(at);
      a = std::move(at);
      if (kept == -1) fb *= 0.5;
      kept = -1;
    } else {
      fb = f(at);
      b = std::move(at);
      if (kept == 1) fa *= 0.5;
      kept = 1;
    }
  }
  return a;
}

// The largest lambda in scale * [1 / range, range] whose residual is <= s, on
// one basis (the residual is monotone in lambda). The root is bracketed by
// steps of kBracketStep in log lambda outwards from lambda = scale, where it
// usually is, rather than from the ends of the whole range.
BasisFit fit_lambda(const PenalisedSplineFit& fit, double s) {
  const double centre = std::log(fit.lambda_scale());
  const double x_min = centre - std::log(kLambdaRange);
  const double x_max = centre + std::log(kLambdaRange);
  Probe low = probe(fit, x_min);
  if (low.solution.residual > s) return BasisFit{std::move(low.solution), std::exp(x_min), false};
  Probe mid = probe(fit, centre);
  Probe a = low;
  Probe b = mid;
  if (mid.solution.residual <= s) {
    a = std::move(mid);
    for (;;) {
      const double x = std::min(a.x + kBracketStep, x_max);
      b = probe(fit, x);
      if (b.solution.residual > s) break;
      if (x >= x_max) return BasisFit{std::move(b.solution), std::exp(x), true};  // s inactive
      a = std::move(b);
    }
  } else {
    for (double x = b.x - kBracketStep; x > x_min; x -= kBracketStep) {
      Probe q = probe(fit, x);
      if (q.solution.residual <= s) {
        a = std::move(q);
        break;
      }
      b = std::move(q);
    }
  }
  Probe root = illinois(fit, s, std::move(a), std::move(b));
  return BasisFit{std::move(root.solution), std::exp(root.x), true};
}

std::vector<double> fit_knots(const FitData& data, std::size_t n_ctrl, int degree, KnotPlacement placement) {
  return placement == KnotPlacement::Uniform ? uniform_knots(n_ctrl, degree)
                                             : approximation_knots(data.params, n_ctrl, degree);
}
}  // namespace

SmoothingFitResult fit_smoothing_spline(const std::vector<Vec2>& raw, int degree, KnotPlacement knots,
                                        double s) {
  if (!(s >= 0.0) || !std::isfinite(s)) {
    std::ostringstream msg;
    msg << "smoothing factor s must be finite and >= 0 (got " << s << ")";
    bad("fit_smoothing_spline", msg.str());
  }
  if (degree < 1) bad("fit_smoothing_spline", "degree must be >= 1 (got " + std::to_string(degree) + ")");
  FitData data = densify_path(raw);
  const int p = std::min(degree, static_cast<int>(raw.size()) - 1);
  const std::size_t data_points = data.points.size();
  const std::size_t cap = data_points / 2;
  std::size_t n_ctrl = std::min(raw.size() + 2, cap);
  std::size_t refinements = 0;
  for (;;) {
    const PenalisedSplineFit fit(data, p, fit_knots(data, n_ctrl, p, knots));
    BasisFit best = fit_lambda(fit, s);
    if (best.met || n_ctrl >= cap) {
      if (!best.met && log_level() <= LogLevel::Debug) {
        std::ostringstream msg;
        msg << "smoothing fit: s = " << s << " is below the reachable residual " << best.solution.residual;
        log(LogLevel::Debug, msg.str());
      }
      return SmoothingFitResult{fit.curve(best.solution.control_points),
                                best.solution.residual,
                                best.lambda,
                                best.met,
                                data_points,
                                refinements};
    }
    n_ctrl = std::min(2 * n_ctrl, cap);
    ++refinements;
  }
}

}  // namespace cecbs
