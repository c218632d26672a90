#include <catch2/catch.hpp>

#include <vector>

#include "cecbs/smoothing/smoothing_settings.hpp"

using namespace cecbs;

TEST_CASE("smoothing settings: defaults validate, nonsense is named", "[settings]") {
  SmoothingSettings s;
  REQUIRE_NOTHROW(s.validate());
  s.samples_per_unit = 0.0;
  CHECK_THROWS_WITH(s.validate(), Catch::Contains("'samples_per_unit' must be finite and > 0 (got 0)"));
  s = SmoothingSettings{};
  s.s_schedule = {1.0, -2.0};
  CHECK_THROWS_WITH(s.validate(), Catch::Contains("'s_schedule' values must be finite and >= 0 (got -2)"));
  s.s_schedule = std::vector<double>{};
  CHECK_THROWS_WITH(s.validate(), "smoothing setting 's_schedule' must list at least one value");
  s = SmoothingSettings{};
  s.degree = 8;
  CHECK_THROWS_WITH(s.validate(), "smoothing setting 'spline_degree' must be between 1 and 7 (got 8)");
  s = SmoothingSettings{};
  s.fit = static_cast<SplineFit>(5);
  CHECK_THROWS_WITH(s.validate(), "smoothing setting 'fit' is not a known fit (got 5)");
  s = SmoothingSettings{};
  s.knots = static_cast<KnotPlacement>(-1);
  CHECK_THROWS_WITH(s.validate(), "smoothing setting 'knots' is not a known placement (got -1)");
}

TEST_CASE("smoothing settings: auto values scale with the covering radius", "[settings]") {
  const SmoothingSettings at5 = SmoothingSettings{}.resolved(5.0);
  CHECK(*at5.s_schedule == std::vector<double>{100.0, 10.0, 1.0, 0.1});
  CHECK(*at5.samples_per_unit == Approx(1.0));
  const SmoothingSettings at_half = SmoothingSettings{}.resolved(0.5);
  CHECK((*at_half.s_schedule)[0] == Approx(1.0));
  CHECK(*at_half.samples_per_unit == Approx(10.0));
  SmoothingSettings fixed;
  fixed.samples_per_unit = 3.0;
  CHECK(*fixed.resolved(0.5).samples_per_unit == 3.0);  // a set value is absolute
  CHECK_THROWS_AS(SmoothingSettings{}.resolved(0.0), std::invalid_argument);
}

TEST_CASE("smoothing settings: any order of budgets, zero included, is accepted", "[settings]") {
  // The smoother sorts them (largest first); the paper lists them increasing.
  SmoothingSettings s;
  s.s_schedule = {0.0, 1.0, 10.0, 100.0};
  CHECK_NOTHROW(s.validate());
  s.s_schedule = {5.0};
  CHECK_NOTHROW(s.validate());
}
