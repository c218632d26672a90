// Arc length tables and resampling of B-spline curves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "arc_length.hpp"
#include "cecbs/core/trajectory.hpp"
#include "control_polygon.hpp"
#include "smoothing_test_util.hpp"

using namespace cecbs;

namespace {
// The parabola y = x^2, x in [-1, 1], as a quadratic Bezier.
const BSplineCurve kParabola(2, {0, 0, 0, 1, 1, 1}, {{-1, 1}, {0, -1}, {1, 1}});

// Arc length of y = x^2 from x = -1 to x: the primitive of sqrt(1 + 4x^2).
double parabola_length_to(double x) {
  const auto f = [](double t) { return 0.5 * t * std::sqrt(1 + 4 * t * t) + 0.25 * std::asinh(2 * t); };
  return f(x) - f(-1.0);
}
}  // namespace

TEST_CASE("arc length of a parabola and its inverse match the closed form", "[arc_length]") {
  //   \         /     y = x^2 from (-1, 1) to (1, 1): length sqrt(5) + asinh(2) / 2
  //    \       /
  //     `-._.-'
  const ArcLengthTable table(kParabola, 1e-9);
  CHECK(table.length() == Approx(std::sqrt(5.0) + 0.5 * std::asinh(2.0)).epsilon(1e-12));
  double previous_u = 0.0;
  for (double s = 0.0; s <= table.length(); s += 0.01) {
    const double u = table.parameter_at(s);
    CHECK(parabola_length_to(2 * u - 1) == Approx(s).margin(1e-9));
    CHECK(u >= previous_u);
    previous_u = u;
  }
  CHECK(table.parameter_at(-1.0) == 0.0);
  CHECK(table.parameter_at(1e9) == Approx(1.0));
}

TEST_CASE("arc length of a straight segment is its length, and samples are even", "[arc_length]") {
  // (0,0) ---------- (10,0), as a degree-1 curve: 10 pieces of exactly 1 would
  // leave no margin for rounding, so 11 pieces of 10/11.
  const BSplineCurve seg(1, {0, 0, 1, 1}, {{0, 0}, {10, 0}});
  CHECK(ArcLengthTable(seg, 1e-6).length() == Approx(10.0).epsilon(1e-14));
  const std::vector<Vec2> pts = resample_by_arc_length(seg, 1.0);
  REQUIRE(pts.size() == 12);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    CHECK(pts[i].x() == Approx(10.0 * static_cast<double>(i) / 11.0).margin(1e-12));
  }
  CHECK(pts.back() == Vec2(10, 0));
}

TEST_CASE("resampling: chords within the spacing, exact ends, uniform in arc length", "[arc_length]") {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const std::vector<Vec2> raw = test::random_path(seed, 4 + 3 * seed);
    const BSplineCurve c = control_point_curve(raw, 3, KnotPlacement::ChordLength);
    for (double h : {0.25, 1.0, 3.0}) {
      const std::vector<Vec2> pts = resample_by_arc_length(c, h);
      CHECK(test::max_chord(pts) <= h);
      CHECK(pts.front() == raw.front());
      CHECK(pts.back() == raw.back());
      // Equal arc-length steps L / K < h; a chord is shorter than its arc only
      // by ~ step^3 kappa^2 / 24, so at the smallest spacing all chords agree.
      const double len = ArcLengthTable(c, 1e-9).length();
      const double step = len / static_cast<double>(pts.size() - 1);
      CHECK(step < h);
      if (h == 0.25) {
        double shortest = 1e300;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
          shortest = std::min(shortest, (pts[i + 1] - pts[i]).norm());
        CHECK(shortest >= 0.99 * step);
      }
      CHECK(test::polyline_length(pts) <= len * (1 + 1e-12));
    }
  }
}

