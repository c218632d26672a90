// B-spline basis functions, knot vectors and curves: the defining properties of
// The NURBS Book (ch. 2-3, 9) checked on random knot vectors and curves.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "bspline_basis.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/smoothing/bspline_curve.hpp"
#include "knot_vector.hpp"
#include "smoothing_test_util.hpp"

using namespace cecbs;

namespace {
// Eq. 2.5 taken literally (with 0/0 = 0): an independent reference for A2.2.
double cox_de_boor(std::size_t i, int p, double u, const std::vector<double>& U) {
  if (p == 0) {
    // The closed last span, as FindSpan treats u = u_max.
    const bool last = u == U.back() && U[i] < U[i + 1] && U[i + 1] == U.back();
    return (U[i] <= u && u < U[i + 1]) || last ? 1.0 : 0.0;
  }
  const double d1 = U[i + static_cast<std::size_t>(p)] - U[i];
  const double d2 = U[i + static_cast<std::size_t>(p) + 1] - U[i + 1];
  const double a = d1 > 0.0 ? (u - U[i]) / d1 * cox_de_boor(i, p - 1, u, U) : 0.0;
  const double b =
      d2 > 0.0 ? (U[i + static_cast<std::size_t>(p) + 1] - u) / d2 * cox_de_boor(i + 1, p - 1, u, U) : 0.0;
  return a + b;
}

// A clamped knot vector on [0, 1] with random interior knots, some repeated
// (multiplicity <= p).
std::vector<double> random_knots(Rng& rng, std::size_t n_ctrl, int p) {
  std::vector<double> interior;
  while (interior.size() + static_cast<std::size_t>(p) + 1 < n_ctrl) {
    const double u = uniform(rng, 0.05, 0.95);
    const std::size_t copies = 1 + uniform_index(rng, static_cast<std::uint64_t>(p));
    for (std::size_t c = 0; c < copies && interior.size() + static_cast<std::size_t>(p) + 1 < n_ctrl; ++c) {
      interior.push_back(u);
    }
  }
  std::sort(interior.begin(), interior.end());
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, 1.0);
  return knots;
}

BSplineCurve random_curve(Rng& rng, int p, std::size_t n_ctrl) {
  std::vector<Vec2> cp;
  for (std::size_t i = 0; i < n_ctrl; ++i) cp.emplace_back(uniform(rng, -10, 10), uniform(rng, -10, 10));
  return BSplineCurve(p, random_knots(rng, n_ctrl, p), cp);
}
}  // namespace

TEST_CASE("basis functions: partition of unity, non-negativity, the recursion", "[bspline][basis]") {
  Rng rng(7);
  for (int p = 1; p <= 5; ++p) {
    for (int trial = 0; trial < 10; ++trial) {
      const std::size_t n_ctrl = static_cast<std::size_t>(p) + 1 + uniform_index(rng, 8);
      const std::vector<double> U = random_knots(rng, n_ctrl, p);
      for (int k = 0; k <= 50; ++k) {
        const double u = k == 50 ? 1.0 : uniform01(rng);
        const std::size_t span = find_span(p, U, u);
        REQUIRE(U[span] <= u);
        REQUIRE((u < U[span + 1] || (u == 1.0 && span == n_ctrl - 1)));
        std::array<double, kMaxSplineDegree + 1> n{};
        basis_functions(span, u, p, U, std::span<double>(n.data(), static_cast<std::size_t>(p) + 1));
        double sum = 0.0;
        for (int j = 0; j <= p; ++j) {
          CHECK(n[static_cast<std::size_t>(j)] >= 0.0);
          sum += n[static_cast<std::size_t>(j)];
          const double ref =
              cox_de_boor(span - static_cast<std::size_t>(p) + static_cast<std::size_t>(j), p, u, U);
          CHECK(n[static_cast<std::size_t>(j)] == Approx(ref).margin(1e-12));
        }
        CHECK(sum == Approx(1.0).epsilon(1e-13));
      }
    }
  }
}

