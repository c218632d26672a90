// The polish (LnsSettings::polish, lns_improver.hpp): after the first plan each
// agent delayed by over 0.5 % is replanned once alone against the others, and
// a replan is kept only if cheaper (on by default for CE-CBS, asked for here
// for prioritized planning). So the polished plan is valid, never dearer than
// the unpolished plan of the same seed, and a stop at any moment still returns
// a valid plan; for both solvers, and for disks and box robots with a tangent
// or a fixed heading, with and without waits. (The same plan on 1 and 2
// threads: test_cecbs_solver.cpp.)
#include <catch2/catch.hpp>

#include <memory>
#include <string>

#include "../support/same_plans.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/pp_solver.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "solver_checks.hpp"
#include "solver_test_support.hpp"

using namespace cecbs;
using namespace cecbs::test;

namespace {

// The four-crossing room with its agents as 12 x 4 boxes.
Scenario crossing_boxes(HeadingMode heading) {
  Scenario s = four_crossing();
  for (Agent& a : s.agents) {
    a.body = Body::box(12.0, 4.0);
    a.heading = heading;
  }
  return s;
}

// Polished against unpolished, the same seed, on disks and box robots.
void check_never_dearer(int solver, Waiting waiting) {
  INFO("solver " << solver_name(solver) << ", waiting "
                 << (waiting == Waiting::Allowed ? "allowed" : "never"));
  std::vector<std::pair<std::string, Scenario>> cases{{"generated room", generated_room(2, 8)},
                                                      {"four crossing", four_crossing()}};
  // Each heading with each solver, but not every pair with both waiting
  // models: shaped bodies take seconds per solve here under the sanitizers
  // (prioritized planning of tangent boxes with waits takes seconds even in
  // a Release build).
  if (solver == 1 || waiting == Waiting::Never)
    cases.emplace_back("boxes, tangent heading", crossing_boxes(HeadingMode::Tangent));
  if (solver == 0 || waiting == Waiting::Allowed)
    cases.emplace_back("boxes, fixed heading", crossing_boxes(HeadingMode::Fixed));
  for (const auto& [name, scenario] : cases) {
    INFO(name);
    SolverSettings settings = quick_settings(5);
    settings.low.waiting = waiting;
    settings.lns.polish = true;
    const SolveResult polished = solve_with(solver, scenario, settings);
    settings.lns.polish = false;
    const SolveResult unpolished = solve_with(solver, scenario, settings);
    require_validated(scenario, polished.solution);
    require_validated(scenario, unpolished.solution);
    const double before = unpolished.solution.sum_of_costs.value();
    const double after = polished.solution.sum_of_costs.value();
    CHECK(after <= before * (1.0 + 1e-12));
    CHECK(counter(polished.solution, "first_sum_of_costs") == Approx(before).epsilon(1e-12));
    CHECK(counter(polished.solution, "polish_improvements") <= counter(polished.solution, "polish_replans"));
    // Each delayed agent once, and once more without waits when waits are allowed.
    CHECK(counter(polished.solution, "polish_replans") <=
          static_cast<double>(scenario.agents.size() * (waiting == Waiting::Allowed ? 2 : 1)));
    if (counter(polished.solution, "polish_improvements") == 0)
      CHECK(same_plans(polished.solution, unpolished.solution));
    // Neither a cost curve nor LNS counters without anytime.
    CHECK(polished.solution.cost_curve.empty());
    CHECK_FALSE(polished.solution.counter("lns_iterations_done"));
    const double bound = objective_bound(scenario, lower_bound(scenario), objective_of(waiting));
    CHECK(after >= bound * (1.0 - 1e-9));
  }
}

}  // namespace

TEST_CASE("polish: CE-CBS with waits, valid and never dearer than the unpolished plan", "[polish]") {
  check_never_dearer(1, Waiting::Allowed);
}

TEST_CASE("polish: CE-CBS without waits, valid and never dearer than the unpolished plan", "[polish]") {
  check_never_dearer(1, Waiting::Never);
}

TEST_CASE("polish: pp with waits, valid and never dearer than the unpolished plan", "[polish]") {
  check_never_dearer(0, Waiting::Allowed);
}

TEST_CASE("polish: pp without waits, valid and never dearer than the unpolished plan", "[polish]") {
  check_never_dearer(0, Waiting::Never);
}

TEST_CASE("polish: the four-agent swap of the 4 x 4 room loses its detours", "[polish]") {
  // CE-CBS's tree ends with each agent curving round bodies of the others'
  // earlier plans; replanned against the final ones they tighten into one
  // roundabout.
  const Scenario s = bundled("room4x4_4");
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    INFO("seed " << seed);
    SolverSettings settings = settings_from_scenario(s);
    settings.high.seed = seed;
    const SolveResult r = solve_cecbs(s, settings);
    require_validated(s, r.solution);
    CHECK(r.solution.sum_of_costs.value() < 0.99 * counter(r.solution, "first_sum_of_costs"));
    CHECK(counter(r.solution, "polish_improvements") >= 1);
  }
}

TEST_CASE("polish: on by default for CE-CBS, off for prioritized planning", "[polish]") {
  const Scenario s = four_crossing();
  CHECK(solve_cecbs(s, quick_settings(3)).solution.counter("polish_replans"));
  CHECK_FALSE(solve_pp(s, quick_settings(3)).solution.counter("polish_replans"));
}

TEST_CASE("polish: a stop at any moment returns a valid plan or none", "[polish]") {
  const int solver = GENERATE(0, 1);
  INFO("solver " << solver_name(solver));
  const Scenario s = generated_room(1, 10);
  SolverSettings settings = quick_settings(4);
  settings.lns.polish = true;
  // How many checks the whole solve takes; stops before, during and after the polish.
  const std::uint64_t total = checks_of(solver, s, settings);
  for (const std::uint64_t n : {total / 4, total / 2, 3 * total / 4, total - 1, total + 1}) {
    INFO("stop at check " << n << " of " << total);
    const SolveResult r = solve_with(solver, s, settings, after_checks(n));
    if (r.solution.status == Status::Solved) {
      require_validated(s, r.solution);
      CHECK(r.solution.sum_of_costs.value() <= counter(r.solution, "first_sum_of_costs") * (1.0 + 1e-12));
    } else {
      CHECK(r.solution.status == Status::Cancelled);
      CHECK(r.solution.agents.empty());
    }
  }
}
