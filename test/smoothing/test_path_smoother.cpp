// PathSmoother: the dense polyline's contract and the retry schedule.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "cecbs/smoothing/path_smoother.hpp"
#include "smoothing_test_util.hpp"

using namespace cecbs;

namespace {
// The settings at the scale of these paths' units (covering radius 5: the
// former absolute defaults).
SmoothingSettings settings_with(SplineFit fit, KnotPlacement knots = KnotPlacement::ChordLength) {
  SmoothingSettings s;
  s.fit = fit;
  s.knots = knots;
  return s.resolved(5.0);
}
}  // namespace

TEST_CASE("smoother: attempts per fit follow the schedule", "[smoother]") {
  SmoothingSettings s = settings_with(SplineFit::ControlPoints);
  s.s_schedule = {4.0, 1.0};
  CHECK(PathSmoother(s).attempts() == 3);
  s.fit = SplineFit::Smoothing;
  CHECK(PathSmoother(s).attempts() == 2);
  const std::vector<Vec2> raw = test::random_path(1, 6);
  CHECK_THROWS_WITH(PathSmoother(s).smooth(raw, 2), "PathSmoother: attempt 2 out of range (there are 2)");
  s.samples_per_unit = -1.0;
  CHECK_THROWS_WITH(PathSmoother(s), Catch::Contains("'samples_per_unit' must be finite and > 0 (got -1)"));
  // `auto` values must be resolved for a radius first.
  CHECK_THROWS_WITH(PathSmoother(SmoothingSettings{}), Catch::Contains("resolve them first"));
  CHECK_NOTHROW(PathSmoother(SmoothingSettings{}.resolved(0.3)));
}

TEST_CASE("smoother: dense polyline spacing and exact ends for every fit and attempt", "[smoother]") {
  for (SplineFit fit : {SplineFit::ControlPoints, SplineFit::Smoothing}) {
    for (KnotPlacement knots : {KnotPlacement::Uniform, KnotPlacement::ChordLength}) {
      for (double density : {0.5, 1.0, 2.5}) {
        SmoothingSettings s = settings_with(fit, knots);
        s.samples_per_unit = density;
        const PathSmoother smoother(s);
        for (std::uint64_t seed = 0; seed < 4; ++seed) {
          const std::vector<Vec2> raw = test::random_path(seed, 3 + 5 * seed);
          for (std::size_t a = 0; a < smoother.attempts(); ++a) {
            const SmoothedPath out = smoother.smooth(raw, a);
            CHECK(test::max_chord(out.polyline) <= 1.0 / density);
            CHECK(out.polyline.front() == raw.front());
            CHECK(out.polyline.back() == raw.back());
            const BSplineCurve c = BSplineCurve::from_data(out.spline);
            CHECK(c.control_points().front() == raw.front());
            CHECK(c.control_points().back() == raw.back());
            CHECK(c.degree() == std::min(3, static_cast<int>(raw.size()) - 1));
          }
        }
      }
    }
  }
}

TEST_CASE("smoother: later attempts hug the raw path closer", "[smoother]") {
  // Hausdorff distance between the dense polyline and the raw polyline, per
  // attempt: non-increasing, and for the refined control points within
  // sqrt(s) of the raw path (its samples are curve points; only the chords
  // between them may stray a little further, h / 20).
  for (SplineFit fit : {SplineFit::ControlPoints, SplineFit::Smoothing}) {
    SmoothingSettings s = settings_with(fit);
    s.s_schedule = {0.0, 1.0, 10.0, 100.0};  // the paper's order; tried largest first
    const PathSmoother smoother(s);
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      const std::vector<Vec2> raw = test::random_path(200 + seed, 4 + 4 * seed);
      double previous = 1e300;
      double first = 0.0;
      for (std::size_t a = 0; a < smoother.attempts(); ++a) {
        const std::vector<Vec2> dense = smoother.smooth(raw, a).polyline;
        const double h = test::hausdorff(dense, raw);
        CHECK(h <= previous + 1e-9);
        previous = h;
        if (a == 0) first = h;
        if (fit == SplineFit::ControlPoints && a > 0) {
          const double budget = std::sqrt(std::vector<double>{100.0, 10.0, 1.0, 0.0}[a - 1]);
          CHECK(test::directed_distance(dense, raw) <= budget + 1e-9 * test::polyline_length(raw));
        }
      }
      // The last attempt is far closer than the first: the control points
      // with s = 0 follow the raw path up to the chord error; the smoothing
      // fit with s = 0 is its least-squares fit on the finest basis.
      CHECK(previous <= 0.25 * first);
    }
  }
}