TEST_CASE("basis derivatives match finite differences of the basis", "[bspline][basis]") {
  Rng rng(11);
  const double h = 1e-6;
  for (int p = 1; p <= 5; ++p) {
    const std::vector<double> U = uniform_knots(static_cast<std::size_t>(p) + 4, p);
    for (int k = 0; k < 20; ++k) {
      const double u = uniform(rng, 0.01, 0.99);
      const std::size_t span = find_span(p, U, u);
      if (u - h < U[span] || u + h >= U[span + 1]) continue;  // stay on one polynomial piece
      const BasisDerivatives d = basis_function_derivatives(span, u, p, p, U);
      std::array<double, 8> lo{};
      std::array<double, 8> mid{};
      std::array<double, 8> hi{};
      const auto n = static_cast<std::size_t>(p) + 1;
      basis_functions(span, u - h, p, U, std::span<double>(lo.data(), n));
      basis_functions(span, u, p, U, std::span<double>(mid.data(), n));
      basis_functions(span, u + h, p, U, std::span<double>(hi.data(), n));
      double d1_sum = 0.0;
      for (std::size_t j = 0; j < n; ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        CHECK(d(0, jj) == Approx(mid[j]).margin(1e-14));
        CHECK(d(1, jj) == Approx((hi[j] - lo[j]) / (2 * h)).margin(1e-6));
        if (p >= 2) CHECK(d(2, jj) == Approx((hi[j] - 2 * mid[j] + lo[j]) / (h * h)).margin(2e-2));
        d1_sum += d(1, jj);
      }
      CHECK(d1_sum == Approx(0.0).margin(1e-9));  // derivative of the partition of unity
    }
  }
  CHECK_THROWS_WITH(basis_function_derivatives(3, 0.5, 3, 4, uniform_knots(4, 3)),
                    "basis_function_derivatives: order must be in [0, 3] (got 4)");
}

TEST_CASE("find_span rejects parameters outside the domain", "[bspline][basis]") {
  const std::vector<double> U = uniform_knots(5, 2);  // 0 0 0 1/3 2/3 1 1 1
  CHECK(find_span(2, U, 0.0) == 2);
  CHECK(find_span(2, U, 0.5) == 3);
  CHECK(find_span(2, U, 1.0) == 4);
  CHECK_THROWS_WITH(find_span(2, U, 1.5), "find_span: parameter 1.5 outside the domain [0, 1]");
  CHECK_THROWS_AS(find_span(2, U, std::nan("")), std::out_of_range);
}

