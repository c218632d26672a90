#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/same_plans.hpp"
#include "cecbs/core/scenario_io.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/settings_io.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

double counter(const Solution& s, const std::string& name) {
  const std::optional<double> value = s.counter(name);
  if (!value) FAIL("no counter " << name);
  return *value;
}

void require_valid(const Scenario& s, const SolveResult& r) {
  REQUIRE(r.solution.status == Status::Solved);
  const auto problems = plan_problems(s, r.solution, AtGoal::Park);
  for (const std::string& p : problems) UNSCOPED_INFO(p);
  CHECK(problems.empty());
  REQUIRE(r.final_node);
  CHECK(violated_constraints(r, AtGoal::Park) == 0);
  CHECK(r.final_node->conflicts() == 0);
}

Scenario bundled(const std::string& name) {
  return load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
}

}  // namespace

TEST_CASE("CE-CBS focal: W = 1 is best-first search, the default's plan", "[solver][focal]") {
  for (const std::string name : {"star3", "swap_gap"}) {
    INFO(name);
    const Scenario s = bundled(name);
    const SolverSettings defaults = settings_from_scenario(s);
    REQUIRE(defaults.high.suboptimality == 1.0);
    SolverSettings one = defaults;
    one.high.suboptimality = 1.0;
    const SolveResult a = solve_cecbs(s, defaults);
    const SolveResult b = solve_cecbs(s, one);
    require_valid(s, a);
    CHECK(same_plans(a.solution, b.solution));
    CHECK(b.stats.expanded == a.stats.expanded);
    CHECK(b.final_node->id() == a.final_node->id());
    // Best-first: the solution is a cheapest open node, so it meets its bound exactly.
    CHECK(counter(a.solution, "achieved_bound") == 1.0);
    CHECK(counter(a.solution, "focal_lower_bound") == a.final_node->cost());
  }
}

TEST_CASE("CE-CBS focal: W = 1.5 solves within W x the lowest open cost", "[solver][focal]") {
  const std::vector<std::pair<std::string, Scenario>> cases{{"four crossing", four_crossing()},
                                                            {"swap through a gap", swap_through_gap()},
                                                            {"star3", bundled("star3")}};
  for (const auto& [name, scenario] : cases) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO(name << ", seed " << seed);
      SolverSettings settings = quick_settings(seed);
      settings.high.suboptimality = 1.5;
      const SolveResult r = solve_cecbs(scenario, settings);
      require_valid(scenario, r);
      const double lower = counter(r.solution, "focal_lower_bound");
      CHECK(lower > 0.0);
      CHECK(lower <= r.final_node->cost());
      CHECK(r.final_node->cost() <= 1.5 * lower);
      CHECK(counter(r.solution, "achieved_bound") == r.final_node->cost() / lower);
      CHECK(counter(r.solution, "achieved_bound") <= 1.5);
      CHECK(counter(r.solution, "suboptimality") == 1.5);
      CHECK(r.solution.settings == settings_to_pairs(settings));
    }
  }
}

TEST_CASE("CE-CBS focal: an unsolved search reports W but no bound", "[solver][focal]") {
  SolverSettings settings = quick_settings(1);
  settings.high.suboptimality = 2.0;
  settings.high.node_limit = 1;
  const SolveResult r = solve_cecbs(four_crossing(), settings);
  REQUIRE(r.solution.status == Status::NodeLimit);
  CHECK(counter(r.solution, "suboptimality") == 2.0);
  CHECK_FALSE(r.solution.counter("focal_lower_bound"));
  CHECK_FALSE(r.solution.counter("achieved_bound"));
}

TEST_CASE("CE-CBS focal: a bound below 1 or not finite is refused, naming the setting", "[solver][focal]") {
  auto error_of = [](double w) -> std::string {
    SolverSettings settings = quick_settings(1);
    settings.high.suboptimality = w;
    try {
      solve_cecbs(four_crossing(), settings);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  CHECK(error_of(0.5) == "high-level setting 'suboptimality' must be finite and >= 1 (got 0.5)");
  CHECK(error_of(std::numeric_limits<double>::infinity()) ==
        "high-level setting 'suboptimality' must be finite and >= 1 (got inf)");
  CHECK(error_of(std::nan("")) == "high-level setting 'suboptimality' must be finite and >= 1 (got nan)");
}
