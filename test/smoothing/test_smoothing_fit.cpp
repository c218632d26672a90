// The penalised least-squares smoothing fit: its data, its optimality, the
// monotone residual, and that the bisection meets the smoothing factor s.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "knot_vector.hpp"
#include "smoothing_fit.hpp"
#include "smoothing_test_util.hpp"

using namespace cecbs;

namespace {
PenalisedSplineFit fit_for(const std::vector<Vec2>& raw, std::size_t n_ctrl, int p) {
  FitData data = densify_path(raw);
  std::vector<double> knots = approximation_knots(data.params, n_ctrl, p);
  return PenalisedSplineFit(std::move(data), p, std::move(knots));
}

// A regular polygon of n vertices on the circle of radius r about the origin,
// from angle 0 to `turn` radians (counter-clockwise).
std::vector<Vec2> arc_polygon(double r, double turn, int n) {
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = turn * k / (n - 1);
    pts.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return pts;
}
}  // namespace

TEST_CASE("fit data: 16 points per segment, denser near the vertices, exact ends", "[fit]") {
  // (0,0) --8--> (8,0) --4--> (8,4)
  const FitData d = densify_path({{0, 0}, {8, 0}, {8, 4}});
  REQUIRE(d.points.size() == 2 * kDataPerSegment + 1);
  CHECK(d.points.front() == Vec2(0, 0));
  CHECK(d.points.back() == Vec2(8, 4));
  CHECK(d.points[kDataPerSegment] == Vec2(8, 0));
  CHECK(d.points[kDataPerSegment / 2].isApprox(Vec2(4, 0)));  // cosine spacing is symmetric
  CHECK(d.params[kDataPerSegment] == Approx(8.0 / 12.0));
  CHECK(d.params.back() == 1.0);
  CHECK(std::is_sorted(d.params.begin(), d.params.end()));
  // Gaps grow from the vertex to the middle of the segment.
  for (std::size_t j = 1; j < kDataPerSegment / 2; ++j) {
    CHECK((d.points[j + 1] - d.points[j]).norm() > (d.points[j] - d.points[j - 1]).norm());
  }
  CHECK_THROWS_WITH(densify_path({{1, 2}}), "densify_path: needs at least 2 points (got 1)");
}

TEST_CASE("penalised fit: the solution minimises the objective, residual monotone in lambda", "[fit]") {
  const std::vector<Vec2> raw = test::random_path(3, 10);
  const PenalisedSplineFit fit = fit_for(raw, 12, 3);
  for (double lambda : {1e-3, 1.0, 1e3}) {
    const double w = lambda * fit.lambda_scale();
    const PenalisedSplineFit::Solution sol = fit.solve(w);
    CHECK(sol.control_points.front() == raw.front());
    CHECK(sol.control_points.back() == raw.back());
    CHECK(sol.residual == Approx(fit.residual(sol.control_points)));
    const double objective = sol.residual + w * sol.roughness;
    // Moving any free control point in any direction does not lower it.
    for (std::size_t i = 1; i + 1 < sol.control_points.size(); ++i) {
      for (const Vec2& dir : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) {
        std::vector<Vec2> moved = sol.control_points;
        moved[i] += 1e-4 * dir;
        const double j = fit.residual(moved) + w * PenalisedSplineFit::roughness(moved);
        CHECK(j >= objective - 1e-9 * objective);
      }
    }
  }
  double previous = 0.0;
  for (double e = -9.0; e <= 9.0; e += 0.5) {
    const double r = fit.solve(std::pow(10.0, e) * fit.lambda_scale()).residual;
    CHECK(r >= previous * (1 - 1e-9));
    previous = r;
  }
  CHECK_THROWS_WITH(fit.solve(0.0), "PenalisedSplineFit::solve: lambda must be finite and > 0 (got 0)");
}