TEST_CASE("knot vectors are clamped, ordered and follow eq. 9.8 and 9.69", "[bspline][knots]") {
  // Points: (0,0) -1- (1,0) -3- (1,3) : chord parameters 0, 1/4, 1.
  const std::vector<double> ubar = chord_length_parameters({{0, 0}, {1, 0}, {1, 3}});
  REQUIRE(ubar.size() == 3);
  CHECK(ubar[1] == Approx(0.25));
  CHECK(ubar.back() == 1.0);
  CHECK(uniform_knots(5, 3) == std::vector<double>{0, 0, 0, 0, 0.5, 1, 1, 1, 1});
  // Averaging with p = 2 of 0, 0.25, 0.5, 1: one interior knot (0.25 + 0.5) / 2.
  const std::vector<double> avg = averaged_knots({0.0, 0.25, 0.5, 1.0}, 2);
  CHECK(avg == std::vector<double>{0, 0, 0, 0.375, 1, 1, 1});

  Rng rng(3);
  std::vector<double> params{0.0};
  for (int k = 0; k < 40; ++k) params.push_back(params.back() + uniform(rng, 0.1, 1.0));
  for (double& u : params) u /= params.back();
  for (int p = 1; p <= 4; ++p) {
    for (std::size_t n_ctrl : {static_cast<std::size_t>(p) + 1, std::size_t{10}, std::size_t{20}}) {
      const std::vector<double> knots = approximation_knots(params, n_ctrl, p);
      REQUIRE(knots.size() == n_ctrl + static_cast<std::size_t>(p) + 1);
      CHECK(std::is_sorted(knots.begin(), knots.end()));
      // A valid clamped knot vector: the curve constructor accepts it.
      CHECK_NOTHROW(BSplineCurve(p, knots, std::vector<Vec2>(n_ctrl, Vec2::Zero())));
    }
  }
  CHECK_THROWS_WITH(chord_length_parameters({{1, 1}, {1, 1}}),
                    "chord_length_parameters: total chord length must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(uniform_knots(3, 3), "uniform_knots: degree 3 needs at least 4 control points (got 3)");
  CHECK_THROWS_WITH(approximation_knots({0.0, 0.5, 1.0}, 3, 2),
                    "approximation_knots: needs more data points (3) than control points (3)");
}

TEST_CASE("clamped curves interpolate their end control points", "[bspline][curve]") {
  Rng rng(5);
  for (int p = 1; p <= 5; ++p) {
    const BSplineCurve c = random_curve(rng, p, static_cast<std::size_t>(p) + 5);
    CHECK(c.point(c.u_min()) == c.control_points().front());
    CHECK(c.point(c.u_max()) == c.control_points().back());
    // and continuously so: just inside the domain the curve is next to them.
    CHECK((c.point(std::nextafter(c.u_max(), 0.0)) - c.control_points().back()).norm() <= 1e-12);
    const SplineData data = c.to_data();
    CHECK(BSplineCurve::from_data(data).control_points() == c.control_points());
  }
}

TEST_CASE("curve derivatives match finite differences of the curve", "[bspline][curve]") {
  Rng rng(13);
  const double h = 1e-5;
  for (int p = 1; p <= 5; ++p) {
    const BSplineCurve c = random_curve(rng, p, static_cast<std::size_t>(p) + 6);
    int checked = 0;
    for (int k = 0; k < 60; ++k) {
      const double u = uniform(rng, 0.02, 0.98);
      const std::size_t span = find_span(p, c.knots(), u);
      if (u - h < c.knots()[span] || u + h >= c.knots()[span + 1]) continue;  // one polynomial piece
      ++checked;
      const Vec2 fd1 = (c.point(u + h) - c.point(u - h)) / (2 * h);
      const Vec2 fd2 = (c.point(u + h) - 2 * c.point(u) + c.point(u - h)) / (h * h);
      CHECK((c.first_derivative(u) - fd1).norm() <= 1e-6 * (1.0 + c.first_derivative(u).norm()));
      CHECK((c.second_derivative(u) - fd2).norm() <= 1e-3 * (1.0 + c.second_derivative(u).norm()));
      if (p == 1) CHECK(c.second_derivative(u).norm() == 0.0);
    }
    CHECK(checked > 30);
  }
}

TEST_CASE("curvature of the parabola y = x^2 is 2 / (1 + 4x^2)^1.5", "[bspline][curve]") {
  //      y
  //  P0  |  P2     P0 = (-1, 1), P1 = (0, -1), P2 = (1, 1): the quadratic Bezier
  //   \  |  /      (clamped, one span) is x = 2u - 1, y = x^2, turning left.
  //    \ | /
  //  ----+---- x
  //      P1
  const BSplineCurve c(2, {0, 0, 0, 1, 1, 1}, {{-1, 1}, {0, -1}, {1, 1}});
  for (double u : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const double x = 2 * u - 1;
    CHECK(c.point(u).x() == Approx(x));
    CHECK(c.point(u).y() == Approx(x * x).margin(1e-14));
    CHECK(c.curvature(u) == Approx(2.0 / std::pow(1 + 4 * x * x, 1.5)));
  }
  // Mirrored (traversed right to left) it turns right: negative curvature.
  const BSplineCurve back(2, {0, 0, 0, 1, 1, 1}, {{1, 1}, {0, -1}, {-1, 1}});
  CHECK(back.curvature(0.5) == Approx(-2.0));
}

TEST_CASE("each curve piece lies in the convex hull of its p + 1 control points", "[bspline][curve]") {
  Rng rng(17);
  for (int p = 1; p <= 4; ++p) {
    const BSplineCurve c = random_curve(rng, p, 9);
    const auto& U = c.knots();
    for (int k = 0; k <= 200; ++k) {
      const double u = k / 200.0;
      const std::size_t span = find_span(p, U, u);
      const std::vector<Vec2> local(c.control_points().begin() + static_cast<std::ptrdiff_t>(span) - p,
                                    c.control_points().begin() + static_cast<std::ptrdiff_t>(span) + 1);
      CHECK(test::in_convex_hull(c.point(u), local, 1e-9));
      CHECK(test::in_convex_hull(c.point(u), c.control_points(), 1e-9));
    }
  }
}

TEST_CASE("curve construction names what is wrong", "[bspline][curve]") {
  const std::vector<Vec2> cp{{0, 0}, {1, 0}, {2, 1}, {3, 1}};
  CHECK_THROWS_WITH(BSplineCurve(0, {0, 1}, {{0, 0}}), "BSplineCurve: degree must be in [1, 7] (got 0)");
  CHECK_THROWS_WITH(BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1}, cp),
                    "BSplineCurve: degree 3 with 4 control points needs 8 knots (got 7)");
  CHECK_THROWS_WITH(BSplineCurve(3, {0, 0, 0, 0.5, 1, 1, 1, 1}, cp),
                    "BSplineCurve: knot vector is not clamped: the first and last 4 knots must be equal");
  CHECK_THROWS_WITH(BSplineCurve(2, {0, 0, 0, 0.7, 0.5, 1, 1}, cp),
                    "BSplineCurve: knots decrease at index 4");
  CHECK_THROWS_WITH(BSplineCurve(1, {0, 0, 0.5, 0.5, 1, 1}, cp),
                    "BSplineCurve: interior knot 0.5 has multiplicity above the degree");
  CHECK_THROWS_WITH(BSplineCurve(2, {0, 0, 0, 0.5, 1, 1, 1}, {{0, 0}, {1, 0}, {2, 1}, {NAN, 1}}),
                    "BSplineCurve: control point 3 is not finite");
  CHECK_THROWS_WITH(BSplineCurve(3, {0, 0, 0, 0, 1, 1, 1, 1}, cp).point(-0.1),
                    "find_span: parameter -0.1 outside the domain [0, 1]");
}
