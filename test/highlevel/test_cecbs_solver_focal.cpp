#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "solver_checks.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

void require_valid(const Scenario& s, const TracedResult& r) {
  REQUIRE(r.solution.status == Status::Solved);
  const auto problems = plan_problems(s, r.solution, AtGoal::Park);
  for (const std::string& p : problems) UNSCOPED_INFO(p);
  CHECK(problems.empty());
  REQUIRE(r.final_node);
  // Polished replans answer to the other agents' plans, not to the tree's constraints.
  if (r.solution.counter("polish_improvements").value_or(0) == 0)
    CHECK(violated_constraints(r, AtGoal::Park) == 0);
  CHECK(r.final_node->conflicts() == 0);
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
    const TracedResult a = traced_cecbs(s, defaults);
    const TracedResult b = traced_cecbs(s, one);
    require_valid(s, a);
    CHECK(same_plans(a.solution, b.solution));
    CHECK(b.stats.expanded == a.stats.expanded);
    CHECK(b.final_node->id() == a.final_node->id());
    // Best-first: the solution is a cheapest open node, so it meets its bound
    // exactly; the polish can only lower the plan's cost below it.
    CHECK(counter(a.solution, "achieved_bound") <= 1.0);
    CHECK(counter(a.solution, "focal_lower_bound") == a.final_node->cost() * a.cost_unit);
    SolverSettings unpolished = defaults;
    unpolished.lns.polish = false;
    CHECK(counter(traced_cecbs(s, unpolished).solution, "achieved_bound") == 1.0);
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
      const TracedResult r = traced_cecbs(scenario, settings);
      require_valid(scenario, r);
      const double lower = counter(r.solution, "focal_lower_bound");
      CHECK(lower > 0.0);
      // The node's cost is in the solver's units (SolveTrace::cost_unit).
      const double cost = r.final_node->cost() * r.cost_unit;
      CHECK(lower <= cost);
      CHECK(cost <= 1.5 * lower);
      // The bound achieved is the returned plan's, the polished tree's plan.
      const double returned = r.solution.sum_of_costs.value();
      CHECK(returned <= cost * (1.0 + 1e-12));
      CHECK(counter(r.solution, "achieved_bound") == Approx(returned / lower).epsilon(1e-12));
      CHECK(counter(r.solution, "achieved_bound") <= 1.5);
      CHECK(r.solution.settings == settings_in_force(settings, scenario.agents.size()));
    }
  }
}

TEST_CASE("CE-CBS focal: an unsolved search records W but no bound", "[solver][focal]") {
  SolverSettings settings = quick_settings(1);
  settings.high.suboptimality = 2.0;
  settings.high.node_limit = 1;
  const TracedResult r = traced_cecbs(four_crossing(), settings);
  REQUIRE(r.solution.status == Status::NodeLimit);
  CHECK(setting(r.solution, "suboptimality") == "2");
  CHECK_FALSE(r.solution.counter("focal_lower_bound"));
  CHECK_FALSE(r.solution.counter("achieved_bound"));
}

TEST_CASE("CE-CBS focal: a bound below 1 or not finite is refused, naming the setting", "[solver][focal]") {
  auto error_of = [](double w) -> std::string {
    SolverSettings settings = quick_settings(1);
    settings.high.suboptimality = w;
    try {
      traced_cecbs(four_crossing(), settings);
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

// Conflict avoidance (HighLevelSettings::conflict_avoidance, auto = W - 1).
TEST_CASE("CE-CBS focal: conflict avoidance keeps the bound and every plan within its tolerance",
          "[solver][focal]") {
  const std::vector<std::pair<std::string, Scenario>> cases{{"four crossing", four_crossing()},
                                                            {"generated room 1", generated_room(1, 8)},
                                                            {"generated room 2", generated_room(2, 8)},
                                                            {"boxes crossing", bundled("boxes_crossing")}};
  std::uint64_t avoiding = 0;
  for (const auto& [name, scenario] : cases) {
    for (const double w : {1.2, 1.5}) {
      INFO(name << ", W = " << w);
      SolverSettings settings = quick_settings(2);
      settings.high.suboptimality = w;
      const TracedResult r = traced_cecbs(scenario, settings);
      if (name == "boxes crossing") {  // plan_problems is for disks; the validator checks shapes
        REQUIRE(r.solution.status == Status::Solved);
        CHECK(validate_plan(scenario, r.solution, AtGoal::Park).valid());
      } else {
        require_valid(scenario, r);
      }
      const double e = w - 1.0;  // auto
      for (std::size_t k = 0; k < scenario.agents.size(); ++k) {
        const PlannedPath& p = *r.final_node->plan(static_cast<int>(k));
        CHECK(p.bound() <= p.cost);
        CHECK(p.cost <= (1.0 + e) * p.bound() * (1.0 + 1e-12));
      }
      const double lower = counter(r.solution, "focal_lower_bound");
      CHECK(lower <= r.final_node->bound() * r.cost_unit);
      CHECK(r.final_node->cost() * r.cost_unit <= w * lower * (1.0 + 1e-12));
      CHECK(counter(r.solution, "achieved_bound") <= w * (1.0 + 1e-12));
      CHECK(r.stats.avoidance_calls <= r.stats.low_level_calls);
      CHECK(r.stats.avoiding_children <= r.stats.avoidance_calls);
      CHECK(r.stats.avoidance_calls <= 2 * r.stats.expanded);
      CHECK(counter(r.solution, "avoidance_calls") == static_cast<double>(r.stats.avoidance_calls));
      avoiding += r.stats.avoiding_children;
    }
  }
  CHECK(avoiding > 0);  // the preference is taken somewhere, or nothing above was tested
}

TEST_CASE("CE-CBS focal: conflict avoidance 0 makes no second calls; results repeat on two threads",
          "[solver][focal]") {
  const Scenario s = generated_room(1, 8);
  SolverSettings settings = quick_settings(3);
  settings.high.suboptimality = 1.2;
  settings.high.conflict_avoidance = 0.0;
  const TracedResult off = traced_cecbs(s, settings);
  require_valid(s, off);
  CHECK(off.stats.avoidance_calls == 0);
  CHECK(off.final_node->bound() == off.final_node->cost());
  settings.high.conflict_avoidance.reset();
  const TracedResult one = traced_cecbs(s, settings);
  settings.high.threads = 2;
  const TracedResult two = traced_cecbs(s, settings);
  require_valid(s, one);
  CHECK(same_plans(one.solution, two.solution));
  CHECK(one.stats.expanded == two.stats.expanded);
  CHECK(one.stats.avoiding_children == two.stats.avoiding_children);
}
