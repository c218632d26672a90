// The control-point fit of the CE-CBS paper and its refinement that hugs the
// raw polyline within a chosen distance.
#include <catch2/catch.hpp>

#include <vector>

#include "control_polygon.hpp"
#include "smoothing_test_util.hpp"

using namespace cecbs;

namespace {
std::vector<Vec2> sample_curve(const BSplineCurve& c, int n) {
  std::vector<Vec2> out;
  for (int k = 0; k <= n; ++k) out.push_back(c.point(c.u_min() + (c.u_max() - c.u_min()) * k / n));
  return out;
}
}  // namespace

TEST_CASE("control-point curve: ends, degree reduction, convex hull of the raw points", "[control_points]") {
  //  (0,10)          (20,10)
  //     +---------------+      three legs, two right-angle turns
  //     |               |
  //     +               +
  //  (0,0)           (20,0)
  const std::vector<Vec2> u_turn{{0, 0}, {0, 10}, {20, 10}, {20, 0}};
  for (KnotPlacement knots : {KnotPlacement::Uniform, KnotPlacement::ChordLength}) {
    const BSplineCurve c = control_point_curve(u_turn, 3, knots);
    CHECK(c.degree() == 3);
    CHECK(c.control_points() == u_turn);
    CHECK(c.point(c.u_min()) == u_turn.front());
    CHECK(c.point(c.u_max()) == u_turn.back());
    for (const Vec2& q : sample_curve(c, 400)) CHECK(test::in_convex_hull(q, u_turn, 1e-9));
    // Three points allow degree 2 at most (p <= n_points - 1); two give the segment.
    CHECK(control_point_curve({{0, 0}, {5, 5}, {10, 0}}, 3, knots).degree() == 2);
    CHECK(control_point_curve({{0, 0}, {10, 0}}, 3, knots).degree() == 1);
  }
  Rng rng(1);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const std::vector<Vec2> raw = test::random_path(seed, 5 + seed);
    const BSplineCurve c = control_point_curve(raw, 3, KnotPlacement::ChordLength);
    for (const Vec2& q : sample_curve(c, 300)) CHECK(test::in_convex_hull(q, raw, 1e-9));
  }
}

TEST_CASE("refined control polygon: points on the raw path, in order, ends kept", "[control_points]") {
  for (int p = 1; p <= 5; ++p) {
    const std::vector<Vec2> raw = test::random_path(40 + static_cast<std::uint64_t>(p), 8);
    const std::vector<Vec2> refined = refine_control_polygon(raw, p, 2.0);
    REQUIRE(refined.size() == raw.size() + 2 * static_cast<std::size_t>(p - 1) * (raw.size() - 2));
    CHECK(refined.front() == raw.front());
    CHECK(refined.back() == raw.back());
    // Every point on the raw polyline, and the arc position along it increases.
    double last_position = -1.0;
    for (const Vec2& q : refined) {
      double position = 0.0;
      double best = 1e300;
      double at = 0.0;
      for (std::size_t i = 0; i + 1 < raw.size(); ++i) {
        const double d = point_segment_distance(q, raw[i], raw[i + 1]);
        if (d < best - 1e-12) {
          best = d;
          at = position + (q - raw[i]).norm();
        }
        position += (raw[i + 1] - raw[i]).norm();
      }
      CHECK(best <= 1e-9);
      CHECK(at > last_position);
      last_position = at;
    }
  }
}

TEST_CASE("refined control polygon keeps the curve within the hug distance", "[control_points]") {
  //  V0 ------------- V1        the inserted points A, B sit within d of V1 on
  //              A2 A1 | B1     its legs; each curve piece lies in the hull of
  //                    | B2     p + 1 consecutive control points: on one leg,
  //                    V2       or within d of one vertex.
  for (int p = 2; p <= 5; ++p) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const std::vector<Vec2> raw = test::random_path(100 + seed, 6 + 2 * seed, 120.0);
      double previous = 1e300;
      for (double hug : {8.0, 3.0, 1.0, 0.3, 0.0}) {
        for (KnotPlacement knots : {KnotPlacement::Uniform, KnotPlacement::ChordLength}) {
          const BSplineCurve c = control_point_curve(refine_control_polygon(raw, p, hug), p, knots);
          const double deviation = test::directed_distance(sample_curve(c, 500), raw);
          CHECK(deviation <= hug + 1e-9 * test::polyline_length(raw));
          if (knots == KnotPlacement::ChordLength) {
            CHECK(deviation <= previous + 1e-9);
            previous = deviation;
          }
        }
      }
    }
  }
}

TEST_CASE("control polygons with coincident points or bad distances are refused", "[control_points]") {
  CHECK_THROWS_WITH(control_point_curve({{0, 0}, {1, 1}, {1, 1}}, 3, KnotPlacement::ChordLength),
                    "control_point_curve: points 1 and 2 coincide");
  CHECK_THROWS_WITH(control_point_curve({{0, 0}}, 3, KnotPlacement::Uniform),
                    "control_point_curve: needs at least 2 points (got 1)");
  CHECK_THROWS_WITH(refine_control_polygon({{0, 0}, {1, 0}, {1, 1}}, 3, -1.0),
                    "refine_control_polygon: hug distance must be finite and >= 0 (got -1)");
  CHECK_THROWS_WITH(refine_control_polygon({{0, 0}, {1, 0}}, 0, 1.0),
                    "refine_control_polygon: degree must be >= 1 (got 0)");
}
