// Anytime improvement by large neighbourhood search (lns_improver.hpp, through
// solve_pp and solve_cecbs with settings.lns.anytime): the curve only falls,
// the best plan is always valid, stopping at any moment returns a valid plan,
// and an iteration cap makes the run deterministic; each for both solvers.
#include <catch2/catch.hpp>

#include <atomic>
#include <memory>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/pp_solver.hpp"
#include "solver_checks.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

SolverSettings anytime_settings(std::uint64_t seed, std::uint64_t iterations) {
  SolverSettings s = quick_settings(seed);
  s.lns.anytime = true;
  s.lns.neighbourhood = 4;
  s.lns.iterations = iterations;
  return s;
}

}  // namespace

TEST_CASE("lns: the curve falls strictly and ends at the plan's cost", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  for (std::uint64_t seed = 1; seed <= 1; ++seed) {
    INFO("seed " << seed);
    const Scenario s = generated_room(seed, 10);
    const SolveResult r = solve_with(solver, s, anytime_settings(seed, 12));
    require_validated(s, r.solution);
    const auto& curve = r.solution.cost_curve;
    REQUIRE(!curve.empty());
    for (std::size_t k = 1; k < curve.size(); ++k) {
      CHECK(curve[k].sum_of_costs < curve[k - 1].sum_of_costs);
      CHECK(curve[k].time_s >= curve[k - 1].time_s);
    }
    CHECK(curve.back().sum_of_costs == Approx(r.solution.sum_of_costs.value()).epsilon(1e-9));
    CHECK(r.solution.counter("lns_iterations_done").value_or(0) == 12);
    // One point per improvement, the polish's (before LNS) and LNS's.
    CHECK(r.solution.counter("lns_improvements").value_or(-1) +
              r.solution.counter("polish_improvements").value_or(-1) ==
          static_cast<double>(curve.size() - 1));
    CHECK(r.solution.counter("first_sum_of_costs").value_or(0) == curve.front().sum_of_costs);
    CHECK(r.solution.counter("first_solution_time_s").value_or(-1) == curve.front().time_s);
    const double bound = objective_bound(s, lower_bound(s), Objective::Flowtime);
    CHECK(r.solution.sum_of_costs.value() >= bound * (1.0 - 1e-9));
  }
}

TEST_CASE("lns: the improved plan is never worse than the first plan of the same seed", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(3, 10);
  const SolveResult first = solve_with(solver, s, quick_settings(3));
  const SolveResult improved = solve_with(solver, s, anytime_settings(3, 10));
  REQUIRE(first.solution.status == Status::Solved);
  require_validated(s, improved.solution);
  // Both start from the same first plan and polish it alike; LNS goes on from there.
  // (pp does not polish by default: its first plan is the order's.)
  CHECK(improved.solution.cost_curve.front().sum_of_costs ==
        Approx(first.solution.counter("first_sum_of_costs").value_or(first.solution.sum_of_costs.value())));
  CHECK(improved.solution.sum_of_costs.value() <= first.solution.sum_of_costs.value() + 1e-9);
}

TEST_CASE("lns: stopping at any moment returns a valid plan or none", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(1, 12);
  // How many checks the first solution takes without anytime; stops before,
  // around and after it.
  const std::uint64_t first = checks_of(solver, s, quick_settings(4));
  for (std::uint64_t n : {std::uint64_t{1}, first / 20, first / 2, first, first + first / 2, 3 * first}) {
    INFO("stop at check " << n << " of the " << first << " the first plan takes");
    const SolveResult r = solve_with(solver, s, anytime_settings(4, 0), after_checks(n));
    if (r.solution.status == Status::Solved) {
      require_validated(s, r.solution);
      REQUIRE(!r.solution.cost_curve.empty());
    } else {
      CHECK(r.solution.status == Status::Cancelled);
      CHECK(r.solution.agents.empty());
    }
  }
  const SolveResult late = solve_with(solver, s, anytime_settings(4, 0), after_checks(3 * first));
  CHECK(late.solution.status == Status::Solved);
  CHECK(late.solution.counter("lns_iterations_done").value_or(0) >= 1);
}

