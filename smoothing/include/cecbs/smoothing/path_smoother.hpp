#pragma once
// Turns a raw (validated) polyline into a smooth B-spline curve and samples it
// densely: the polyline the low level time-stamps at constant speed and
// re-validates. When that fails it asks for the next attempt.
//
// The attempts. The CE-CBS paper retries "with a larger value of the smoothing
// parameter s", but a larger s lets the curve wander further from the raw path,
// which is the one thing known to be valid; a retry is more likely to pass the
// closer it hugs the raw path. So the attempts take the budgets of
// settings.s_schedule from the largest to the smallest (b_0 >= b_1 >= ...,
// whatever order they are listed in), and each attempt's distance bound is no
// larger than the one before:
//   fit = Smoothing:      attempts() = s_schedule.size(); attempt a fits with
//                         total squared residual <= b_a over the fit data
//                         (smoothing_fit.hpp), so no data point of the raw path
//                         is further than sqrt(b_a) from the curve. A budget the
//                         fit cannot reach (0, or tiny on sharp corners) gives
//                         the least-squares fit on its finest basis, the closest
//                         this fit gets.
//   fit = ControlPoints:  attempts() = s_schedule.size() + 1; attempt 0 is the
//                         paper's curve (raw points as control points); attempt
//                         a >= 1 refines the control polygon (control_polygon.hpp)
//                         so that every curve point is within sqrt(b_{a-1}) of the
//                         raw path (convex-hull property; with b = 0, within
//                         1e-9 of a segment's length).
// In both, the spline degree is min(settings.degree, raw.size() - 1), and a raw
// path of two points gives the straight segment (degree 1) on every attempt.
// The dense polyline's points are curve points; its chords add the resampling's
// chord error (about 1 / (20 samples_per_unit), see SmoothedPath) to these bounds.

#include <cstddef>
#include <limits>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"
#include "cecbs/smoothing/smoothing_settings.hpp"

namespace cecbs {

// The heading turn per chord used for bodies with a heading [rad] (~2.9 deg):
// consecutive samples' headings differ by at most this much where the curve's
// tangent is defined, so each chord's direction is close to its ends' headings.
inline constexpr double kHeadingTurnPerChord = 0.05;

// Bound on the curve's distance from the dense polyline's chords, as a share of
// the spacing: small against the distance budgets, and only tight turns (radius
// below ~2.5 spacings) need extra samples for it.
inline constexpr double kChordDeviationShare = 0.05;

struct SmoothedPath {
  // Samples of the curve equally spaced in arc length, consecutive points at
  // most h = 1 / samples_per_unit apart, with extra samples in turns so tight
  // that the curve would stray more than h / 20 from a chord (tested at the
  // chord's mid-parameter, resample_by_arc_length);
  // front() == raw.front() and back() == raw.back() exactly. A raw path of zero
  // length gives {raw.front(), raw.back()}.
  std::vector<Vec2> polyline;
  // headings[k] [rad]: direction of the curve's tangent C'(u) at polyline[k]
  // (a shaped agent's heading there), unwrapped: consecutive headings differ by
  // less than pi, so linear interpolation between two of them turns the short
  // way. Where C' vanishes (a cusp) the direction of the chord to the next
  // sample is used (the previous one's at the end). Same size as polyline.
  std::vector<double> headings;
  SplineData spline;  // the curve the polyline samples
};

class PathSmoother {
 public:
  // Throws std::invalid_argument if the settings do not validate or are not
  // resolved (SmoothingSettings::resolved for the agent's covering radius).
  explicit PathSmoother(SmoothingSettings settings);

  const SmoothingSettings& settings() const { return settings_; }
  // Number of attempts (see above); attempts are numbered 0 .. attempts() - 1.
  std::size_t attempts() const;

  // The curve of an attempt. raw: >= 2 finite points; consecutive duplicates are
  // dropped (keeping the exact end points). Throws std::invalid_argument for a
  // bad raw path, std::out_of_range if attempt >= attempts(). Deterministic.
  BSplineCurve curve(const std::vector<Vec2>& raw, std::size_t attempt) const;
  // curve() resampled; same throws. `max_turn` [rad, > 0] bounds the tangent's
  // turn per chord longer than `min_turn_chord` [length units, > 0 when
  // max_turn is finite] (sample_by_arc_length; for bodies with a heading, whose
  // heading follows the tangent); the default +infinity adds no samples.
  SmoothedPath smooth(const std::vector<Vec2>& raw, std::size_t attempt,
                      double max_turn = std::numeric_limits<double>::infinity(),
                      double min_turn_chord = 0.0) const;

 private:
  SmoothingSettings settings_;
  std::vector<double> budgets_;  // s_schedule, largest first
};

}  // namespace cecbs
