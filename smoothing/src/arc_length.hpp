#pragma once
// Arc length of a B-spline curve and its inverse, and resampling of the curve at
// points equally spaced in arc length.
//
// The table: on each polynomial piece, adaptive 5-point Gauss-Legendre quadrature
// of the speed |C'(u)|, C' evaluated as the degree p - 1 derivative curve of
// NURBS Book eq. 3.3-3.4 (control points p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})),
// halving an interval until its halves agree with the whole (to 1e-10 of the
// control polygon's length, shared out over the leaves) and a cubic Hermite model
// of s(u) predicts the midpoint to the inversion tolerance. Inversion solves the
// Hermite model of the leaf holding s, so no curve evaluation is needed to find
// a parameter.

#include <cstddef>
#include <limits>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"

namespace cecbs {

class ArcLengthTable {
 public:
  // inverse_tol [length units]: how far the arc length at parameter_at(s) may be
  // from s. length() is accurate to ~1e-10 of the control polygon's length.
  // Throws std::invalid_argument unless inverse_tol is finite and > 0.
  ArcLengthTable(const BSplineCurve& curve, double inverse_tol);

  double length() const { return cumulative_.back(); }
  std::size_t leaves() const { return u_.size() - 1; }
  // The parameter u at arc length s from the curve's start (s clamped to
  // [0, length()]), to inverse_tol.
  double parameter_at(double s) const;

 private:
  struct Hodograph;  // the derivative curve C'(u), evaluated for the speed
  struct Interval {
    double a, b;              // parameter range inside one polynomial piece
    double length;            // its Gauss arc length
    double speed_a, speed_b;  // |C'| at its ends (from inside the piece)
  };
  // Adds the interval to the table as a leaf, or its halves.
  void add_piece(const Hodograph& d, std::size_t span, const Interval& piece, double tol, int depth);

  double inverse_tol_;
  std::vector<double> u_;           // leaf ends, increasing; leaf j is [u_[j], u_[j+1]]
  std::vector<double> cumulative_;  // arc length at u_[j]
  std::vector<double> speed_lo_;    // |C'| at the start of leaf j
  std::vector<double> speed_hi_;    // |C'| at the end of leaf j (left limit)
};

// Samples the curve at K + 1 points equally spaced in arc length (to 1e-4 of the
// spacing), K the least integer with length / K <= max_spacing / (1 + 1e-3) (at
// least 1; the margin absorbs that error). Then, between consecutive
// samples, adds the point at the mid-parameter (recursively) while the chord is
// longer than max_spacing (a safety net for rounding) or that point is further
// than max_deviation from the chord (a turn too tight for the spacing).
// Guarantees: every chord between consecutive samples is <= max_spacing; the
// first sample is the first control point and the last the last control point,
// exactly (clamped ends). Throws std::invalid_argument if max_spacing is not
// finite and > 0, max_deviation is not > 0 (infinity: no deviation test), or more
// than 1e8 samples would be needed.
std::vector<Vec2> resample_by_arc_length(const BSplineCurve& curve, double max_spacing,
                                         double max_deviation = std::numeric_limits<double>::infinity());

// The samples of resample_by_arc_length with the curve parameter of each, for
// callers that evaluate more at the samples (the tangent headings of shaped
// agents). One more splitting rule: the mid-parameter point is also added while
// the tangent direction turns by more than max_turn [rad] between consecutive
// samples (or vanishes at one of them) and their chord is longer than
// min_turn_chord [length units], so that the heading changes by at most
// max_turn per chord wherever the recursion depth allows (a chord of at most
// min_turn_chord, near a cusp, may turn more; the low level passes half the
// validator's kUndirectedChordRadii x the body's covering radius). With
// max_turn = +infinity the points are those of resample_by_arc_length, bit for
// bit. Same throws, and std::invalid_argument unless max_turn > 0 and, for a
// finite max_turn, min_turn_chord > 0.
struct CurveSamples {
  std::vector<Vec2> points;
  std::vector<double> parameters;  // parameters[k]: curve.point(parameters[k]) == points[k]
};
CurveSamples sample_by_arc_length(const BSplineCurve& curve, double max_spacing,
                                  double max_deviation = std::numeric_limits<double>::infinity(),
                                  double max_turn = std::numeric_limits<double>::infinity(),
                                  double min_turn_chord = 0.0);

}  // namespace cecbs