TEST_CASE("smoothing fit meets s: residual <= s, and close to s when s is active", "[fit]") {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const std::vector<Vec2> raw = test::random_path(seed, 5 + 3 * seed);
    for (KnotPlacement knots : {KnotPlacement::Uniform, KnotPlacement::ChordLength}) {
      for (double s : {1000.0, 100.0, 10.0, 1.0}) {
        const SmoothingFitResult r = fit_smoothing_spline(raw, 3, knots, s);
        CHECK(r.curve.point(0.0) == raw.front());
        CHECK(r.curve.point(1.0) == raw.back());
        CHECK(r.data_points == (raw.size() - 1) * kDataPerSegment + 1);
        if (!r.target_met) continue;  // checked below with a reachable s
        CHECK(r.residual <= s);
        // Active unless even the straight limit (lambda at its top) meets s.
        if (r.residual < s * (1 - 1e-6)) CHECK(r.lambda > 1e8);
      }
      // s = 1 on paths with 5..32 points and turns up to 90 degrees: with the
      // knots clustered at the vertices (chord length) it is reachable after
      // refinement, and active; uniform knots may not reach it, and say so.
      const SmoothingFitResult one = fit_smoothing_spline(raw, 3, knots, 1.0);
      if (knots == KnotPlacement::ChordLength) CHECK(one.target_met);
      CHECK(one.target_met == (one.residual <= 1.0));
      if (one.target_met) CHECK(one.residual >= 1.0 - 1e-6);
      if (!one.target_met) CHECK(one.refinements > 0);
    }
  }
}

TEST_CASE("smoothing fit: the straight limit, and an unreachable s", "[fit]") {
  //  (0,0) ---- (10,1) ---- (20,0)   a slight bend: residual of the chord is
  //                                   small, so a large s is inactive
  const std::vector<Vec2> bend{{0, 0}, {10, 1}, {20, 0}};
  const SmoothingFitResult loose = fit_smoothing_spline(bend, 3, KnotPlacement::ChordLength, 1e6);
  CHECK(loose.target_met);
  CHECK(loose.residual < 1e6);
  CHECK(test::directed_distance({loose.curve.point(0.5)}, {{0, 0}, {20, 0}}) < 1e-3);
  // A right angle cannot be followed exactly by a C^2 curve: s = 1e-9 is out
  // of reach; the fit refines its basis and returns its closest curve.
  const std::vector<Vec2> corner{{0, 0}, {10, 0}, {10, 10}};
  const SmoothingFitResult tight = fit_smoothing_spline(corner, 3, KnotPlacement::ChordLength, 1e-9);
  CHECK_FALSE(tight.target_met);
  CHECK(tight.refinements > 0);
  CHECK(tight.residual > 1e-9);
  const SmoothingFitResult reachable = fit_smoothing_spline(corner, 3, KnotPlacement::ChordLength, 0.5);
  CHECK(reachable.target_met);
  CHECK(tight.residual < reachable.residual);
  CHECK_THROWS_WITH(fit_smoothing_spline(corner, 3, KnotPlacement::Uniform, -1.0),
                    "fit_smoothing_spline: smoothing factor s must be finite and >= 0 (got -1)");
}

TEST_CASE("smoothing fit to a circle's polygon has curvature about 1 / R", "[fit]") {
  //        _.--._        a half circle of radius 50 as a 40-gon: the fit may
  //      .'      '.      deviate from the chords as much as the circle does,
  //     /          \     and the smoothest such curve bends at ~1/50.
  const double r = 50.0;
  const std::vector<Vec2> arc = arc_polygon(r, std::numbers::pi, 40);
  double circle_residual = 0.0;
  for (const Vec2& q : densify_path(arc).points) circle_residual += (q.norm() - r) * (q.norm() - r);
  const SmoothingFitResult fit =
      fit_smoothing_spline(arc, 3, KnotPlacement::ChordLength, 2.0 * circle_residual);
  REQUIRE(fit.target_met);
  for (double u = 0.1; u <= 0.9; u += 0.02) CHECK(fit.curve.curvature(u) == Approx(1.0 / r).epsilon(0.03));
}