TEST_CASE("lns: a short time limit returns a valid plan or none", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(4, 12);
  for (double seconds : {0.02, 0.1, 0.3, 0.6}) {
    INFO("time limit " << seconds << " s");
    SolverSettings settings = anytime_settings(4, 0);
    settings.high.time_limit_s = seconds;
    const SolveResult r = solve_with(solver, s, settings);
    if (r.solution.status == Status::Solved) {
      require_validated(s, r.solution);
      CHECK(r.solution.cost_curve.back().sum_of_costs == Approx(r.solution.sum_of_costs.value()));
    } else {
      CHECK(r.solution.status == Status::Timeout);
      CHECK(r.solution.agents.empty());
    }
  }
}

TEST_CASE("lns: a cancel flag ends the improvement with the best plan, status solved", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(5, 10);
  auto flag = std::make_shared<std::atomic<bool>>(false);
  auto checks = std::make_shared<std::uint64_t>(0);
  // The flag is raised from inside the run, a while after the first plan.
  const TerminationCondition stop =
      TerminationCondition::any_of({TerminationCondition::cancel_flag(flag), TerminationCondition::predicate(
                                                                                 [flag, checks] {
                                                                                   if (++*checks == 20000)
                                                                                     flag->store(true);
                                                                                   return false;
                                                                                 },
                                                                                 Status::Cancelled)});
  const SolveResult r = solve_with(solver, s, anytime_settings(5, 0), stop);
  require_validated(s, r.solution);
  CHECK(r.solution.counter("lns_iterations_done").value_or(0) >= 1);
}

TEST_CASE("lns: the same seed and iteration cap give the same plan", "[lns]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(3, 10);
  const SolveResult a = solve_with(solver, s, anytime_settings(2, 6));
  const SolveResult b = solve_with(solver, s, anytime_settings(2, 6));
  require_validated(s, a.solution);
  CHECK(same_plans(a.solution, b.solution));
  REQUIRE(a.solution.cost_curve.size() == b.solution.cost_curve.size());
  for (std::size_t k = 0; k < a.solution.cost_curve.size(); ++k)
    CHECK(a.solution.cost_curve[k].sum_of_costs == b.solution.cost_curve[k].sum_of_costs);
}

TEST_CASE("lns: CE-CBS's improved plan is the same on 1 and 2 threads", "[lns]") {
  const Scenario s = generated_room(7, 10);
  SolverSettings one = anytime_settings(3, 6);
  SolverSettings two = one;
  two.high.threads = 2;
  const SolveResult a = solve_cecbs(s, one);
  const SolveResult b = solve_cecbs(s, two);
  require_validated(s, a.solution);
  CHECK(same_plans(a.solution, b.solution));
  CHECK(a.solution.sum_of_costs == b.solution.sum_of_costs);
}

TEST_CASE("lns: anytime without a time limit or an iteration cap is refused", "[lns]") {
  SolverSettings bad = anytime_settings(1, 0);
  bad.high.time_limit_s = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(solve_pp(generated_room(1, 3), bad),
                    Catch::Contains("anytime needs a finite time_limit"));
  bad.lns.iterations = 5;
  CHECK_NOTHROW(solve_pp(generated_room(1, 3), bad));
  SolverSettings zero = anytime_settings(1, 5);
  zero.lns.neighbourhood = 0;
  CHECK_THROWS_WITH(solve_pp(generated_room(1, 3), zero), Catch::Contains("lns_neighbourhood"));
  CHECK_NOTHROW(solve_cecbs(generated_room(1, 3), bad));
  bad.lns.iterations = 0;
  CHECK_THROWS_WITH(solve_cecbs(generated_room(1, 3), bad),
                    Catch::Contains("anytime needs a finite time_limit"));
}
