#pragma once
// Catch2 checks shared by the solver tests: a counter that must be there, the
// validator's verdict on a solved plan, and the two solvers that find a first
// plan (prioritized planning and CE-CBS) behind one call.

#include <catch2/catch.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/pp_solver.hpp"

namespace cecbs::test {

inline double counter(const Solution& s, const std::string& name) {
  const std::optional<double> value = s.counter(name);
  if (!value) FAIL("no counter " << name);
  return *value;
}

// Solved, and valid by the independent validator (agents park at their goals).
inline void require_validated(const Scenario& s, const Solution& sol) {
  REQUIRE(sol.status == Status::Solved);
  const ValidationReport report = validate_plan(s, sol, AtGoal::Park);
  for (const Violation& v : report.violations) UNSCOPED_INFO(v.message);
  CHECK(report.valid());
}

// 0 = prioritized planning, 1 = CE-CBS.
inline SolveResult solve_with(int solver, const Scenario& s, const SolverSettings& settings,
                              const TerminationCondition& stop = TerminationCondition()) {
  return solver == 0 ? solve_pp(s, settings, stop) : solve_cecbs(s, settings, stop);
}

inline const char* solver_name(int solver) {
  return solver == 0 ? "pp" : "cecbs";
}

// Fires on its n-th check: a stop at a moment that does not depend on the clock.
inline TerminationCondition after_checks(std::uint64_t n) {
  auto checks = std::make_shared<std::uint64_t>(0);
  return TerminationCondition::predicate([checks, n] { return ++*checks >= n; }, Status::Cancelled);
}

// How many times a whole solve checks its stop (one that never fires); it
// must solve.
inline std::uint64_t checks_of(int solver, const Scenario& s, const SolverSettings& settings) {
  auto checks = std::make_shared<std::uint64_t>(0);
  const TerminationCondition count =
      TerminationCondition::predicate([checks] { return ++*checks == 0; }, Status::Cancelled);
  REQUIRE(solve_with(solver, s, settings, count).solution.status == Status::Solved);
  return *checks;
}

}  // namespace cecbs::test