TEST_CASE("smoother: a two-point path gives the straight segment", "[smoother]") {
  // (1,2) ------------------------- (13,7): length 13, so 14 pieces (spacing
  // strictly below 1, with a margin for rounding)
  for (SplineFit fit : {SplineFit::ControlPoints, SplineFit::Smoothing}) {
    const PathSmoother smoother(settings_with(fit));
    const SmoothedPath out = smoother.smooth({{1, 2}, {13, 7}}, smoother.attempts() - 1);
    CHECK(out.spline.degree == 1);
    REQUIRE(out.polyline.size() == 15);
    for (const Vec2& q : out.polyline) CHECK(point_segment_distance(q, {1, 2}, {13, 7}) <= 1e-12);
    CHECK(test::polyline_length(out.polyline) == Approx(13.0));
  }
}

TEST_CASE("smoother: duplicates, zero length, determinism, long paths", "[smoother]") {
  const PathSmoother smoother(settings_with(SplineFit::Smoothing));
  const std::vector<Vec2> raw = test::random_path(9, 12);
  std::vector<Vec2> doubled;
  for (const Vec2& q : raw) doubled.insert(doubled.end(), {q, q});
  CHECK(smoother.smooth(doubled, 1).polyline == smoother.smooth(raw, 1).polyline);
  CHECK(smoother.smooth(raw, 2).polyline == smoother.smooth(raw, 2).polyline);

  const SmoothedPath still = smoother.smooth({{3, 3}, {3, 3}, {3, 3}}, 0);
  CHECK(still.polyline == std::vector<Vec2>{{3, 3}, {3, 3}});

  const std::vector<Vec2> long_path = test::random_path(10, 300);
  for (SplineFit fit : {SplineFit::ControlPoints, SplineFit::Smoothing}) {
    const SmoothedPath out = PathSmoother(settings_with(fit)).smooth(long_path, 1);
    CHECK(test::max_chord(out.polyline) <= 1.0);
    CHECK(out.polyline.back() == long_path.back());
  }
}

TEST_CASE("smoother: bad raw paths are named", "[smoother]") {
  const PathSmoother smoother(settings_with(SplineFit::ControlPoints));
  CHECK_THROWS_WITH(smoother.smooth({{0, 0}}, 0),
                    "PathSmoother: the raw path needs at least 2 points (got 1)");
  CHECK_THROWS_WITH(smoother.smooth({{0, 0}, {1, NAN}}, 0), "PathSmoother: raw path point 1 is not finite");
}

TEST_CASE("smoother: headings are the unwrapped tangent directions", "[smoother]") {
  // A straight raw path: every heading is the segment's direction.
  const PathSmoother smoother(settings_with(SplineFit::Smoothing));
  const SmoothedPath line = smoother.smooth({{1, 2}, {13, 7}}, 0);
  REQUIRE(line.headings.size() == line.polyline.size());
  for (double h : line.headings) CHECK(h == Approx(std::atan2(5.0, 12.0)).margin(1e-12));

  // A path that winds round twice (a square spiral): the headings keep turning
  // past +-pi instead of jumping back, turn by at most kHeadingTurnPerChord per
  // chord, and each chord points along the headings of its ends.
  //   +---------+
  //   | +-----+ |
  //   | |  s  | |
  //   | +---  | |
  //   +-------+ |
  const std::vector<Vec2> spiral{{0, 0},  {4, 0}, {4, 4},  {-4, 4},  {-4, -4},
                                 {8, -4}, {8, 8}, {-8, 8}, {-8, -8}, {12, -8}};
  for (SplineFit fit : {SplineFit::ControlPoints, SplineFit::Smoothing}) {
    const PathSmoother sm(settings_with(fit));
    for (std::size_t a = 0; a < sm.attempts(); ++a) {
      const SmoothedPath out = sm.smooth(spiral, a, kHeadingTurnPerChord, 1e-9);
      REQUIRE(out.headings.size() == out.polyline.size());
      CHECK(out.polyline.front() == spiral.front());
      CHECK(out.polyline.back() == spiral.back());
      for (std::size_t k = 1; k < out.polyline.size(); ++k) {
        CHECK(std::abs(out.headings[k] - out.headings[k - 1]) < 3.14159265358979323846);
        const Vec2 d = out.polyline[k] - out.polyline[k - 1];
        if (d.norm() < 1e-9) continue;
        const double mid = 0.5 * (out.headings[k] + out.headings[k - 1]);
        const double off =
            std::abs(std::remainder(std::atan2(d.y(), d.x()) - mid, 2.0 * 3.14159265358979323846));
        CHECK(std::abs(out.headings[k] - out.headings[k - 1]) <= kHeadingTurnPerChord + 1e-12);
        CHECK(off <= kHeadingTurnPerChord);
      }
      // Counter-clockwise twice round: the last heading is at least 3 pi above the first.
      CHECK(out.headings.back() - out.headings.front() > 3.0 * 3.14159265358979323846);
    }
  }
}