TEST_CASE("resampling adds points in turns too tight for the spacing", "[arc_length]") {
  //        V1
  //        /\        a sharp corner hugged within 0.01: with spacing 1 the
  //       /  \       chords would cut it by up to ~0.4 (unless a sample falls
  //     V0    \      on it); the deviation bound adds points.
  //             V2
  const std::vector<Vec2> raw{{0, 0}, {5, 8.66}, {12.3, 0}};
  const BSplineCurve c =
      control_point_curve(refine_control_polygon(raw, 3, 0.01), 3, KnotPlacement::ChordLength);
  const std::vector<Vec2> plain = resample_by_arc_length(c, 1.0);
  const std::vector<Vec2> tight = resample_by_arc_length(c, 1.0, 0.02);
  CHECK(tight.size() > plain.size());
  CHECK(test::distance_to_polyline(raw[1], tight) <= 0.01 + 0.02);
  CHECK(test::max_chord(tight) <= 1.0);
  for (std::size_t i = 1; i < tight.size(); ++i) CHECK(test::distance_to_polyline(tight[i], raw) <= 0.011);

  // Without a turn limit the samples with parameters are the same points; with
  // one, the tangent turns by at most that much from sample to sample.
  const CurveSamples same = sample_by_arc_length(c, 1.0, 0.02);
  CHECK(same.points == tight);
  REQUIRE(same.parameters.size() == tight.size());
  for (std::size_t i = 0; i < tight.size(); ++i) CHECK(c.point(same.parameters[i]) == tight[i]);
  const CurveSamples turned = sample_by_arc_length(c, 1.0, 0.02, 0.05, 1e-9);
  CHECK(turned.points.size() > tight.size());
  for (std::size_t i = 1; i < turned.points.size(); ++i) {
    const Vec2 d0 = c.first_derivative(turned.parameters[i - 1]);
    const Vec2 d1 = c.first_derivative(turned.parameters[i]);
    CHECK(std::abs(std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1))) <= 0.05);
  }
}

TEST_CASE("turn-limited sampling stops at chords of min_turn_chord near a cusp", "[arc_length]") {
  // C(u) = (200 u (1 - u) + 50 u^2, 0) goes out to x = 66.7 and back: C' = 0 at
  // u = 2/3, where the tangent flips. Split for its turn down to the recursion
  // limit, samples there came 1.4e-14 apart, under the resolution of their time
  // stamps at that arc length (a solve once failed on such a "jump in zero
  // time"); chords of at most min_turn_chord (here 1e-9) are no longer split
  // for their turn.
  const BSplineCurve cusp(2, {0, 0, 0, 1, 1, 1}, {{0, 0}, {100, 0}, {50, 0}});
  const CurveSamples s = sample_by_arc_length(cusp, 1.0, 0.05, 0.05, 1e-9);
  for (std::size_t i = 1; i < s.points.size(); ++i) {
    const double chord = (s.points[i] - s.points[i - 1]).norm();
    CHECK((chord == 0.0 || chord > 1e-10));
  }
  CHECK_FALSE(Trajectory::from_polyline(s.points, 1.0).check().has_value());
  CHECK(s.points.back() == Vec2(50, 0));
}

TEST_CASE("resampling refuses nonsense spacings", "[arc_length]") {
  const BSplineCurve seg(1, {0, 0, 1, 1}, {{0, 0}, {10, 0}});
  CHECK_THROWS_WITH(resample_by_arc_length(seg, 0.0),
                    "resample_by_arc_length: max_spacing must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(resample_by_arc_length(seg, 1.0, -1.0),
                    "resample_by_arc_length: max_deviation must be > 0 (got -1)");
  CHECK_THROWS_WITH(sample_by_arc_length(seg, 1.0, 1.0, 0.0),
                    "resample_by_arc_length: max_turn must be > 0 (got 0)");
  CHECK_THROWS_WITH(sample_by_arc_length(seg, 1.0, 1.0, 0.1),
                    "resample_by_arc_length: min_turn_chord must be > 0 with a finite max_turn (got 0)");
  CHECK_THROWS_WITH(
      resample_by_arc_length(seg, 1e-9),
      "resample_by_arc_length: a curve of length 10 at spacing 1e-09 needs more than 1e+08 samples");
  CHECK_THROWS_WITH(ArcLengthTable(seg, 0.0), "ArcLengthTable: inverse_tol must be finite and > 0 (got 0)");
}
