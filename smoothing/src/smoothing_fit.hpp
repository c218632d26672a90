#pragma once
// The least-squares smoothing fit: a penalised B-spline ("P-spline", Eilers &
// Marx 1996) whose total squared residual meets a smoothing factor s, in the
// spirit of FITPACK's splprep (Dierckx): the smoothest curve of the family with
// sum_k |C(ubar_k) - Q_k|^2 <= s.
//
// Data: the raw path densified to kDataPerSegment points per segment, spaced as
// t_j = (1 - cos(pi j / K)) / 2 along it (denser towards the vertices, where the
// curve has to turn: there the knots of eq. 9.69 cluster and the budget s is
// spent), parameterised by chord length (NURBS Book eq. 9.5).
// Model: for a fixed clamped basis with n control points c, minimise
//   sum_k |C(ubar_k) - Q_k|^2 + lambda * ||D_2 c||^2
// (D_2 the second-difference matrix), with c_0 = Q_0 and c_{n-1} = Q_last fixed
// so that the curve starts and ends exactly at the path's start and goal. The
// residual is non-decreasing in lambda, from the least-squares fit (lambda -> 0)
// to the straight segment between the ends (lambda -> infinity): a bracketed
// search on log lambda (steps out from the balance point lambda_scale, then
// Illinois regula falsi) finds the largest lambda whose residual is <= s.

#include <cstddef>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"
#include "cecbs/smoothing/smoothing_settings.hpp"

#include "banded_spd_matrix.hpp"

namespace cecbs {

// Data points per raw segment. s is a budget of squared distance summed over all
// data points, so no single data point is further than sqrt(s) from the curve,
// and a path of n points spends it over 16 (n - 1) + 1 of them.
inline constexpr std::size_t kDataPerSegment = 16;

struct FitData {
  std::vector<Vec2> points;    // Q_k: every raw vertex and 15 points between each pair
  std::vector<double> params;  // ubar_k, chord length, from 0 to 1 exactly
};

// Densifies a raw path (>= 2 points, total length > 0; throws std::invalid_argument
// otherwise); segments of zero length are skipped. points.front() == raw.front()
// and points.back() == raw.back().
FitData densify_path(const std::vector<Vec2>& raw);

// The penalised least-squares problem on one fixed basis.
class PenalisedSplineFit {
 public:
  struct Solution {
    std::vector<Vec2> control_points;  // the minimiser, ends fixed to the data's ends
    double residual = 0.0;             // sum_k |C(ubar_k) - Q_k|^2 [length^2]
    double roughness = 0.0;            // ||D_2 c||^2 [length^2]
  };

  // knots: a clamped knot vector on [0, 1] for `degree` (checked as BSplineCurve
  // does), with at least 3 control points; throws std::invalid_argument.
  PenalisedSplineFit(FitData data, int degree, std::vector<double> knots);

  std::size_t control_point_count() const { return n_ctrl_; }
  const FitData& data() const { return data_; }
  // trace(B^T B) / trace(D^T D): the lambda at which both terms weigh alike, the
  // centre of the bisection's range.
  double lambda_scale() const { return lambda_scale_; }

  // Minimiser for lambda > 0 (throws std::invalid_argument otherwise). With the
  // ends fixed the system is positive definite for every lambda > 0.
  Solution solve(double lambda) const;
  // The curve of a solution (or of any control points of this basis).
  BSplineCurve curve(const std::vector<Vec2>& control_points) const;
  // The two terms of the objective for any control points of this basis.
  double residual(const std::vector<Vec2>& control_points) const;
  static double roughness(const std::vector<Vec2>& control_points);

 private:
  FitData data_;
  int degree_;
  std::vector<double> knots_;
  std::size_t n_ctrl_;
  std::vector<std::size_t> spans_;  // knot span of each data point
  std::vector<double> basis_;       // (p + 1) basis values per data point
  // The normal equations, built once per basis: B^T B, D^T D and B^T Q.
  BandedSpdMatrix normal_;
  BandedSpdMatrix penalty_;
  std::vector<Vec2> btq_;
  double lambda_scale_ = 1.0;
};

struct SmoothingFitResult {
  BSplineCurve curve;
  double residual = 0.0;        // sum over the fit data of squared distances [length^2]
  double lambda = 0.0;          // penalty weight used
  bool target_met = false;      // residual <= s
  std::size_t data_points = 0;  // number of data points Q_k
  std::size_t refinements = 0;  // times the basis was refined to reach s
};

// The fit for smoothing factor s >= 0 (throws std::invalid_argument otherwise,
// or if raw has < 2 points or zero length). Degree min(degree, raw.size() - 1).
// Control points: raw.size() + 2 at first; when even lambda -> 0 leaves a residual
// above s, the basis is refined (control points doubled, at most half the number
// of data points). Guarantees: the curve starts at raw.front() and ends at
// raw.back(); if target_met, residual <= s, and residual >= s (1 - 1e-6) unless
// the straight limit already meets s (then lambda is the range's top). If s is
// below what the finest basis can reach (e.g. s near 0 on a path with a corner,
// which no C^{p-1} curve follows exactly), target_met is false and the result is
// the least-squares fit on the finest basis, the closest this fit gets.
SmoothingFitResult fit_smoothing_spline(const std::vector<Vec2>& raw, int degree, KnotPlacement knots,
                                        double s);

}  // namespace cecbs
